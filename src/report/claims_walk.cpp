// The claims about the main walk: C1 (it walks as the paper says), C1p (planted), C2 (the CPG
// entrains to it).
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

Claim checkC1(const ClaimContext& ctx) {
  Claim c = makeClaim("C1", ctx);
  const GaitSummary& g = ctx.gait;
  const WalkCriteria& w = ctx.params.criteria;
  const WalkVerdict v = calcPaperWalkVerdict(g, ctx.main.completed(), w);
  c.thresholds = {{"paper_min_speed_mps", w.paper_min_speed_mps},
                  {"min_stances", double(w.min_stances)},
                  {"max_flight_fraction", w.max_flight_fraction}};
  c.numbers = {{"t_end_s", ctx.main.t_end},
               {"speed_mps", g.speed_mps},
               {"flight_fraction", g.flight_fraction},
               {"stances", double(g.footfall.stances)},
               {"stride_period_s", g.stride_period_s},
               {"walks_as_paper", double(v.walks())}};
  std::vector<std::string> checks, failed;
  for (const auto& k : v.checks) {
    checks.push_back(k.text);
    if (!k.pass) failed.push_back(k.text);
  }
  // the touchdowns of each foot over the second half: a walk that moves on one foot's steps
  // alone (the other dragged or held) is no walk at any level
  std::array<int, 2> foot_steps{0, 0};
  for (const Touchdown& d : g.touchdowns)
    if (d.t >= 0.5 * ctx.main.t_end) ++foot_steps[d.side];
  const bool both_step = foot_steps[0] >= kMinFootSteps && foot_steps[1] >= kMinFootSteps;
  c.thresholds.push_back({"min_foot_steps", double(kMinFootSteps)});
  c.numbers.push_back({"left_steps", double(foot_steps[0])});
  c.numbers.push_back({"right_steps", double(foot_steps[1])});
  c.measured = calcOutcomeText(ctx.main) + "; " + joined(checks, ", ") +
               fmt::format(", touchdowns in the second half: left {}, right {} (>= {} each)",
                           foot_steps[0], foot_steps[1], kMinFootSteps) +
               " (" + calcGaitSourceText(ctx) + ")";
  // partly: it completes, both feet step and it gets forward at the paper-level speed, but
  // misses another check (clearance, slide, hops, scuffs, alternation); stepping in place is
  // no walk
  const bool progresses = v.passes("speed");
  c.verdict = v.walks()                                         ? Verdict::kReproduced
              : ctx.main.completed() && both_step && progresses ? Verdict::kPartly
                                                                : Verdict::kNotReproduced;
  const std::string one_foot = fmt::format(
      "the {} foot touches down {} times in the second half (fewer than {}): it does not step",
      foot_steps[0] < kMinFootSteps ? "left" : "right", std::min(foot_steps[0], foot_steps[1]),
      kMinFootSteps);
  c.why = v.walks() ? "The main walk completes, progresses forward and steps alternately without "
                      "flight."
          : !ctx.main.completed() ? "The main walk " + calcOutcomeText(ctx.main) + "."
          : !both_step            ? "The main walk completes, but " + one_foot +
                             "; it misses: " + joined(failed, "; ") + "."
          : !progresses ? "The main walk completes and both feet step, but it does not get "
                          "forward (it steps in place): " +
                              joined(failed, "; ") + "."
                        : "The main walk completes but misses: " + joined(failed, "; ") + ".";
  return c;
}

namespace {
// the loaded contacts per stance at most, named by what it is measured on: every sample when
// the context has them (a one-sample unload at toe-off counts), else the log's rows
std::string calcContactsText(const ClaimContext& ctx) {
  return ctx.sample.present ? fmt::format(
                                  "{} loaded contacts at most (every 0.5 ms sample; a one-sample "
                                  "rebound of the load at toe-off counts as a contact)",
                                  ctx.sample.gait.footfall.max_contacts)
                            : fmt::format("{} loaded contacts at most (the log's rows)",
                                          ctx.gait.footfall.max_contacts);
}

}  // namespace

