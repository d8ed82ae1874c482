#include "analysis/walk_maps.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "analysis/return_map.hpp"
#include "files/output.hpp"
#include "gait/entrainment.hpp"
#include "gait/measures.hpp"
#include "gait/walk_result.hpp"

namespace cpgwalk {

const std::vector<std::string>& getWalkMapMeasures() {
  static const std::vector<std::string> k = {"outcome",
                                             "outcome_code",
                                             "t_end_s",
                                             "walks",
                                             "speed_mps",
                                             "stride_length_m",
                                             "stride_period_s",
                                             "entrainment_step",
                                             "entrained_as_c2",
                                             "cost_of_transport",
                                             "limit_cycle_strides"};
  return k;
}

std::string formatMapNumber(double x) {
  return std::isfinite(x) ? formatNumber(x) : "nan";
}

std::string formatMapTime(double t) {
  return formatMapNumber(std::round(t * 1e9) / 1e9);
}

// the measures of getWalkMapMeasures(): the outcome, the verdict and C2's own measure here, the
// others as gait/measures.hpp reads them
const MapLabels& getWalkMapLabels() {
  static const MapLabels k = {{"outcome", {"falls", "completes", "walks"}}};
  return k;
}

std::vector<std::string> calcWalkRow(const Params& p, double duration) {
  WalkOptions o(p);
  o.duration = duration;
  o.log_every = duration;  // the maps need no log
  const WalkResult r = runWalk(p, o);
  const bool completed = r.outcome == Outcome::kCompleted;
  const bool walks = r.verdict.walks();  // by the one rule (judgeWalk)
  const int code = !completed ? kFalls : walks ? kWalks : kCompletes;
  const MeasureInput in{r.gait, r.t_end, completed};
  std::vector<std::string> row;
  for (const std::string& name : getWalkMapMeasures()) {
    if (name == "outcome")
      row.push_back(getWalkMapLabels().at("outcome")[size_t(code)]);
    else if (name == "outcome_code")
      row.push_back(std::to_string(code));
    else if (name == "walks")
      row.push_back(walks ? "1" : "0");
    else if (name == "limit_cycle_strides")  // C13's return map of the strides' timing
      row.push_back(std::to_string(calcLimitCycleStrides(r.gait)));
    else if (name == "entrained_as_c2")  // C2's own measure on every sample: locked by step 4
      row.push_back(isEntrainedAsPaper(calcEntrainment(r.no_up_crossings, r.gait, r.t_end,
                                                       calcEntrainmentOptions(p)))
                        ? "1"
                        : "0");
    else
      row.push_back(formatMapNumber(calcWalkMeasure(name, in)));
  }
  return row;
}

// the index of the file's value on an axis, -10 (off the plot) when it is not a cell
double calcFileIndex(const Axis& x) {
  for (size_t i = 0; i < x.values.size(); ++i)
    if (std::fabs(x.values[i] - x.file) <= 1e-9 * std::max(1.0, std::fabs(x.file))) return i;
  return -10;
}

// the column of an axis: its key's last part ("u0", "k_h", "slope_deg")
std::string axisColumn(const Axis& x) {
  return x.key.substr(x.key.find('.') + 1);
}

namespace {

std::vector<double> calcSteps(double from, double to, double step) {
  std::vector<double> v;
  for (int i = 0; from + i * step <= to + 1e-9; ++i) v.push_back(from + i * step);
  return v;
}

}  // namespace

// the walk maps of the parameter file p; quick: a few cells of each
std::vector<WalkMap> makeWalkMaps(const Params& p, bool quick) {
  auto pick = [&](std::vector<double> v) {
    if (!quick) return v;
    return std::vector<double>{v.front(), v.back()};
  };
  // feedback gains as multiples of the file's (0: no feedback, C8)
  auto gains = [&](double g) {
    std::vector<double> v;
    for (double f : {0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0}) v.push_back(f * g);
    return pick(v);
  };
  const Axis kh{"feedback.k_h", "hip feedback gain k_h [1/rad]", gains(p.feedback.k_h),
                p.feedback.k_h};
  return {
      {"slope",
       "Slopes",
       {"ground.slope_deg", "ground slope [deg] (> 0 uphill)", pick(calcSteps(-10, 10, 1))},
       std::nullopt,
       Colour::kSpeed,
       "The walk from standing on a ground inclined about the lateral axis (ground.slope_deg, "
       "gravity tilted in the ground frame; > 0 uphill). The robot starts in the standing "
       "posture of the parameter file square to the ground, so it starts leaning back by the "
       "slope on an uphill and forward on a downhill one."},
      {"friction",
       "Friction",
       {"ground.mu", "friction coefficient {/Symbol m} [-]",
        pick({0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0})},
       std::nullopt,
       Colour::kSpeed,
       "The walk from standing at friction coefficients from 0.3 to 3 (ground.mu)."},
      {"u0-kh",
       "Tonic input and hip feedback",
       {"cpg.u0", "tonic input u_0 [-]", pick({2, 3, 4, 5, 6, 7, 8}), p.cpg.u0},
       kh,
       Colour::kSpeed,
       "The walk over the CPG's tonic input u0 (Table II: 5) and the hip feedback gain k_h "
       "(chosen; 0 is no hip feedback)."},
      {"tau-beta",
       "Time constant and self-adaptation",
       {"cpg.tau", "membrane time constant {/Symbol t} [s]",
        pick({0.05, 0.075, 0.1, 0.125, 0.15, 0.175, 0.2}), p.cpg.tau},
       Axis{"cpg.beta", "self-adaptation rate {/Symbol b} [-]", pick({1, 1.5, 2, 2.5, 3, 4, 5}),
            p.cpg.beta},
       Colour::kSpeed,
       "The walk over the membrane time constant tau (Table II: 0.1 s, reading A1; tau' held at "
       "the file's value) and the self-adaptation rate beta (Table II: 3)."},
      {"kh-kk", "Feedback gains and entrainment", kh,
       Axis{"feedback.k_k", "knee feedback gain k_k [1/rad]", gains(p.feedback.k_k),
            p.feedback.k_k},
       Colour::kEntrainment,
       "The stride period's settling step (C2's third measure: the first step after which every "
       "stride period stays within analysis.stride_tolerance of the final one) over the hip and "
       "knee feedback gains, as multiples 0-2 of the file's (0, 0: no feedback, C8); a cross "
       "marks the cells where C2 holds on its own measure (the CPG entrained: its NO period and "
       "the touchdowns' phase in its cycle settled by step 4)."},
  };
}

size_t cellCount(const WalkMap& m) {
  return m.a.values.size() * (m.b ? m.b->values.size() : 1);
}

std::vector<std::string> walkMapColumns(const WalkMap& m) {
  std::vector<std::string> c = {axisColumn(m.a)};
  if (m.b) c.push_back(axisColumn(*m.b));
  c.insert(c.end(), {"ia", "ib"});
  c.insert(c.end(), getWalkMapMeasures().begin(), getWalkMapMeasures().end());
  return c;
}

ColumnUnits walkMapUnits(const WalkMap& m) {
  ColumnUnits u;
  for (const Axis* x : {&m.a, m.b ? &*m.b : nullptr})
    if (x) {
      const std::string unit = getKeyDoc(x->key).unit;
      u.push_back({axisColumn(*x), unit.empty() ? "-" : unit});
    }
  u.push_back({"ia", "-"});  // the cell's indices on the axes
  u.push_back({"ib", "-"});
  // the outcome, its code and the verdicts are words and flags; the others measures
  for (const auto& c : getWalkMapMeasures()) {
    const std::string unit = findColumnUnit(c);
    u.push_back({c, unit.empty() ? "-" : unit});
  }
  return u;
}

std::vector<std::string> calcWalkMapRow(const WalkMap& m, const Params& base, double duration,
                                        size_t cell) {
  const size_t na = m.a.values.size(), ia = cell % na, ib = cell / na;
  Params p = base;
  std::vector<std::string> row = {formatMapNumber(m.a.values[ia])};
  std::vector<std::string> sets = {m.a.key + "=" + fmt::format("{}", m.a.values[ia])};
  if (m.b) {
    row.push_back(formatMapNumber(m.b->values[ib]));
    sets.push_back(m.b->key + "=" + fmt::format("{}", m.b->values[ib]));
  }
  applyOverrides(p, sets);
  row.push_back(std::to_string(ia));
  row.push_back(std::to_string(ib));
  const auto walk = calcWalkRow(p, duration);
  row.insert(row.end(), walk.begin(), walk.end());
  return row;
}

}  // namespace cpgwalk
