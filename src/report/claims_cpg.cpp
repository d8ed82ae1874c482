// The claims about the CPG's rhythm: C3 (jerky, then steady), C7 (the phase portraits' limit
// cycles), C10 (Matsuoka's condition), C16 (a fixed rhythm).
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

Claim checkC3(const ClaimContext& ctx) {
  Claim c = makeClaim("C3", ctx);
  c.thresholds = {{"jerky", kJerky}, {"steady", kSteady}, {"min_cycles", kMinCycles}};
  const auto per = calcZeroCrossingPeriods(column(ctx, walklog::time()),
                                           column(ctx, walklog::thetaHat(kLeftHip)));
  const auto& alone = ctx.cpg_alone.zero_periods;
  if (per.size() < size_t(kMinCycles) || alone.size() < 3) {
    c.measured = fmt::format("{} NO cycles in the main walk ({}), fewer than {}", per.size(),
                             calcOutcomeText(ctx.main), kMinCycles);
    c.numbers = {{"cycles", double(per.size())}};
    c.verdict = Verdict::kNotReproduced;
    c.why = "Too few oscillator cycles to see them settle.";
    return c;
  }
  const double final_p = per.back();
  double early = 0, late = 0, early_alone = 0;
  for (size_t i = 0; i < 3; ++i) early = std::max(early, std::fabs(per[i] / final_p - 1));
  for (size_t i = per.size() - 10; i < per.size(); ++i)
    late = std::max(late, std::fabs(per[i] / final_p - 1));
  for (size_t i = 0; i < 3; ++i)
    early_alone = std::max(early_alone, std::fabs(alone[i] / alone.back() - 1));
  c.measured = fmt::format(
      "first three cycles deviate up to {}, last ten up to {} (final period {:.3f} s); the CPG "
      "alone deviates up to {} at its start (period {:.3f} s)",
      pct(early), pct(late), final_p, pct(early_alone), alone.back());
  c.numbers = {{"early_deviation", early},
               {"late_deviation", late},
               {"final_period_s", final_p},
               {"alone_early_deviation", early_alone},
               {"alone_period_s", alone.back()}};
  const bool jerky = early > kJerky, stable = late<kSteady, by_feedback = early> early_alone;
  c.verdict = jerky && stable && by_feedback ? Verdict::kReproduced
              : stable                       ? Verdict::kPartly
                                             : Verdict::kNotReproduced;
  c.why = fmt::format(
      "The first cycles are {} irregular ({} against {}), the rhythm {} ({} "
      "against {}), and the start-up is {} than the CPG's alone.",
      jerky ? "markedly" : "not markedly", pct(early), pct(kJerky),
      stable ? "settles" : "does not settle", pct(late), pct(kSteady),
      by_feedback ? "more irregular" : "no more irregular");
  return c;
}

Claim checkC7(const ClaimContext& ctx) {
  Claim c = makeClaim("C7", ctx);
  c.thresholds = {
      {"start", kStart}, {"cycle_mismatch", kCycleMismatch}, {"cycles", double(kConvergedCycles)}};
  if (judgeFailedWalk(ctx, c)) return c;
  const auto& t = column(ctx, walklog::time());
  const auto per = calcCyclePeriods(t, column(ctx, walklog::thetaHat(kLeftHip)));
  if (per.size() < size_t(kMinCycles)) {
    c.measured = fmt::format("{} NO cycles, fewer than {}", per.size(), kMinCycles);
    c.numbers = {{"cycles", double(per.size())}};
    c.verdict = Verdict::kNotReproduced;
    c.why = "Too few cycles to see a limit cycle.";
    return c;
  }
  double T = 0;
  for (size_t i = per.size() - 10; i < per.size(); ++i) T += per[i] / 10;
  double start = 0, worst_hip = 0, worst_other = 0;
  for (int j : {kLHipPitch, kRHipPitch, kLKnee, kRKnee, kLAnklePitch, kRAnklePitch}) {
    const auto& q = column(ctx, walklog::q(j));
    double m = 0;  // the largest over the last cycles
    for (size_t back = 0; back < kConvergedCycles; ++back) {
      const double mb = calcCycleMismatch(t, q, T, back);
      m = std::isfinite(mb) ? std::max(m, mb) : INFINITY;
    }
    const bool hip = j == kLHipPitch || j == kRHipPitch;
    double& worst = hip ? worst_hip : worst_other;
    worst = std::isfinite(m) ? std::max(worst, m) : INFINITY;
    if (hip) start = std::max({start, std::fabs(q[0]), std::fabs(column(ctx, walklog::qd(j))[0])});
  }
  c.measured = fmt::format(
      "start {:.1g}; largest mismatch of the last {} cycles, each against the one before: hips "
      "{}, knees and ankles {} (cycle {:.3f} s)",
      start, kConvergedCycles, pct(worst_hip), pct(worst_other), T);
  c.numbers = {{"start", start},
               {"hip_mismatch", worst_hip},
               {"other_mismatch", worst_other},
               {"cycle_s", T}};
  const bool origin = start < kStart, hips = worst_hip < kCycleMismatch,
             others = worst_other < kCycleMismatch;
  c.verdict = origin && hips && others ? Verdict::kReproduced
              : origin && hips         ? Verdict::kPartly
                                       : Verdict::kNotReproduced;
  c.why = fmt::format(
      "The hips start {} the origin; the hips {} and the knees and ankles {} onto "
      "a periodic orbit.",
      origin ? "at" : "away from", hips ? "settle" : "do not settle",
      others ? "settle" : "do not settle");
  return c;
}