Claim checkC1p(const ClaimContext& ctx) {
  Claim c = makeClaim("C1p", ctx);
  const GaitSummary& g = ctx.gait;
  const WalkVerdict& v = ctx.criteria;
  const double drift = g.distance_m > 0 ? g.lateral_drift_m / g.distance_m : NAN;
  const double hip_period =
      calcRhythmPeriod(column(ctx, walklog::time()), column(ctx, walklog::thetaHat(kLeftHip)));
  c.measured = fmt::format(
      "{}; {} m at {} m/s, flight {}, drift {} of the distance, max roll {} deg, swing {} / {}; "
      "the feet slide {} m (weight-weighted); stride period {} s, hip rhythm {} s ({})",
      calcOutcomeText(ctx.main), num(g.distance_m, "{:.2f}"), num(g.speed_mps),
      pct(g.flight_fraction), pct(drift), num(g.max_abs_roll_rad * kDeg, "{:.1f}"),
      pct(g.swing_fraction[0]), pct(g.swing_fraction[1]), num(g.slip_distance_m, "{:.2f}"),
      num(g.stride_period_s), num(hip_period), calcGaitSourceText(ctx));
  c.numbers = {{"t_end_s", ctx.main.t_end},
               {"distance_m", g.distance_m},
               {"speed_mps", g.speed_mps},
               {"flight_fraction", g.flight_fraction},
               {"drift_ratio", drift},
               {"max_abs_roll_deg", g.max_abs_roll_rad * kDeg},
               {"swing_l", g.swing_fraction[0]},
               {"swing_r", g.swing_fraction[1]},
               {"slip_distance_m", g.slip_distance_m},
               {"stride_period_s", g.stride_period_s},
               {"hip_period_s", hip_period}};
  std::vector<std::string> failed, frictions;
  for (const auto& k : v.checks)
    if (!k.pass) failed.push_back(k.text);
  for (const std::string& f : getFrictionVariants()) {
    const WalkOutcome& w = variant(ctx, f);
    c.numbers.push_back({f + "_walks", double(w.walks)});
    if (!w.walks) frictions.push_back(f + ": " + outcomeText(w));
  }
  const FootfallSummary& ff = g.footfall;
  c.measured += fmt::format(
      "; per stance {}, {} in-stance hops, {} scuffs, slide {} mm "
      "(90th percentile) of a {} mm stride, swing clearance {} mm (10th percentile), duty factor "
      "{}; {}",
      calcContactsText(ctx), ff.hops, ff.scuffs, num(1000 * ff.slide_p90, "{:.1f}"),
      num(1000 * ff.stride_length, "{:.0f}"), num(1000 * ff.clearance_p10, "{:.1f}"),
      num(ff.duty_factor, "{:.2f}"),
      frictions.empty() ? "walks as " + joined(getFrictionVariants(), ", ") + " too"
                        : joined(frictions, "; "));
  for (const auto& [name, value] : std::vector<std::pair<std::string, double>>{
           {"max_contacts_per_stance",
            ctx.sample.present ? ctx.sample.gait.footfall.max_contacts : ff.max_contacts},
           {"in_stance_hops", ff.hops},
           {"scuffs", ff.scuffs},
           {"slide_p90_m", ff.slide_p90},
           {"stride_length_m", ff.stride_length},
           {"clearance_p10_m", ff.clearance_p10},
           {"duty_factor", ff.duty_factor}})
    c.numbers.push_back({name, value});
  const bool robust = frictions.empty();
  // stricter than C1, never above it: a walk that is no walk as the paper says (it steps in
  // place, on one foot, or falls) is not a partly planted one
  const bool some_walk = checkC1(ctx).verdict != Verdict::kNotReproduced;
  c.verdict = v.walks() && robust                 ? Verdict::kReproduced
              : ctx.main.completed() && some_walk ? Verdict::kPartly
                                                  : Verdict::kNotReproduced;
  c.why = v.walks() && robust
              ? "The main walk completes and meets every walking criterion, also as " +
                    joined(getFrictionVariants(), ", ") + "."
          : v.walks() ? "The main walk meets every walking criterion, but not at every friction: " +
                            joined(frictions, "; ") + "."
          : ctx.main.completed() && !some_walk
              ? "The main walk completes but is no walk as the paper says (C1 not reproduced); "
                "it misses: " +
                    joined(failed, "; ") + "."
          : ctx.main.completed()
              ? "The main walk completes but misses walking criteria: " + joined(failed, "; ") + "."
              : "The main walk " + calcOutcomeText(ctx.main) + ".";
  return c;
}

