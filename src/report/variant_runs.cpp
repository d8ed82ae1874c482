#include "report/variant_runs.hpp"

#include "app/parallel.hpp"
#include "gait/cadence.hpp"
#include "gait/criteria.hpp"
#include "io/walk_log.hpp"
#include "report/limit_use.hpp"
#include "report/log_access.hpp"

namespace cpgwalk {

std::vector<Params> calcVariantParams(const Params& base, const std::vector<Variant>& variants) {
  std::vector<Params> params;
  for (const auto& v : variants) {
    Params p = base;
    applyOverrides(p, v.sets);
    params.push_back(p);
  }
  return params;
}

std::vector<WalkResult> runVariantWalks(const std::vector<Params>& params, double duration,
                                        double log_every, int threads,
                                        const std::vector<TrunkPush>& pushes) {
  std::vector<WalkResult> results(params.size());
  runParallel(params.size(), threads, [&](size_t i) {
    Walker w(params[i]);
    WalkOptions o(params[i]);
    o.duration = duration;
    o.log_every = log_every;
    if (i < pushes.size()) o.push = pushes[i];
    results[i] = w.run(o);
  });
  return results;
}

WalkOutcome calcVariantOutcome(const Variant& v, const Params& base, const Params& vp,
                               const WalkResult& r) {
  const auto& g = r.gait;
  WalkOutcome o{v.name,   v.label, v.sets, v.about, outcomeName(r.outcome),
                r.reason, r.t_end, false,  {}};
  // at a robustness friction by the robustness criteria
  const WalkCriteria crit =
      isFrictionVariant(v.name) ? calcRobustCriteria(vp.criteria) : vp.criteria;
  o.walks = calcWalkVerdict(g, r.outcome == Outcome::kCompleted, crit).walks();
  // the limits measured against the base's (the paper's 30/50 deg)
  const DataTable log = DataTable::parse(r.log.str(), v.name);
  const LimitUse lu = calcLimitUse(log, base.limits, vp.torque.output_scale);
  o.measures = {{"distance_m", g.distance_m},
                {"speed_mps", g.speed_mps},
                {"flight_fraction", g.flight_fraction},
                {"steps", double(g.steps)},
                {"stride_period_s", g.stride_period_s},
                {"hip_period_s", calcRhythmPeriod(getLogColumn(log, walklog::time()),
                                                  getLogColumn(log, walklog::thetaHat(kLeftHip)))},
                {"entrainment_step", g.entrainment_step > 0 ? g.entrainment_step : NAN},
                {"lateral_drift_m", g.lateral_drift_m},
                {"max_abs_trunk_roll_deg", g.max_abs_roll_rad * 180 / M_PI},
                {"max_abs_hip_pitch_deg", lu.max_abs_hip_deg},
                {"max_knee_deg", lu.max_knee_deg},
                {"min_knee_deg", lu.min_knee_deg},
                {"t_at_paper_limits_s", lu.t_at_limit_s},
                {"t_past_knee_stop_s", lu.t_knee_stop_s}};
  return o;
}

}  // namespace cpgwalk