Claim checkC10(const ClaimContext& ctx) {
  Claim c = makeClaim("C10", ctx);
  c.readings.clear();  // the CPG alone: only its time constants' reading applies
  for (const auto& r : calcReadings(ctx.params))
    if (r == "A1") c.readings.push_back(r);
  if (ctx.cpg_readings.size() < 2) throw ClaimError("claim check not computable: CPG readings");
  auto value = [](const std::map<std::string, double>& row, const std::string& k) {
    const auto it = row.find(k);
    if (it == row.end()) throw ClaimError("claim check not computable: no column " + k);
    return it->second;
  };
  const auto &a = ctx.cpg_readings[0], &b = ctx.cpg_readings[1];
  auto describe = [&](const std::map<std::string, double>& r) {
    return fmt::format(
        "tau = {} s, tau' = {} s: needs w_ef > {:.3f}, w_ef = {}: {}; the network {}",
        value(r, "tau_s"), value(r, "tau_adapt_s"), value(r, "condition_w_ef_min"),
        ctx.params.cpg.w_ef, value(r, "isolated_inside_region") > 0.5 ? "inside" : "outside",
        value(r, "network_oscillates") > 0.5
            ? fmt::format("oscillates (period {:.3f} s)", value(r, "network_period_s"))
            : std::string("does not oscillate"));
  };
  c.measured = "reading used: " + describe(a) + ". Other order: " + describe(b);
  if (ctx.cpg_readings.size() > 2)  // cpg_time_constants' third row: the printed form
    c.measured +=
        ". Other order with eq. 2 driven by u (the printed form): " +
        describe(ctx.cpg_readings[2]) +
        fmt::format(" (one NO alone {})", value(ctx.cpg_readings[2], "isolated_oscillates") > 0.5
                                              ? "oscillates"
                                              : "does not oscillate");
  const bool inside = value(a, "isolated_inside_region") > 0.5,
             osc = value(a, "network_oscillates") > 0.5;
  c.numbers = {{"w_ef_min", value(a, "condition_w_ef_min")},
               {"inside", double(inside)},
               {"network_oscillates", double(osc)},
               {"other_w_ef_min", value(b, "condition_w_ef_min")},
               {"other_inside", value(b, "isolated_inside_region")},
               {"other_network_oscillates", value(b, "network_oscillates")}};
  c.verdict = inside && osc ? Verdict::kReproduced
              : osc         ? Verdict::kPartly
                            : Verdict::kNotReproduced;
  c.why = fmt::format(
      "Under the reading used the condition {} and the network {}; under the "
      "other order the condition {} and the network {}.",
      inside ? "holds" : "fails", osc ? "oscillates" : "does not oscillate",
      value(b, "isolated_inside_region") > 0.5 ? "holds" : "fails",
      value(b, "network_oscillates") > 0.5 ? "oscillates" : "does not oscillate");
  return c;
}

namespace {
// C16's measure: the four NOs' periods and phases behind the left hip NO, from cycle `skip` on
struct FixedRhythm {
  bool enough = false;         // every NO has at least three cycles and lags
  double period_spread = NAN;  // [-] max over the NOs of (max - min) / median of the periods
  double phase_spread = NAN;   // [cycle] max deviation of a lag from its median
  std::string phases;          // "left knee 0.250, right hip 0.500, ..."
};

}  // namespace

