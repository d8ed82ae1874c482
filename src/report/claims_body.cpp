// The claims about what the body's controllers do: C4 (the torques are eqs. 6-9), C5 (the
// ankle's first step), C6, C8, C9, C11 (the walk needs the ankle controller, the feedback, the
// joint limits, the lateral PD).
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

Claim checkC4(const ClaimContext& ctx) {
  Claim c = makeClaim("C4", ctx);
  c.thresholds = {{"relative_residual", kResidual}};
  const Params& p = ctx.params;
  const auto& joint = kOscillatorJoints;  // driven by lh lk rh rk
  std::array<const std::vector<double>*, 4> hat, q, qd, tau;
  for (int i = 0; i < 4; ++i) {
    hat[i] = &column(ctx, walklog::thetaHat(i));
    q[i] = &column(ctx, walklog::q(joint[i]));
    qd[i] = &column(ctx, walklog::qd(joint[i]));
    tau[i] = &column(ctx, walklog::tau(joint[i]));
  }
  // residual and peak torque: [0] hips, [1] knees
  std::array<double, 2> res{}, peak{};
  std::array<std::vector<double>, 4> refs;
  for (size_t k = 0; k < ctx.walk->rows(); ++k) {
    std::array<double, 4> h, a, r;
    for (int i = 0; i < 4; ++i) h[i] = (*hat[i])[k], a[i] = (*q[i])[k], r[i] = (*qd[i])[k];
    const auto ref = calcJointReferences(p.torque, p.limits, h);
    const auto t = calcCpgJointTorques(p.torque, ref, a, r);
    for (int i = 0; i < 4; ++i) {
      res[i % 2] = std::max(res[i % 2], std::fabs((*tau[i])[k] - t[i]));
      peak[i % 2] = std::max(peak[i % 2], std::fabs((*tau[i])[k]));
      refs[i].push_back(ref[i]);
    }
  }
  std::array<double, 2> rel;
  for (int j = 0; j < 2; ++j) rel[j] = peak[j] > 0 ? res[j] / peak[j] : NAN;
  std::vector<std::string> corrs;
  for (int i = 0; i < 4; ++i) {
    const double r = calcCorrelation(*q[i], refs[i]);
    corrs.push_back(fmt::format("{} {}", kJointNames[joint[i]], num(r, "{:.2f}")));
    c.numbers.push_back({std::string("correlation_") + kJointNames[joint[i]], r});
  }
  // "directly": eqs. 8-9 take the NO output as the reference in rad; a scale is a departure
  const double knee_scale = p.torque.output_scale * p.torque.knee_scale_ratio;
  std::vector<std::string> scales;
  if (p.torque.output_scale != 1.0) scales.push_back("A7");
  if (p.torque.knee_scale_ratio != 1.0) scales.push_back("A16");
  c.measured = fmt::format(
      "largest torque residual: hips {:.2g} N m of {:.3g} N m, knees {:.2g} N m of {:.3g} N m; "
      "reference = {} x NO output at the hips, {:.6g} x at the knees ({}; limits.mode {}); "
      "angle-reference correlation: {}",
      res[0], peak[0], res[1], peak[1], p.torque.output_scale, knee_scale,
      scales.empty() ? std::string("directly, as eqs. 8-9 print")
                     : "not directly: departures " + joined(scales, ", ") + ", eqs. 8-9 print 1",
      getLimitModeName(p.limits.mode), joined(corrs, ", "));
  c.numbers.push_back({"knee_scale", knee_scale});
  c.numbers.push_back({"relative_residual_hips", rel[0]});
  c.numbers.push_back({"relative_residual_knees", rel[1]});
  c.numbers.push_back({"output_scale", p.torque.output_scale});
  const bool hips = rel[0] < kResidual, knees = rel[1] < kResidual;
  c.verdict = hips && knees   ? Verdict::kReproduced
              : hips || knees ? Verdict::kPartly
                              : Verdict::kNotReproduced;
  const std::string scale = p.torque.output_scale != 1.0
                                ? fmt::format(", scaled by {} (A7)", p.torque.output_scale)
                                : std::string();
  c.why = !hips && !knees ? "Neither the hip nor the knee torques are eqs. 6-9 of the logged NO "
                            "outputs: something else drives them."
                          : fmt::format(
                                "The logged {} torques are eqs. 6-9 of the logged NO "
                                "outputs{}{}.",
                                hips && knees ? "hip and knee"
                                : hips        ? "hip"
                                              : "knee",
                                scale,
                                hips && knees ? ""
                                : hips        ? "; the knee torques are not"
                                              : "; the hip torques are not");
  return c;
}

