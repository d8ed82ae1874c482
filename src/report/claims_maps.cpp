// The claims judged on the maps beyond the one walk: C12 (energy), C13 (a limit cycle), C14
// (smooth joint angles), C15 (global entrainment over slopes and frictions).
#include <fmt/args.h>
#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "analysis/return_map.hpp"
#include "control/controllers.hpp"
#include "cpg/analysis.hpp"
#include "cpg/network.hpp"
#include "cpgwalk/claims_toml.hpp"
#include "files/output.hpp"
#include "gait/cadence.hpp"
#include "gait/criteria.hpp"
#include "gait/entrainment.hpp"
#include "gait/measures.hpp"
#include "gait/stats.hpp"
#include "params/toml_reader.hpp"
#include "params/toml_text.hpp"
#include "params/units.hpp"
#include "report/claim_checks.hpp"
#include "report/limit_use.hpp"
#include "report/log_access.hpp"
#include "report/signals.hpp"
#include "report/variants.hpp"
#include "robot/walk_log.hpp"
#include "util/crossing.hpp"

namespace cpgwalk::claim_detail {

Claim checkC12(const ClaimContext& ctx) {
  Claim c = makeClaim("C12", ctx);
  const GaitSummary& g = ctx.gait;
  const double cot =
      calcWalkMeasure("cost_of_transport", {g, ctx.main.t_end, ctx.main.completed()});
  c.measured = fmt::format(
      "{} J of positive and negative joint work over {} m ({}): cost of transport {}",
      num(g.mechanical_work_j, "{:.1f}"), num(g.distance_m, "{:.2f}"), calcOutcomeText(ctx.main),
      std::isfinite(cot) ? num(cot, "{:.2f}") : "undefined (no forward progress)");
  c.numbers = {{"mechanical_work_j", g.mechanical_work_j},
               {"distance_m", g.distance_m},
               {"cost_of_transport", cot}};
  c.verdict = Verdict::kReported;
  c.why =
      "The paper gives no number to compare with and no trajectory-based baseline, so the "
      "claim is not tested; the number is reported for later comparison.";
  return c;
}

namespace {
// the main walk's per-stride states: the touchdowns' timing, then the hip and knee pitch
// angles of both legs [rad] at the left hip NO's first upward zero crossing after each left
// touchdown (the log, linearly interpolated; the crossing interpolated too): a section of the
// CPG's state, where the angles are free of the touchdown's sampling (a knee moving at 3 rad/s
// moves 1.5 mrad in one 0.5 ms sample)
std::vector<std::vector<double>> calcWalkStrideStates(const ClaimContext& ctx) {
  const auto& t = column(ctx, walklog::time());
  std::vector<const std::vector<double>*> q;
  for (int side : {kLeft, kRight})
    for (int joint : {kHipPitch, kKnee})
      q.push_back(&column(ctx, walklog::q(legJoint(side, joint))));
  const std::vector<double> up = calcUpCrossings(t, column(ctx, walklog::thetaHat(kLeftHip)));
  return calcStrideStates(ctx.gait.touchdowns, [&](double t0) {
    const auto next = std::upper_bound(up.begin(), up.end(), t0);
    std::vector<double> x;
    for (const auto* col : q) x.push_back(next == up.end() ? NAN : calcValueAt(t, *col, *next));
    return x;
  });
}

}  // namespace

Claim checkC13(const ClaimContext& ctx) {
  Claim c = makeClaim("C13", ctx);
  const ReturnMapOptions ro;
  c.thresholds = {{"max_period_strides", double(ro.max_period)},
                  {"window_strides", double(ro.window)},
                  {"cycle_tolerance", ro.tolerance}};
  // the main walk's return map, its angles measured against a tenth of a radian at least
  const ReturnMap walk =
      calcReturnMap(calcWalkStrideStates(ctx), ro,
                    {0, 0, 0, kMinAngleScale, kMinAngleScale, kMinAngleScale, kMinAngleScale});
  const bool main_ok = !ctx.main.completed() || walk.period > 0;
  const std::string main_text =
      !ctx.main.completed() ? "the main walk " + calcOutcomeText(ctx.main) + " (posture lost)"
      : walk.period > 0
          ? fmt::format(
                "the main walk's return map (a state per stride): an attracting cycle "
                "of {} stride{} (last {} strides within {} of it; {})",
                walk.period, walk.period > 1 ? "s" : "", ro.window / 2, pct(walk.residual),
                walk.settled
                    ? fmt::format("on it through the last {} strides", ro.window)
                    : "approached by a factor " + num(walk.contraction, "{:.2g}") + " per cycle")
          : "the main walk's return map (a state per stride): " + walk.why;
  int completing = 0, periodic = 0, by_map = 0;
  std::map<int, int> by_period;  // cells by the period of their cycle [strides]
  std::vector<std::string> missing, examples;
  for (const std::string& name : kLimitCycleMaps) {
    const auto it = ctx.maps.find(name);
    if (it == ctx.maps.end()) {
      missing.push_back(name);
      continue;
    }
    const MapTable& m = it->second;
    // the return map's period of each cell when the map records it, else its clean stride period
    const bool has_period =
        std::find(m.columns.begin(), m.columns.end(), kCyclePeriodColumn) != m.columns.end();
    by_map += has_period;
    for (size_t cell : m.cells) {
      if (m.getNumber(cell, "outcome_code") < 1) continue;  // fell
      ++completing;
      const int k = has_period ? int(m.getNumber(cell, kCyclePeriodColumn))
                               : std::isfinite(m.getNumber(cell, "stride_period_s"));
      if (k >= 1) {
        ++periodic;
        ++by_period[k];
      } else if (examples.size() < 3) {
        std::string where;
        for (size_t i = 0; i < m.columns.size() && m.columns[i] != "ia"; ++i)
          where += (where.empty() ? "" : ", ") + m.columns[i] + " = " + m.get(cell, m.columns[i]);
        examples.push_back(
            fmt::format("{} ({}: speed {} m/s)", where, name, num(m.getNumber(cell, "speed_mps"))));
      }
    }
  }
  c.numbers = {{"completing_cells", double(completing)},
               {"periodic_cells", double(periodic)},
               {"aperiodic_cells", double(completing - periodic)},
               {"main_cycle_strides", double(walk.period)},
               {"main_cycle_residual", walk.residual},
               {"main_cycle_contraction", walk.contraction}};
  if (!missing.empty()) {
    c.verdict = Verdict::kReported;
    c.measured =
        main_text + "; the walk maps " + joined(missing, ", ") + " are not there (make analysis)";
    c.why = "Without the maps the claim is not tested.";
    return c;
  }
  std::vector<std::string> periods;
  for (const auto& [k, n] : by_period)
    periods.push_back(fmt::format("{} of {} stride{}", n, k, k > 1 ? "s" : ""));
  const std::string how =
      by_map == int(kLimitCycleMaps.size())
          ? "by its return map's period: " + joined(periods, ", ")
          : "by a clean stride period (period 1: these maps record no return-map period)";
  c.measured = fmt::format(
      "{}; {} of the {} map cells that complete without a fall have a limit cycle ({}){}",
      main_text, periodic, completing, how,
      examples.empty() ? std::string() : "; without one: " + joined(examples, "; "));
  const bool cells_ok = completing > 0 && periodic == completing;
  c.verdict = cells_ok && main_ok ? Verdict::kReproduced : Verdict::kNotReproduced;
  c.why = completing == 0 ? "No map cell completes, so the claim is not shown."
          : !main_ok
              ? "The main walk keeps its posture but its strides settle onto no attracting cycle "
                "of up to " +
                    std::to_string(ro.max_period) + " strides: " + walk.why + "."
          : cells_ok ? "Every walk whose posture holds settles onto an attracting cycle of strides."
                     : fmt::format(
                           "{} cells keep their posture for the whole run without settling into a "
                           "limit cycle (they stand, shuffle or step irregularly): posture "
                           "stability does not guarantee a limit cycle here.",
                           completing - periodic);
  return c;
}

Claim checkC14(const ClaimContext& ctx) {
  Claim c = makeClaim("C14", ctx);
  c.thresholds = {{"max_roughness", kMaxRoughness}, {"max_cycle_mismatch", kMaxMismatch}};
  if (judgeFailedWalk(ctx, c)) return c;
  const auto& t = column(ctx, walklog::time());
  const double T = ctx.gait.stride_period_s;
  double rough = 0, mismatch = 0;
  std::vector<std::string> parts;
  for (int side : {kLeft, kRight})
    for (int joint : {kHipPitch, kKnee}) {
      const auto& x = column(ctx, walklog::q(legJoint(side, joint)));
      const double r = calcRoughness(t, x, kSmoothFrom);
      const double m = T > 0 ? calcCycleMismatch(t, x, T) : NAN;
      rough = std::isnan(r) ? NAN : std::max(rough, r);
      mismatch = std::isnan(m) ? NAN : std::max(mismatch, m);
      parts.push_back(fmt::format("{} {} {} / {}", side == kLeft ? "left" : "right",
                                  joint == kKnee ? "knee" : "hip", pct(r), pct(m)));
    }
  c.numbers = {{"max_roughness", rough}, {"max_cycle_mismatch", mismatch}};
  const bool smooth = rough < kMaxRoughness, repeats = mismatch < kMaxMismatch;
  c.measured = fmt::format(
      "{}; roughness (rms second difference of the log's rows, of the range) / last stride "
      "against the one before: {}",
      calcOutcomeText(ctx.main), joined(parts, ", "));
  c.verdict = smooth && repeats   ? Verdict::kReproduced
              : smooth || repeats ? Verdict::kPartly
                                  : Verdict::kNotReproduced;
  c.why = smooth && repeats ? "The walk lasts, its joint angles are smooth and repeat stride to "
                              "stride."
          : smooth          ? "The joint angles are smooth but do not repeat stride to stride."
          : repeats         ? "The joint angles repeat stride to stride but are not smooth."
                            : "The joint angles are neither smooth nor repeating.";
  return c;
}

Claim checkC15(const ClaimContext& ctx) {
  Claim c = makeClaim("C15", ctx);
  c.thresholds = {{"min_change_s", kMinPeriodChange}};
  const auto slope = ctx.maps.find("slope");
  if (slope == ctx.maps.end()) {
    c.verdict = Verdict::kReported;
    c.measured = "the slope map is not there (make analysis)";
    c.why = "Without the slope map the claim is not tested.";
    return c;
  }
  std::vector<std::pair<double, double>> cells;  // slope, stride period
  for (size_t cell : slope->second.cells) {
    const double T = slope->second.getNumber(cell, "stride_period_s");
    if (slope->second.getNumber(cell, "outcome_code") >= 1 && std::isfinite(T))
      cells.push_back({slope->second.getNumber(cell, "slope_deg"), T});
  }
  bool up = true, down = true;
  double lo = 1e300, hi = -1e300;
  for (size_t k = 0; k < cells.size(); ++k) {
    lo = std::min(lo, cells[k].second);
    hi = std::max(hi, cells[k].second);
    if (k > 0) {
      up = up && cells[k].second >= cells[k - 1].second;
      down = down && cells[k].second <= cells[k - 1].second;
    }
  }
  const double change = cells.size() >= 3 ? hi - lo : NAN;
  std::string friction = "the friction map is not there";
  const auto fr = ctx.maps.find("friction");
  if (fr != ctx.maps.end()) {
    double flo = 1e300, fhi = -1e300, mlo = NAN, mhi = NAN;
    for (size_t cell : fr->second.cells) {
      const double T = fr->second.getNumber(cell, "stride_period_s");
      if (fr->second.getNumber(cell, "outcome_code") < 1 || !std::isfinite(T)) continue;
      const double mu = fr->second.getNumber(cell, "mu");
      if (std::isnan(mlo)) mlo = mu;
      mhi = mu;
      flo = std::min(flo, T), fhi = std::max(fhi, T);
    }
    friction = std::isnan(mlo) ? "no friction cell completes"
                               : fmt::format(
                                     "over mu = {} .. {} the stride period stays within "
                                     "{} .. {} s (the feet do not slip)",
                                     num(mlo, "{:.2g}"), num(mhi, "{:.2g}"), num(flo, "{:.4f}"),
                                     num(fhi, "{:.4f}"));
  }
  c.numbers = {{"slope_cells", double(cells.size())},
               {"period_change_s", change},
               {"one_direction", double(up || down)}};
  c.measured =
      cells.size() < 3
          ? fmt::format("{} slope cells complete with a periodic gait", cells.size())
          : fmt::format(
                "over slopes {} .. {} deg ({} cells) the stride period runs {} "
                "from {} to {} s ({}){}; {}",
                num(cells.front().first, "{:.0f}"), num(cells.back().first, "{:.0f}"), cells.size(),
                up     ? "up"
                : down ? "down"
                       : "back and forth",
                num(cells.front().second, "{:.4f}"), num(cells.back().second, "{:.4f}"),
                pct(change / hi), "", friction);
  const bool follows = cells.size() >= 3 && (up || down) && change > kMinPeriodChange;
  c.verdict = follows ? Verdict::kReproduced : Verdict::kNotReproduced;
  c.why = follows ? "The gait's rhythm follows the ground: the stride period changes steadily "
                    "with the slope while the robot keeps walking."
          : cells.size() < 3 ? "Too few slopes keep a periodic gait to tell."
                             : "The stride period does not follow the slope steadily.";
  return c;
}

}  // namespace cpgwalk::claim_detail