namespace {
FixedRhythm calcFixedRhythm(const std::array<std::vector<double>, 4>& up, size_t skip) {
  static const char* names[] = {"left hip", "left knee", "right hip", "right knee"};
  FixedRhythm f;
  const auto& ref = up[kLeftHip];
  double period_spread = 0, phase_spread = 0;
  std::vector<std::string> phases;
  for (int o = 0; o < 4; ++o) {
    std::vector<double> periods, lag;
    for (size_t i = skip + 1; i < up[o].size(); ++i) periods.push_back(up[o][i] - up[o][i - 1]);
    if (periods.size() < 3) return f;
    const double m = calcMedian(periods);
    period_spread = std::max(period_spread, (*std::max_element(periods.begin(), periods.end()) -
                                             *std::min_element(periods.begin(), periods.end())) /
                                                m);
    if (o == kLeftHip) continue;
    // each crossing of this NO: its lag behind the left hip's last crossing, in cycles
    for (size_t i = skip; i < up[o].size(); ++i) {
      const size_t j = std::upper_bound(ref.begin(), ref.end(), up[o][i]) - ref.begin();
      if (j == 0 || j >= ref.size()) continue;
      lag.push_back((up[o][i] - ref[j - 1]) / (ref[j] - ref[j - 1]));
    }
    if (lag.size() < 3) return f;
    // the median lag modulo 1 (unwrapped about the last one)
    std::vector<double> d;
    for (double x : lag) d.push_back(x - lag.back() - std::floor(x - lag.back() + 0.5));
    const double lm = calcMedian(d);
    for (double x : d) phase_spread = std::max(phase_spread, std::fabs(x - lm));
    const double mean = lag.back() + lm;
    phases.push_back(fmt::format("{} {}", names[o], num(mean - std::floor(mean), "{:.3f}")));
  }
  f.enough = true;
  f.period_spread = period_spread;
  f.phase_spread = phase_spread;
  f.phases = joined(phases, ", ");
  return f;
}

}  // namespace

Claim checkC16(const ClaimContext& ctx) {
  Claim c = makeClaim("C16", ctx);
  c.thresholds = {{"max_period_spread", kMaxPeriodSpread}, {"max_phase_spread", kMaxPhaseSpread}};
  const FixedRhythm alone = calcFixedRhythm(ctx.cpg_alone.up, kSkipCycles);
  const auto text = [](const FixedRhythm& f) {
    return f.enough ? fmt::format(
                          "periods vary by {} at most; phase behind the left hip NO: {} "
                          "(cycles), each varying by {} cycle at most",
                          pct(f.period_spread), f.phases, num(f.phase_spread, "{:.4f}"))
                    : std::string("no sustained oscillation");
  };
  c.numbers = {{"alone_period_spread", alone.period_spread},
               {"alone_phase_spread", alone.phase_spread}};
  if (judgeFailedWalk(ctx, c)) return c;
  // the NOs with the robot (the paper's sentence: "the interconnection of these neurons and the
  // dynamic system"): the main walk's second half, from its log
  const auto& t = column(ctx, walklog::time());
  std::array<std::vector<double>, 4> up;
  for (int o = 0; o < 4; ++o)
    for (double x : calcUpCrossings(t, column(ctx, walklog::thetaHat(o))))
      if (x >= 0.5 * ctx.main.t_end) up[o].push_back(x);
  const FixedRhythm walk = calcFixedRhythm(up, 0);
  c.numbers.push_back({"period_spread", walk.period_spread});
  c.numbers.push_back({"phase_spread", walk.phase_spread});
  c.measured = fmt::format(
      "with the robot (the main walk's second half): {}; the CPG alone (from "
      "its {}th cycle): {}",
      text(walk), kSkipCycles + 1, text(alone));
  const bool fixed_period = walk.enough && walk.period_spread < kMaxPeriodSpread,
             fixed_phase = walk.enough && walk.phase_spread < kMaxPhaseSpread;
  c.verdict = fixed_period && fixed_phase   ? Verdict::kReproduced
              : fixed_period || fixed_phase ? Verdict::kPartly
                                            : Verdict::kNotReproduced;
  c.why = fixed_period && fixed_phase ? "With the robot the four NOs keep one period and fixed "
                                        "phase differences."
          : !walk.enough              ? "The NOs do not oscillate through the walk's second half."
          : fixed_period              ? "The period is fixed, the phase differences are not."
          : fixed_phase               ? "The phase differences are fixed, the period is not."
                                      : "Neither the period nor the phase differences are fixed.";
  return c;
}

}  // namespace cpgwalk::claim_detail
