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
#include "report/claim_checks.hpp"
#include "report/limit_use.hpp"
#include "report/log_access.hpp"
#include "report/signals.hpp"
#include "report/variants.hpp"
#include "robot/walk_log.hpp"
#include "util/crossing.hpp"

namespace cpgwalk {

namespace {

using namespace claim_detail;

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

}  // namespace

namespace claim_detail {

const WalkOutcome& variant(const ClaimContext& c, const std::string& name) {
  const auto it = c.variants.find(name);
  if (it == c.variants.end()) throw ClaimError("claim check not computable: no variant " + name);
  return it->second;
}

std::string num(double x, const char* f) {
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

}  // namespace claim_detail

using namespace claim_detail;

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
