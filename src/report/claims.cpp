#include "report/claims.hpp"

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
#include "report/limit_use.hpp"
#include "report/log_access.hpp"
#include "report/signals.hpp"
#include "report/variants.hpp"
#include "robot/walk_log.hpp"
#include "util/crossing.hpp"

namespace cpgwalk {

namespace {

constexpr double kDeg = kDegPerRad;  // [deg/rad]

// thresholds fixed in advance (stated in each check's text)
constexpr int kEntrainedBy = kEntrainedByStep;  // C2: reproduced if entrained by this step
constexpr int kEntrainedLate = 8;               // C2: partly if by this one
constexpr double kSmoothFrom = 3.0;             // C14: the joint angles after the start [s]
constexpr double kSmoothWindow = 0.05;          // C14: the moving average's window [s]
constexpr double kMaxRoughness = 0.01;          // C14: rms left out, of the range [-]
constexpr double kMaxMismatch = 0.05;           // C14: last stride against the one before [-]
constexpr double kMinPeriodChange = 0.002;      // C15: stride period change over the slopes [s]
constexpr size_t kSkipCycles = 3;               // C16: the CPG's first cycles left out
constexpr double kMaxPeriodSpread = 0.01;       // C16: (max - min) / median of the periods [-]
constexpr double kMaxPhaseSpread = 0.01;        // C16: phase behind the left hip NO [cycle]
constexpr double kJerky = 0.05;                 // C3: first three cycles deviate more
constexpr double kSteady = 0.01;                // C3: last ten cycles deviate less
constexpr int kMinCycles = 14;                  // C3, C7: cycles needed
constexpr double kResidual = 1e-6;              // C4: relative torque residual at round-off
constexpr double kAnkleRise = 1.5;              // C5: first-step peak over steady peak
constexpr double kStart = 1e-9;                 // C7: at the origin
constexpr double kCycleMismatch = 0.02;         // C7: last cycle against the one before
constexpr double kLongerUp = 1.25;              // C9: limits prolong standing by this factor
constexpr double kRollFactor = 2.0;     // C11: without the lateral PD it rolls this much more
constexpr int kMinFootSteps = 3;        // C1: touchdowns of each foot in the second half
constexpr size_t kConvergedCycles = 5;  // C7: the last cycles, each against the one before
constexpr double kMinAngleScale = 0.1;  // C13: the return map's angle unit at least [rad]
// a walk map's column of each cell's return-map period [strides] (0: no cycle)
constexpr const char* kCyclePeriodColumn = "limit_cycle_strides";

std::string num(double x, const char* f = "{:.3f}") {
  return std::isfinite(x) ? fmt::format(fmt::runtime(f), x) : std::string("n/a");
}

std::string pct(double x) {
  return std::isfinite(x) ? fmt::format("{:.1f} %", 100 * x) : std::string("n/a");
}

std::string joined(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

// the ablation variants the claims read (data/params/variants.toml)
constexpr const char* kNoAnkle = "no-ankle-controller";  // C6
constexpr const char* kNoFeedback = "no-feedback";       // C8
constexpr const char* kNoKneeStop = "no-knee-stop";      // C9
constexpr const char* kNoLimits = "no-joint-limits";     // C9
constexpr const char* kNoLateral = "no-lateral-pd";      // C11

const WalkOutcome& variant(const ClaimContext& c, const std::string& name) {
  const auto it = c.variants.find(name);
  if (it == c.variants.end()) throw ClaimError("claim check not computable: no variant " + name);
  return it->second;
}

double measure(const WalkOutcome& w, const std::string& key) {
  try {
    return w.getMeasure(key);
  } catch (const OutputError& e) {
    throw ClaimError(std::string("claim check not computable: ") + e.what());
  }
}

const std::vector<double>& column(const ClaimContext& c, const std::string& name) {
  try {
    return getLogColumn(*c.walk, name);
  } catch (const OutputError& e) {
    throw ClaimError(std::string("claim check not computable: ") + e.what());
  }
}

// "completed 30.0 s, walks" / "fell at 1.18 s (legs splayed ...), does not walk"
std::string outcomeText(const WalkOutcome& w) {
  return calcOutcomeText(w) + (w.walks ? ", walks" : ", does not walk");
}

// what the paper claims, where, and the check with its thresholds: data/params/claims.toml, one
// [[claim]] per claim in the report's order
struct ClaimText {
  std::string id;
  std::string section;
  std::string paper;
  std::string check;
};

// checks of the package's own consistency, not reproductions of a result: C4 (the torques are
// eqs. 6-9 of the logged outputs) and C10 (Table II inside Matsuoka's region, under the
// departure A1, which swaps the printed time constants after Matsuoka 1985)
bool isConsistencyCheck(const std::string& id) {
  return id == "C4" || id == "C10";
}

// the values a claim's check text names ({name}, data/params/claims.toml): the checks' thresholds
// and the parameter file's walking criteria
fmt::dynamic_format_arg_store<fmt::format_context> calcClaimTextArgs() {
  const WalkCriteria w = defaultParams().criteria;
  const ReturnMapOptions o;
  fmt::dynamic_format_arg_store<fmt::format_context> a;
  // C1, C1p: the walking criteria ([criteria])
  a.push_back(fmt::arg("paper_min_speed", w.paper_min_speed_mps));
  a.push_back(fmt::arg("paper_min_clearance_mm", 1000 * w.paper_min_clearance_m));
  a.push_back(fmt::arg("paper_max_slide", w.paper_max_slide_ratio));
  a.push_back(fmt::arg("paper_max_hops", w.paper_max_hops));
  a.push_back(fmt::arg("paper_max_scuffs", w.paper_max_scuffs));
  a.push_back(fmt::arg("min_stances", w.min_stances));
  a.push_back(fmt::arg("min_speed", w.min_speed_mps));
  a.push_back(fmt::arg("max_flight_pct", 100 * w.max_flight_fraction));
  a.push_back(fmt::arg("max_drift_pct", 100 * w.max_drift_ratio));
  a.push_back(fmt::arg("max_roll_deg", w.max_roll * kDeg));
  a.push_back(fmt::arg("max_slide_pct", 100 * w.max_slide_ratio));
  a.push_back(fmt::arg("min_clearance_mm", 1000 * w.min_clearance_m));
  a.push_back(fmt::arg("robust_slide_pct", 100 * w.robust_slide_ratio));
  a.push_back(fmt::arg("friction_variants", joined(getFrictionVariants(), ", ")));
  a.push_back(fmt::arg("min_foot_steps", kMinFootSteps));
  // the checks' own thresholds (the constants above)
  a.push_back(fmt::arg("entrained_by", kEntrainedBy));
  a.push_back(fmt::arg("entrained_late", kEntrainedLate));
  a.push_back(fmt::arg("jerky", pct(kJerky)));
  a.push_back(fmt::arg("steady", pct(kSteady)));
  a.push_back(fmt::arg("residual", kResidual));
  a.push_back(fmt::arg("ankle_rise", kAnkleRise));
  a.push_back(fmt::arg("start", kStart));
  a.push_back(fmt::arg("converged_cycles", kConvergedCycles));
  a.push_back(fmt::arg("cycle_mismatch", pct(kCycleMismatch)));
  a.push_back(fmt::arg("longer_up", kLongerUp));
  a.push_back(fmt::arg("roll_factor", kRollFactor));
  // C13: the return map's options
  a.push_back(fmt::arg("window", o.window));
  a.push_back(fmt::arg("half_window", o.window / 2));
  a.push_back(fmt::arg("max_period", o.max_period));
  a.push_back(fmt::arg("tolerance", pct(o.tolerance)));
  a.push_back(fmt::arg("min_angle_scale", kMinAngleScale));
  a.push_back(fmt::arg("cycle_period_column", kCyclePeriodColumn));
  return a;
}

std::vector<ClaimText> parseClaimTexts(const std::string& text, const std::string& source) {
  const toml::table doc = parseTomlText(text, source);
  for (auto&& [k, v] : doc)
    if (k != "claim")
      throw ParamError(fmt::format("{}: {} = {}: unknown key (allowed: [[claim]])", source, k.str(),
                                   calcNodeText(v)));
  const auto args = calcClaimTextArgs();
  std::vector<ClaimText> texts;
  const auto tables = getTablesOf(doc, "claim", source);
  for (size_t i = 0; i < tables.size(); ++i) {
    const TableReader r(source, "claim", *tables[i], int(i), {"id", "section", "paper", "check"});
    ClaimText t{r.getString("id"), r.getString("section"), r.getString("paper"),
                r.getString("check")};
    try {
      t.check = fmt::vformat(t.check, args);
    } catch (const fmt::format_error& e) {
      r.fail("check", r.textOf("check").substr(0, 60),
             fmt::format("must name only the values of calcClaimTextArgs ({})", e.what()));
    }
    for (const auto& earlier : texts)
      if (earlier.id == t.id) r.fail("id", r.textOf("id"), "must be unique");
    texts.push_back(std::move(t));
  }
  return texts;
}

// the built-in texts, one for each check of getClaimTable in its order (else a logic_error:
// the data file and the checks disagree)
const std::vector<ClaimText>& getClaimTexts() {
  static const std::vector<ClaimText> texts = [] {
    auto t = parseClaimTexts(std::string(kClaimsTomlText), "data/params/claims.toml (built in)");
    const auto& table = getClaimTable();
    bool same = t.size() == table.size();
    for (size_t i = 0; same && i < t.size(); ++i) same = t[i].id == table[i].id;
    if (!same)
      throw std::logic_error(
          "data/params/claims.toml: its [[claim]] ids must be the checks' (getClaimTable), in "
          "order");
    return t;
  }();
  return texts;
}

Claim makeClaim(const char* id, const ClaimContext& ctx) {
  Claim c;
  for (const auto& t : getClaimTexts())
    if (t.id == id)
      c.id = t.id, c.section = t.section, c.paper = t.paper, c.check = t.check,
      c.consistency = isConsistencyCheck(t.id);
  c.readings = calcReadings(ctx.params);
  return c;
}

// a claim about the main walk when that walk fell or diverged: judged on it
bool judgeFailedWalk(const ClaimContext& ctx, Claim& c) {
  if (ctx.main.completed()) return false;
  c.verdict = Verdict::kNotReproduced;
  c.measured = "the main walk " + calcOutcomeText(ctx.main);
  c.numbers.push_back({"t_end_s", ctx.main.t_end});
  c.why = "The main walk did not last: it " + calcOutcomeText(ctx.main) + ".";
  return true;
}

// whether the main walk walks as the paper says it (calcPaperWalkVerdict)
bool walksAsPaper(const ClaimContext& ctx) {
  return calcPaperWalkVerdict(ctx.gait, ctx.main.completed(), ctx.params.criteria).walks();
}

// "walks as the paper says (planted: does not walk)": both readings of a walk
std::string walkLevelsText(bool as_paper, bool planted) {
  return fmt::format("{} as the paper says (planted: {})", as_paper ? "walks" : "does not walk",
                     planted ? "walks" : "does not walk");
}

// a claim that a part is needed, asked as the paper asks it: reproduced when the walk without
// it (an ablation variant) does not walk as the paper says (calcPaperWalkVerdict: completes,
// progresses, steps alternately, no flight) while the main walk does; the planted reading
// (calcWalkVerdict) is reported beside, not judged
Claim checkNeeded(const ClaimContext& ctx, Claim c, const std::string& variant_name,
                  const std::string& without) {
  const WalkOutcome& v = variant(ctx, variant_name);
  const bool main_walks = walksAsPaper(ctx);
  const double distance = measure(v, "distance_m");
  c.measured =
      fmt::format("main walk: {}; {}: {}, {} (speed {} m/s, drift {} of the distance)",
                  walkLevelsText(main_walks, ctx.criteria.walks()), without, calcOutcomeText(v),
                  walkLevelsText(v.walks_as_paper, v.walks), num(measure(v, "speed_mps")),
                  pct(distance > 0 ? measure(v, "lateral_drift_m") / distance : NAN));
  c.numbers = {{"main_walks", double(main_walks)},
               {"variant_walks", double(v.walks_as_paper)},
               {"variant_walks_planted", double(v.walks)},
               {"variant_t_end_s", v.t_end}};
  c.verdict = main_walks && !v.walks_as_paper ? Verdict::kReproduced : Verdict::kNotReproduced;
  c.why = !main_walks
              ? "The main walk does not walk as the paper says, so the part's necessity is not "
                "shown."
          : v.walks_as_paper
              ? fmt::format(
                    "The robot also walks as the paper says {}{}: the part is not needed in "
                    "cpgwalk's model.",
                    without, v.walks ? " (with planted feet too)" : " (not with planted feet)")
              : fmt::format(
                    "{} the robot {} and does not walk as the paper says, while the main "
                    "walk does.",
                    without, calcOutcomeText(v));
  if (!c.why.empty()) c.why[0] = char(std::toupper(c.why[0]));
  return c;
}

// what the gait numbers of a claim are measured on (calcReanalysedContext chooses)
std::string calcGaitSourceText(const ClaimContext& ctx) {
  return ctx.sample.samples.empty()
             ? "gait measured on the log's rows"
             : fmt::format("gait measured on every {} ms sample, as the walk's summary",
                           1000 * ctx.params.sim.ts);
}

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

Claim checkC8(const ClaimContext& ctx) {
  Claim c = checkNeeded(ctx, makeClaim("C8", ctx), kNoFeedback, "without feedback");
  const WalkOutcome& v = variant(ctx, kNoFeedback);
  const double stride = measure(v, "stride_period_s"), hip = measure(v, "hip_period_s");
  c.measured += fmt::format("; its stride period {} s, hip rhythm {} s", num(stride), num(hip));
  c.numbers.push_back({"variant_stride_period_s", stride});
  c.numbers.push_back({"variant_hip_period_s", hip});
  return c;
}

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

// the walk maps C13 reads, and the slope and friction maps of C15 (data/analysis/<name>.csv)
const std::vector<std::string> kLimitCycleMaps = {"u0-kh", "kh-kk", "tau-beta"};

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

// C16's measure: the four NOs' periods and phases behind the left hip NO, from cycle `skip` on
struct FixedRhythm {
  bool enough = false;         // every NO has at least three cycles and lags
  double period_spread = NAN;  // [-] max over the NOs of (max - min) / median of the periods
  double phase_spread = NAN;   // [cycle] max deviation of a lag from its median
  std::string phases;          // "left knee 0.250, right hip 0.500, ..."
};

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

}  // namespace

Entrainment calcClaimEntrainment(const ClaimContext& ctx, std::string* source) {
  const EntrainmentOptions o = calcEntrainmentOptions(ctx.params);
  if (ctx.sample.present) {
    if (source) *source = "every 0.5 ms sample";
    return calcEntrainment(ctx.sample.no_up_crossings, ctx.sample.gait, ctx.main.t_end, o);
  }
  if (source) *source = "the log (its summary has no every-sample record)";
  return calcEntrainment(
      calcUpCrossings(column(ctx, walklog::time()), column(ctx, walklog::thetaHat(kLeftHip))),
      ctx.gait, ctx.main.t_end, o);
}

ReadingKind getReadingKind(const std::string& id) {
  // A2 eq. 7's typo (as printed the knee NO drives nothing, against Sec. IV-A), A4 "roll"
  // against eq. 11's sagittal sum: the printed form contradicts the paper itself
  static const std::vector<std::string> forced = {"A2", "A4"};
  // printed or stated values the package departs from, A1 and A3 after the model the paper
  // cites (Matsuoka 1985; the printed forms oscillate too), A18 against "during the single
  // support phase" (Sec. III-C)
  static const std::vector<std::string> departures = {"A1",  "A3",  "A7",  "A8", "A13",
                                                      "A15", "A16", "A17", "A18"};
  if (std::find(forced.begin(), forced.end(), id) != forced.end()) return ReadingKind::kForced;
  if (std::find(departures.begin(), departures.end(), id) != departures.end())
    return ReadingKind::kDeparture;
  return ReadingKind::kChoice;  // where the paper is silent (A12 the friction law, ...)
}

std::vector<std::string> getDepartures(const std::vector<std::string>& readings) {
  std::vector<std::string> out;
  for (const auto& r : readings)
    if (getReadingKind(r) == ReadingKind::kDeparture) out.push_back(r);
  return out;
}

std::string calcVerdictText(const Claim& c) {
  if (c.consistency) {
    const std::string dep = joined(getDepartures(c.readings), ", ");
    const char* result = c.verdict == Verdict::kReproduced ? "consistent"
                         : c.verdict == Verdict::kPartly   ? "partly consistent"
                                                           : "inconsistent";
    return fmt::format("{} (a consistency check, no reproduction{})", result,
                       dep.empty() ? "" : "; departures " + dep);
  }
  std::vector<std::string> of[3];  // by ReadingKind
  for (const auto& r : c.readings) of[int(getReadingKind(r))].push_back(r);
  std::vector<std::string> notes;
  if (!of[int(ReadingKind::kForced)].empty())
    notes.push_back("forced readings " + joined(of[int(ReadingKind::kForced)], ", "));
  if (!of[int(ReadingKind::kChoice)].empty())
    notes.push_back("chosen " + joined(of[int(ReadingKind::kChoice)], ", "));
  const std::string paren = notes.empty() ? "" : " (" + joined(notes, "; ") + ")";
  const std::string dep = joined(of[int(ReadingKind::kDeparture)], ", ");
  switch (c.verdict) {
    case Verdict::kReproduced:
      return (dep.empty() ? "reproduced as printed" : "reproduced with departures " + dep) + paren;
    case Verdict::kPartly:
      return (dep.empty() ? "partly reproduced" : "partly reproduced, with departures " + dep) +
             paren;
    case Verdict::kNotReproduced:
      return (dep.empty() ? "not reproduced" : "not reproduced, with departures " + dep) + paren;
    case Verdict::kReported:
      return "reported (no verdict)";
    case Verdict::kInconclusive:
      return (dep.empty() ? "inconclusive" : "inconclusive, with departures " + dep) + paren;
  }
  return "?";
}

const char* getVerdictWord(Verdict v) {
  static const char* words[] = {"reproduced", "partly", "not-reproduced", "reported",
                                "inconclusive"};
  return words[int(v)];
}

std::vector<std::string> calcReadings(const Params& p) {
  std::vector<std::string> r;
  if (p.cpg.tau < p.cpg.tau_adapt) r.push_back("A1");  // Table II prints tau above tau'
  if (!p.torque.knee_from_hip) r.push_back("A2");      // eq. 7 prints the hip's terms
  if (p.cpg.adaptation_input != AdaptationInput::kPotential) r.push_back("A3");  // eq. 2 prints u
  if (p.ankle.axis != PostureAxis::kRoll) r.push_back("A4");  // Sec. III-C says ankle roll
  if (p.torque.output_scale != 1.0) r.push_back("A7");        // eqs. 8-9: scale 1
  if (p.lateral.kp_trunk_roll != 0.0 || p.lateral.kd_trunk_roll != 0.0) r.push_back("A8");
  if (p.ground.friction == FrictionModel::kSpring) r.push_back("A12");  // Sec. IV: no friction
  if (p.torque.gain_scale != 1.0) r.push_back("A13");                   // Sec. III-B's gains
  if (p.init.hip_pitch != 0.0 || p.init.knee != 0.0 || p.init.ankle_pitch != 0.0)
    r.push_back("A15");                                      // Sec. IV: "upright"
  if (p.torque.knee_scale_ratio != 1.0) r.push_back("A16");  // eqs. 8-9: one scale
  // Sec. III-E gives the knee a 50 deg limit only; a stop short of it on the extension side
  if (p.limits.knee_min > -p.limits.knee) r.push_back("A17");
  if (p.ankle.support == SupportPhase::kLoaded) r.push_back("A18");  // Sec. III-C: single support
  return r;
}

ClaimContext calcReanalysedContext(const ClaimContext& c, const Params& analysis) {
  ClaimContext out = c;
  out.params.analysis = analysis.analysis;
  const Params& p = out.params;
  try {
    // one gait measure: every sample when the gait record is there (then the claims' numbers
    // are the walk summary's), else the log's rows
    if (!c.sample.samples.empty()) {
      out.gait = calcGaitSummary(c.sample.samples, calcGaitOptions(p));
      out.sample.gait = out.gait;
    } else {
      out.gait = calcLogGait(*c.walk, p);
    }
  } catch (const OutputError& e) {
    throw ClaimError(std::string("claim check not computable: ") + e.what());
  }
  out.criteria = calcWalkVerdict(out.gait, c.main.completed(), p.criteria);
  return out;
}

ClaimContext makeClaimContext(const Params& p, const DataTable& walk, const WalkOutcome& main,
                              const std::vector<WalkOutcome>& variants,
                              std::vector<std::map<std::string, double>> cpg_readings,
                              SampleGait sample) {
  ClaimContext c{p,  &walk, main, {}, {}, {}, {}, std::move(cpg_readings), std::move(sample),
                 {}, {}};
  for (const auto& v : variants) c.variants[v.name] = v;
  const auto alone = simulateCpg(p.cpg, 20.0, p.sim.cpg_dt, 0.005);
  c.cpg_alone.zero_periods = calcZeroCrossingPeriods(alone.t, alone.thetaHat(kLeftHip));
  for (int o = 0; o < 4; ++o) c.cpg_alone.up[o] = calcUpCrossings(alone.t, alone.thetaHat(o));
  return calcReanalysedContext(c, p);
}

const std::vector<std::string>& getClaimMaps() {
  static const std::vector<std::string> maps = [] {
    std::vector<std::string> m = kLimitCycleMaps;
    m.push_back("slope");
    m.push_back("friction");
    return m;
  }();
  return maps;
}

std::vector<std::string> getClaimVariants() {
  std::vector<std::string> out = getFrictionVariants();
  for (const char* name : {kNoAnkle, kNoFeedback, kNoKneeStop, kNoLimits, kNoLateral})
    out.push_back(name);
  for (const auto& pair : getLimitPairs())
    for (const auto& name : {pair.with, pair.without})
      if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  return out;
}

const std::vector<ClaimSpec>& getClaimTable() {
  static const std::vector<ClaimSpec> table = {
      // id, check, the number a population of walks spreads (claims-population.csv)
      {"C1", checkC1, "speed_mps"},
      {"C1p", checkC1p, "speed_mps"},
      {"C2", checkC2, "entrainment_step"},
      {"C3", checkC3, "early_deviation"},
      {"C4", checkC4, "relative_residual_hips"},
      {"C5", checkC5, "ratio_l"},
      {"C6", checkC6, "variant_t_end_s"},
      {"C7", checkC7, "start"},
      {"C8", checkC8, "variant_t_end_s"},
      {"C9", checkC9, "helped_pairs"},
      {"C10", checkC10, "w_ef_min"},
      {"C11", checkC11, "variant_max_abs_roll_deg"},
      {"C12", checkC12, "cost_of_transport"},
      {"C13", checkC13, "aperiodic_cells"},
      {"C14", checkC14, "max_roughness"},
      {"C15", checkC15, "period_change_s"},
      {"C16", checkC16, "phase_spread"}};
  return table;
}

std::vector<Claim> evaluateClaims(const ClaimContext& ctx) {
  if (!ctx.walk) throw ClaimError("claim check not computable: no walk log");
  std::vector<Claim> out;
  for (const auto& spec : getClaimTable()) out.push_back(spec.check(ctx));
  return out;
}

}  // namespace cpgwalk