Claim checkC5(const ClaimContext& ctx) {
  Claim c = makeClaim("C5", ctx);
  c.thresholds = {{"first_over_steady", kAnkleRise}};
  const GaitSummary& g = ctx.gait;
  const auto& t = column(ctx, walklog::time());
  const double t_end = t.back();
  std::array<double, 2> ratio{NAN, NAN};
  const double t1 = g.touchdowns.empty() ? NAN : g.touchdowns.front().t;
  for (int side = 0; side < 2 && std::isfinite(t1); ++side) {
    const auto& tau = column(ctx, walklog::tau(legJoint(side, 3)));
    double first = 0;
    for (size_t k = 0; k < t.size() && t[k] <= t1; ++k) first = std::max(first, std::fabs(tau[k]));
    std::vector<double> peaks;
    size_t k = 0;
    for (size_t i = 1; i < g.touchdowns.size(); ++i) {
      const double a = g.touchdowns[i - 1].t, b = g.touchdowns[i].t;
      if (a < t_end / 2) continue;
      double m = 0;
      while (k < t.size() && t[k] < a) ++k;
      for (size_t j = k; j < t.size() && t[j] < b; ++j) m = std::max(m, std::fabs(tau[j]));
      peaks.push_back(m);
    }
    if (peaks.empty()) break;
    ratio[side] = first / calcMedian(peaks);
  }
  c.numbers = {{"ratio_l", ratio[0]}, {"ratio_r", ratio[1]}, {"first_touchdown_s", t1}};
  if (!std::isfinite(ratio[0]) || !std::isfinite(ratio[1])) {
    c.measured = fmt::format("{} touchdowns, no steady strides in the second half ({})",
                             g.touchdowns.size(), calcOutcomeText(ctx.main));
    c.verdict = Verdict::kNotReproduced;
    c.why = "There is no steady gait to compare the first step with.";
    return c;
  }
  c.measured = fmt::format(
      "first-step peak over steady peak: left {:.2f}, right {:.2f} (first touchdown at {:.2f} s)",
      ratio[0], ratio[1], t1);
  const int n = (ratio[0] >= kAnkleRise) + (ratio[1] >= kAnkleRise);
  c.verdict = n == 2 ? Verdict::kReproduced : n == 1 ? Verdict::kPartly : Verdict::kNotReproduced;
  c.why = fmt::format(
      "The first step's ankle torque is {:.2f} and {:.2f} times the steady peak "
      "({} of 2 legs at {} or more).",
      ratio[0], ratio[1], n, kAnkleRise);
  return c;
}

Claim checkC6(const ClaimContext& ctx) {
  return checkNeeded(ctx, makeClaim("C6", ctx), kNoAnkle, "without the ankle controller");
}

Claim checkC8(const ClaimContext& ctx) {
  Claim c = checkNeeded(ctx, makeClaim("C8", ctx), kNoFeedback, "without feedback");
  const WalkOutcome& v = variant(ctx, kNoFeedback);
  const double stride = measure(v, "stride_period_s"), hip = measure(v, "hip_period_s");
  c.measured += fmt::format("; its stride period {} s, hip rhythm {} s", num(stride), num(hip));
  c.numbers.push_back({"variant_stride_period_s", stride});
  c.numbers.push_back({"variant_hip_period_s", hip});
  return c;
}

