#include "analysis/push.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/walk_maps.hpp"
#include "gait/stats.hpp"
#include "gait/walk_result.hpp"

namespace cpgwalk {

const std::array<PushDirection, 3>& getPushDirections() {
  static const std::array<PushDirection, 3> k = {
      {{"forward", {1, 0, 0}}, {"backward", {-1, 0, 0}}, {"sideways", {0, 1, 0}}}};
  return k;
}

PushReference calcPushReference(const Params& p, const PushMap& pm) {
  WalkOptions o(p);
  o.duration = pm.converge + 3.0 + (kRecoverStrides + kConfirmStrides) * 1.2;
  o.log_every = o.duration;
  const WalkResult r = runWalk(p, o);
  PushReference ref;
  ref.outcome = r.outcome == Outcome::kCompleted ? "completed" : outcomeName(r.outcome);
  std::vector<double> strides;
  for (const auto& td : r.gait.touchdowns) {
    if (td.t < pm.converge) continue;
    if (td.side == 0 && !std::isfinite(ref.t_left)) ref.t_left = td.t;
    if (td.stride_period > 0) strides.push_back(td.stride_period);
  }
  if (strides.empty() || !std::isfinite(ref.t_left)) return ref;
  ref.stride_s = calcMedian(strides);
  ref.spread = 0;
  for (double s : strides) ref.spread = std::max(ref.spread, std::fabs(s / ref.stride_s - 1));
  return ref;
}

PushOutcome classifyPushedWalk(const std::vector<Touchdown>& touchdowns, bool completed,
                               double t_end, double t_push, double ref_stride_s) {
  PushOutcome o;
  if (!completed) {
    o.code = kPushFalls;
    o.word = getPushLabels().at("outcome")[kPushFalls];
    o.fall_after_s = t_end - t_push;
    return o;
  }
  // the first touchdown after the push from which every stride stays within the tolerance
  double back = NAN;
  for (const auto& td : touchdowns) {
    if (td.t <= t_push) continue;
    const bool in =
        td.stride_period > 0 && std::fabs(td.stride_period / ref_stride_s - 1) <= kRecoverTolerance;
    if (!in)
      back = NAN;
    else if (!std::isfinite(back))
      back = td.t;
  }
  const bool recovers = std::isfinite(back) && back <= t_push + kRecoverStrides * ref_stride_s;
  o.code = recovers ? kPushRecovers : kPushWalksOn;
  o.word = getPushLabels().at("outcome")[size_t(o.code)];
  if (recovers) o.recovered_after_s = back - t_push;
  return o;
}

const MapLabels& getPushLabels() {
  static const MapLabels k = [] {
    MapLabels labels = {{"outcome", {"falls", "walks-on", "recovers"}}};
    for (const auto& d : getPushDirections()) labels["direction"].push_back(d.name);
    return labels;
  }();
  return k;
}

const ColumnUnits& getPushColumnUnits() {
  static const ColumnUnits k = {
      {"direction", "-"},         {"direction_code", "-"}, {"phase", "stride"},
      {"impulse_Ns", "N s"},      {"force_N", "N"},        {"t_push_s", "s"},
      {"outcome", "-"},           {"outcome_code", "-"},   {"fall_after_s", "s"},
      {"recovered_after_s", "s"}, {"limit_stride_s", "s"}, {"limit_spread", "-"}};
  return k;
}

const std::vector<std::string>& getPushColumns() {
  static const std::vector<std::string> k = [] {
    std::vector<std::string> names;
    for (const auto& c : getPushColumnUnits()) names.push_back(c.column);
    return names;
  }();
  return k;
}

std::vector<std::string> calcPushRow(const Params& p, const PushMap& pm, const PushReference& ref,
                                     size_t cell) {
  const size_t per_dir = size_t(pm.phases * pm.magnitudes);
  const int d = int(cell / per_dir), phase_i = int(cell % per_dir) / pm.magnitudes,
            mag_i = int(cell % per_dir) % pm.magnitudes;
  const double phase = double(phase_i) / pm.phases;
  const double impulse = pm.max_impulse * (mag_i + 1) / pm.magnitudes;
  const double force = impulse / kPushDuration;
  const PushDirection& dir = getPushDirections()[d];
  std::vector<std::string> row = {dir.name, std::to_string(d), formatMapNumber(phase),
                                  formatMapNumber(impulse), formatMapNumber(force)};
  if (!std::isfinite(ref.stride_s)) {  // the unpushed walk has no stride to return to
    row.insert(row.end(), {"nan", "no-limit-cycle", "nan", "nan", "nan", "nan", "nan"});
    return row;
  }
  // the push at a sample time (the walker rounds it so too)
  const double t_push = std::round((ref.t_left + phase * ref.stride_s) / p.sim.ts) * p.sim.ts;
  WalkOptions o(p);
  o.duration = t_push + (kRecoverStrides + kConfirmStrides) * ref.stride_s;
  o.log_every = o.duration;
  o.push = {t_push, kPushDuration, force * dir.unit};
  const WalkResult r = runWalk(p, o);
  const PushOutcome po = classifyPushedWalk(r.gait.touchdowns, r.outcome == Outcome::kCompleted,
                                            r.t_end, t_push, ref.stride_s);
  row.insert(row.end(),
             {formatMapNumber(t_push), po.word, std::to_string(po.code),
              std::isfinite(po.fall_after_s) ? formatMapTime(po.fall_after_s) : "nan",
              std::isfinite(po.recovered_after_s) ? formatMapTime(po.recovered_after_s) : "nan",
              formatMapTime(ref.stride_s), formatMapNumber(ref.spread)});
  return row;
}

}  // namespace cpgwalk
