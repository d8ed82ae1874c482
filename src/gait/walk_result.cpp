#include "gait/walk_result.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "cpgwalk/version.hpp"
#include "gait/cadence.hpp"
#include "gait/measures.hpp"

namespace cpgwalk {

WalkResult judgeWalk(WalkRecord record, const Params& p) {
  WalkResult r;
  static_cast<WalkRecord&>(r) = std::move(record);
  r.gait =
      calcSteppingGait(calcGaitSummary(r.samples, calcGaitOptions(p)), p.analysis.stride_spread);
  r.verdict = calcWalkVerdict(r.gait, r.outcome == Outcome::kCompleted, calcJudgingCriteria(p));
  return r;
}

WalkResult runWalk(const Params& p, const WalkOptions& o) {
  return judgeWalk(Walker(p).run(o), p);
}

std::string WalkResult::summaryJson() const {
  // non-finite numbers are null
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); };
  nlohmann::ordered_json j;
  j["version"] = std::string("cpgwalk ") + kVersion;
  j["outcome"] = outcomeName(outcome);
  j["reason"] = reason;
  j["t_end"] = num(t_end);
  // the measures, named and read as gait/measures.hpp has them; the footfalls of the second
  // half in their own object
  const MeasureInput in{gait, t_end, outcome == Outcome::kCompleted};
  nlohmann::ordered_json ff;
  for (const WalkMeasure& m : getWalkMeasures()) {
    if (!m.in_summary) continue;
    const double x = m.get(in);
    const nlohmann::json v = !std::isfinite(x) ? nlohmann::json()
                             : m.integer       ? nlohmann::json(std::lround(x))
                                               : nlohmann::json(x);
    (m.footfall ? ff : j)[m.name] = v;
  }
  j["footfall"] = ff;
  j["walks"] = verdict.walks();
  // what the claims measure on every sample rather than on the log (report/outcomes.hpp)
  nlohmann::ordered_json es;
  es["left_hip_no_up_crossings_s"] = no_up_crossings;
  std::vector<double> td_t, td_period;
  std::vector<int> td_side;
  for (const Touchdown& d : gait.touchdowns) {
    td_t.push_back(d.t);
    td_side.push_back(d.side);
    td_period.push_back(d.stride_period);
  }
  es["touchdown_t_s"] = td_t;
  es["touchdown_side"] = td_side;
  es["touchdown_stride_period_s"] = td_period;
  j["every_sample"] = es;
  nlohmann::ordered_json checks = nlohmann::ordered_json::array();
  for (const auto& c : verdict.checks)
    checks.push_back({{"name", c.name}, {"pass", c.pass}, {"text", c.text}});
  j["criteria"] = checks;
  // no wall time: the same inputs give the same bytes (the terminal line says the time)
  return j.dump(2) + "\n";
}

WalkResult runGaitWalk(const Params& p, double duration) {
  WalkOptions o(p);
  o.duration = duration;
  o.log_every = duration;  // the log is not needed
  WalkResult r = runWalk(p, o);
  r.log = CsvTable({});
  r.samples.clear();
  for (auto& f : r.gait.feet) f = {};
  return r;
}

}  // namespace cpgwalk