namespace {
// C9 over limit_sweep's grid: the walks that complete with and without the paper's limits,
// counted over the cells where the limits engage; a cell is decided by the limits when its two
// walks differ (one completes and the other does not, or one stands kLongerUp times as long)
Claim checkC9Sweep(const ClaimContext& ctx, Claim c) {
  int engaged = 0, with = 0, without = 0, longer = 0, pushed = 0, pushed_engaged = 0, decided = 0;
  double gain = 0.0;
  for (const auto& row : ctx.limit_sweep) {
    const bool push = row.count("push") && row.at("push") >= 0;
    pushed += push;
    if (row.at("engaged") < 1) continue;
    ++engaged;
    pushed_engaged += push;
    const bool a_done = row.at("with_completed") > 0, b_done = row.at("without_completed") > 0;
    with += a_done;
    without += b_done;
    const double a = row.at("with_t_end_s"), b = row.at("without_t_end_s");
    if (a > b) ++longer, gain = std::max(gain, a / b - 1);
    decided += a_done != b_done || a >= kLongerUp * b || b >= kLongerUp * a;
  }
  const WalkOutcome &stop = variant(ctx, kNoKneeStop), &none = variant(ctx, kNoLimits);
  c.numbers = {{"cells", double(ctx.limit_sweep.size())}, {"engaged_cells", double(engaged)},
               {"decided_cells", double(decided)},        {"survive_with", double(with)},
               {"survive_without", double(without)},      {"longer_with", double(longer)}};
  c.measured = fmt::format(
      "over {} cells of CPG demand (output scale x u0) and pushes ({} of them; limit_sweep), the "
      "limits engage (at a limit for >= 1 % of the walk) in {} ({} pushed): of those, {} "
      "complete with the paper's limits, {} without; with them the robot stands longer in {} (by "
      "{} at most); decided by the limits (one walk of the pair completes and the other does "
      "not, or one stands {}x as long): {}; without the knee stop alone: {}; without any limit "
      "or stop: {}",
      ctx.limit_sweep.size(), pushed, engaged, pushed_engaged, with, without, longer, pct(gain),
      kLongerUp, decided, outcomeText(stop), outcomeText(none));
  c.verdict = decided == 0     ? Verdict::kInconclusive
              : with > without ? Verdict::kReproduced
                               : Verdict::kNotReproduced;
  c.why = engaged == 0 ? "The paper's limits never engage in the sweep, so the claim is untested."
          : decided == 0
              ? fmt::format(
                    "The limits engage in {} cells, but no pair of walks differs by them (both "
                    "complete or both fall within {}x of each other's time): the sweep does not "
                    "decide the claim.",
                    engaged, kLongerUp)
          : with > without
              ? fmt::format("Walks survive in {} of {} with the limits, {} without.", with, engaged,
                            without)
              : fmt::format(
                    "Walks survive in {} of {} with the limits and {} without: the limits "
                    "do not keep the robot up where the CPG asks for more.",
                    with, engaged, without);
  return c;
}

}  // namespace