Claim checkC2(const ClaimContext& ctx) {
  Claim c = makeClaim("C2", ctx);
  const AnalysisParams& a = ctx.params.analysis;
  c.thresholds = {{"entrained_by_step", kEntrainedBy},
                  {"entrained_late_step", kEntrainedLate},
                  {"period_tolerance", a.entrain_period_tolerance},
                  {"phase_tolerance", a.entrain_phase_tolerance}};
  if (judgeFailedWalk(ctx, c)) return c;
  std::string source;
  const Entrainment e = calcClaimEntrainment(ctx, &source);
  const auto step = [](int k) { return k > 0 ? double(k) : NAN; };
  const int both = e.no_step > 0 && e.phase_step > 0 ? std::max(e.no_step, e.phase_step) : -1;
  const double free_period =
      ctx.cpg_alone.zero_periods.empty() ? NAN : calcMedian(ctx.cpg_alone.zero_periods);
  const double first = e.no_periods.empty() ? NAN : e.no_periods.front();
  c.numbers = {{"entrainment_step", step(both)},
               {"no_step", step(e.no_step)},
               {"phase_step", step(e.phase_step)},
               {"stride_step", step(e.stride_step)},
               {"free_no_period_s", free_period},
               {"first_no_period_s", first},
               {"no_period_s", e.no_period},
               {"stride_period_s", e.stride_period},
               {"locked", double(e.locked)},
               {"no_scatter", e.no_scatter},
               {"phase_l", e.phase[0]},
               {"phase_r", e.phase[1]},
               {"phase_scatter", e.phase_scatter}};
  const auto stepText = [](int k) {
    return k > 0 ? fmt::format("from step {}", k) : std::string("never");
  };
  c.measured = fmt::format(
      "{}: the left hip NO's cycle {} s alone (the free CPG), {} s in the walk's first cycle "
      "(from t = {} s), final {} s, within {} of it {} (steady scatter {}); {} the stride period "
      "{} s; each touchdown's phase in its NO cycle: final {} (left) and {} (right) of a cycle, "
      "within {} cycle {} (steady scatter {} cycle); the stride period within {} of its final "
      "value {}",
      source, num(free_period), num(first),
      num(e.no_starts.empty() ? NAN : e.no_starts[0], "{:.2f}"), num(e.no_period, "{:.4f}"),
      pct(a.entrain_period_tolerance), stepText(e.no_step), pct(e.no_scatter),
      e.locked ? "locked to" : "NOT locked to", num(e.stride_period, "{:.4f}"),
      num(e.phase[0], "{:.3f}"), num(e.phase[1], "{:.3f}"), num(a.entrain_phase_tolerance),
      stepText(e.phase_step), num(e.phase_scatter, "{:.4f}"), pct(a.stride_tolerance),
      stepText(e.stride_step));
  const bool walks =
      calcPaperWalkVerdict(ctx.gait, ctx.main.completed(), ctx.params.criteria).walks();
  if (!walks) c.measured += "; does not walk as the paper says";
  c.verdict = walks && isEntrainedAsPaper(e) ? Verdict::kReproduced
              : e.locked && both > 0 && (!walks || both <= kEntrainedLate)
                  ? Verdict::kPartly
                  : Verdict::kNotReproduced;
  // the verdict rests on the CPG's own measures (the claim is about the CPG); the stride period
  // is the body's, reported beside them
  c.why = !e.locked
              ? "The CPG does not run at the body's rhythm: its final NO period is not the stride "
                "period, so it is not entrained."
          : both <= 0 ? "The NO period or the touchdown phase never settles within its tolerance."
          : !walks    ? fmt::format(
                            "The CPG locks by step {}, but the robot does not walk as the "
                               "paper says.",
                            both)
          : both <= kEntrainedBy
              ? fmt::format(
                    "The CPG locks to the body's rhythm (NO period by step {}, touchdown "
                    "phase by step {}), within the paper's three steps.",
                    e.no_step, e.phase_step)
              : fmt::format(
                    "The CPG locks to the body's rhythm, but its touchdown phase settles "
                    "only by step {} (NO period by step {}), later than the paper's three "
                    "steps.",
                    e.phase_step, e.no_step);
  return c;
}

}  // namespace cpgwalk::claim_detail
