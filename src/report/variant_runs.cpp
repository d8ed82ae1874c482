#include "report/variant_runs.hpp"

#include "gait/cadence.hpp"
#include "gait/criteria.hpp"
#include "gait/measures.hpp"
#include "report/limit_use.hpp"
#include "report/log_access.hpp"
#include "robot/walk_log.hpp"
#include "util/parallel.hpp"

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
    WalkOptions o(params[i]);
    o.duration = duration;
    o.log_every = log_every;
    if (i < pushes.size()) o.push = pushes[i];
    results[i] = runWalk(params[i], o);
  });
  return results;
}

WalkOutcome calcVariantOutcome(const Variant& v, const Params& base, const Params& vp,
                               const WalkResult& r) {
  WalkOutcome o{v.name,   v.label, v.sets, v.about, outcomeName(r.outcome),
                r.reason, r.t_end, false,  {}};
  // by the one rule (judgeWalk: at a robustness friction by the robustness criteria)
  o.walks = r.verdict.walks();
  // and as the paper says it (the question of the ablations C6, C8, C11)
  o.walks_as_paper =
      calcPaperWalkVerdict(r.gait, r.outcome == Outcome::kCompleted, vp.criteria).walks();
  // the limits measured against the base's (the paper's 30/50 deg)
  const DataTable log = DataTable::parse(r.log.str(), v.name);
  const LimitUse lu = calcLimitUse(log, base.limits, vp.torque.output_scale);
  // the gait measures (gait/measures.hpp), then what the log shows of the rhythm and the limits
  const MeasureInput in{r.gait, r.t_end, r.outcome == Outcome::kCompleted};
  for (const char* name : {"distance_m", "speed_mps", "flight_fraction", "steps", "stride_period_s",
                           "entrainment_step", "lateral_drift_m", "max_abs_trunk_roll_deg"})
    o.measures[name] = calcWalkMeasure(name, in);
  o.measures["hip_period_s"] = calcRhythmPeriod(getLogColumn(log, walklog::time()),
                                                getLogColumn(log, walklog::thetaHat(kLeftHip)));
  o.measures["max_abs_hip_pitch_deg"] = lu.max_abs_hip_deg;
  o.measures["max_knee_deg"] = lu.max_knee_deg;
  o.measures["min_knee_deg"] = lu.min_knee_deg;
  o.measures["t_at_paper_limits_s"] = lu.t_at_limit_s;
  o.measures["t_past_knee_stop_s"] = lu.t_knee_stop_s;
  return o;
}

}  // namespace cpgwalk