Claim checkC9(const ClaimContext& ctx) {
  Claim c = makeClaim("C9", ctx);
  c.thresholds = {{"longer_up_factor", kLongerUp}, {"engaged_fraction", 0.01}};
  if (!ctx.limit_sweep.empty()) return checkC9Sweep(ctx, c);
  std::vector<std::string> parts;
  int engaged = 0, kept = 0, helped = 0, harmed = 0;
  for (const auto& pr : getLimitPairs()) {
    const WalkOutcome &a = variant(ctx, pr.with), &b = variant(ctx, pr.without);
    const double t_lim = measure(a, "t_at_paper_limits_s");
    const bool eng = t_lim > 0;
    const bool keeps = eng && a.completed() && !b.completed();
    const bool helps = eng && !keeps && !b.completed() && a.t_end >= kLongerUp * b.t_end;
    const bool harms = eng && !a.completed() && b.t_end >= kLongerUp * a.t_end;
    engaged += eng;
    kept += keeps;
    helped += helps;
    harmed += harms;
    parts.push_back(fmt::format(
        "{}: {} (max |hip| {:.1f} deg, max knee {:.1f} deg, {:.2f} s at the limits); without "
        "them: {} (max |hip| {:.1f} deg)",
        pr.with, outcomeText(a), measure(a, "max_abs_hip_pitch_deg"), measure(a, "max_knee_deg"),
        t_lim, outcomeText(b), measure(b, "max_abs_hip_pitch_deg")));
    c.numbers.push_back({pr.with + ".t_at_limits_s", t_lim});
    c.numbers.push_back({pr.with + ".t_end_s", a.t_end});
    c.numbers.push_back({pr.without + ".t_end_s", b.t_end});
  }
  const WalkOutcome &stop = variant(ctx, kNoKneeStop), &none = variant(ctx, kNoLimits);
  parts.push_back("without the knee stop alone: " + outcomeText(stop) +
                  "; without any limit or stop: " + outcomeText(none));
  c.measured = joined(parts, "; ");
  c.numbers.push_back({"engaged_pairs", double(engaged)});
  c.numbers.push_back({"kept_up_pairs", double(kept)});
  c.numbers.push_back({"helped_pairs", double(helped)});
  c.numbers.push_back({"harmed_pairs", double(harmed)});
  // a pair decides the claim when the limits keep the robot up, help or harm in it
  c.verdict = kept + helped + harmed == 0 ? Verdict::kInconclusive
              : kept > 0 && harmed == 0   ? Verdict::kReproduced
              : kept + helped > harmed    ? Verdict::kPartly
                                          : Verdict::kNotReproduced;
  c.why = fmt::format(
      "The paper's limits engage in {} of {} pairs; they keep the robot up in {}, only delay its "
      "fall in {} and hasten it in {}{}. Without cpgwalk's knee stop alone the robot {}.",
      engaged, getLimitPairs().size(), kept, helped, harmed,
      kept + helped + harmed == 0 ? ": no pair decides the claim" : "", calcOutcomeText(stop));
  c.why += " (From the C9 limit pairs of the walk variants: limit_sweep was not run.)";
  return c;
}

Claim checkC11(const ClaimContext& ctx) {
  Claim c = makeClaim("C11", ctx);
  c.thresholds = {{"roll_factor", kRollFactor}};
  const WalkOutcome& v = variant(ctx, kNoLateral);
  const GaitSummary& g = ctx.gait;
  const double drift = g.distance_m > 0 ? g.lateral_drift_m / g.distance_m : NAN;
  const double roll = g.max_abs_roll_rad * kDeg, v_roll = measure(v, "max_abs_trunk_roll_deg");
  c.measured = fmt::format(
      "main walk {}: max roll {} deg, drift {}; without the lateral PD: {}, {} (max roll {:.1f} "
      "deg)",
      calcOutcomeText(ctx.main), num(roll, "{:.1f}"), pct(drift), calcOutcomeText(v),
      walkLevelsText(v.walks_as_paper, v.walks), v_roll);
  c.numbers = {{"max_abs_roll_deg", roll},
               {"drift_ratio", drift},
               {"variant_t_end_s", v.t_end},
               {"variant_walks", double(v.walks_as_paper)},
               {"variant_max_abs_roll_deg", v_roll}};
  const bool small =
      ctx.main.completed() && ctx.criteria.passes("roll") && ctx.criteria.passes("drift");
  const bool needed = !v.walks_as_paper || v_roll > kRollFactor * roll;
  c.verdict = small && needed ? Verdict::kReproduced
              : small         ? Verdict::kPartly
                              : Verdict::kNotReproduced;
  c.why = fmt::format(
      "The main walk's lateral motion is {}; without the lateral PD the robot {}{}.",
      small ? "small" : "not small (or the walk did not last)", calcOutcomeText(v),
      v.walks_as_paper ? fmt::format(" and walks as the paper says{}",
                                     v_roll > kRollFactor * roll ? ", rolling more" : "")
                       : " and does not walk as the paper says");
  return c;
}

}  // namespace cpgwalk::claim_detail
