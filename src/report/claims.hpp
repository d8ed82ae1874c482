#pragma once
// The paper's claims, each checked by its own function over one context: the main walk (its
// log, outcome, gait summary and walking-criteria verdict), the CPG runs and the outcomes of the
// walk variants (data/params/variants.toml, read by src/report/variants.hpp). Each check states its
// threshold in advance, reports the numbers it rests on and gives a verdict under one rule
// (kVerdictRule).
//
// A walk that falls or diverges is evidence, not an error: its claims are judged on it ("not
// reproduced: the main walk fell at 3.20 s ..."). Only a broken pipeline (a missing column or
// variant) throws ClaimError.

#include <array>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/map.hpp"
#include "gait/criteria.hpp"
#include "gait/entrainment.hpp"
#include "io/table.hpp"
#include "params/params.hpp"
#include "report/outcomes.hpp"

namespace cpgwalk {

class ClaimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// kInconclusive: the runs of the check never decide the question (C9: no run of its sweep is
// decided by the limits); counted apart from the verdicts in the summaries
enum class Verdict { kReproduced, kPartly, kNotReproduced, kReported, kInconclusive };

// what a reading or departure does to a verdict, stated in claims.md
inline constexpr const char* kVerdictRule =
    "Every entry of paper/ambiguities.md in effect is of one of three kinds. A **forced "
    "reading** is one the paper leaves no way around: the printed form cannot run or contradicts "
    "the paper itself (A2 eq. 7's typo, which leaves the knee NO unused against Sec. IV-A; A4 "
    "'ankle roll' against eq. 11's sagittal sum). A **choice** picks one faithful reading where "
    "the paper is silent or unclear (A5, A6 and the omitted values, A9, A10, A12, A14). A "
    "**departure** changes a printed or stated value, also where a cited source justifies it: "
    "A1 Table II's time constants swapped and A3 eq. 2 driven by y (both after Matsuoka 1985, "
    "which the paper cites; the printed forms oscillate too), A7 the output scale, A8 trunk-roll "
    "feedback, A13 the gain scale, A15 the flexed start, A16 the knees' own scale, A17 the knee "
    "hyperextension stop, A18 eq. 10's trunk terms on every loaded foot (Sec. III-C says "
    "'during the single support phase'). A claim is **reproduced as printed** when its check "
    "passes on runs without departures, **reproduced with departures A..** when it passes on "
    "runs with them (named), **partly reproduced** when only part of the check passes, **not "
    "reproduced** when it fails, **inconclusive** when none of its runs decides the question "
    "(counted apart); forced readings and choices are named in brackets. Departures never "
    "change the level of a verdict: they are named beside it, and the faithfulness ladder "
    "(paper/claims.md) shows which claims hold with fewer of them. C4 and C10 are **consistency "
    "checks** (consistent or inconsistent), not reproductions: C4 recomputes the logged torques "
    "from the logged outputs, C10 holds by the departure A1; they are counted apart.";

// the three kinds of an ambiguity entry (kVerdictRule)
enum class ReadingKind { kForced, kChoice, kDeparture };
ReadingKind getReadingKind(const std::string& id);
// the departures among readings, in their order
std::vector<std::string> getDepartures(const std::vector<std::string>& readings);

struct Claim {
  std::string id;        // "C1"
  std::string section;   // where the paper makes it
  std::string paper;     // the claim, paraphrased
  std::string check;     // what is measured and the threshold, stated in advance
  std::string measured;  // the numbers, as text
  Verdict verdict = Verdict::kNotReproduced;
  std::vector<std::string> readings;                       // entries of ambiguities.md in effect
  std::string why;                                         // computed from the numbers
  std::vector<std::pair<std::string, double>> numbers;     // measured, by name
  std::vector<std::pair<std::string, double>> thresholds;  // fixed in advance, by name
  std::string robustness;    // filled by calcRobustness (report/robustness.hpp)
  bool consistency = false;  // a check of the package's consistency (C4, C10), no reproduction
};

// "consistent (a consistency check, no reproduction; departures A7)" for C4 and C10; else
// "reproduced as printed (forced readings A1, A2)", "reproduced with departures A7, A13
// (forced readings A1; chosen A12)", "partly reproduced, with departures A7", "not reproduced",
// "reported (no verdict)", "inconclusive, with departures A7"
std::string calcVerdictText(const Claim& c);
// one word for tables and CSV: reproduced, partly, not-reproduced, reported, inconclusive
const char* getVerdictWord(Verdict v);
// every verdict, in the enum's order (to read a word back: the one whose getVerdictWord it is)
inline constexpr Verdict kAllVerdicts[] = {Verdict::kReproduced, Verdict::kPartly,
                                           Verdict::kNotReproduced, Verdict::kReported,
                                           Verdict::kInconclusive};

// the CPG alone (no feedback), for C3
struct CpgRun {
  std::vector<double> zero_periods;       // the left hip NO's, between upward zero crossings [s]
  std::array<std::vector<double>, 4> up;  // each NO's upward zero crossings (Osc order) [s], C16
};

struct ClaimContext {
  Params params;                    // of the main walk
  const DataTable* walk = nullptr;  // the main walk's log
  WalkOutcome main;                 // its outcome
  GaitSummary gait;                 // its gait summary
  WalkVerdict criteria;             // its walking-criteria verdict
  CpgRun cpg_alone;
  std::map<std::string, WalkOutcome> variants;              // by name
  std::vector<std::map<std::string, double>> cpg_readings;  // cpg-time-constants-summary rows
  SampleGait sample;  // the main walk on every sample (C2, C1p), when its summary had it
  std::map<std::string, MapTable> maps;  // the analysis maps by name (C13, C15), when there
  std::vector<std::map<std::string, double>> limit_sweep;  // limit_sweep's rows (C9), when there
};

// The context from the main walk's log and outcome, the variants and the CPG readings: the one
// place that computes the main walk's gait summary and criteria verdict (and simulates the CPG
// alone).
ClaimContext makeClaimContext(const Params& p, const DataTable& walk, const WalkOutcome& main,
                              const std::vector<WalkOutcome>& variants,
                              std::vector<std::map<std::string, double>> cpg_readings,
                              SampleGait sample = {});
// the context re-analysed with other analysis thresholds (gait summary and criteria only)
ClaimContext calcReanalysedContext(const ClaimContext& c, const Params& analysis);

// C2's measure: the CPG's entrainment (gait/entrainment.hpp) on every sample when the context
// has them, else on the log (`source` says which)
Entrainment calcClaimEntrainment(const ClaimContext& ctx, std::string* source = nullptr);

// the entries of ambiguities.md in effect for a run with these parameters (kVerdictRule)
std::vector<std::string> calcReadings(const Params& p);

struct ClaimSpec {
  const char* id;
  std::function<Claim(const ClaimContext&)> check;
  const char* headline;  // the entry of Claim::numbers a population of walks spreads
};
// the claims: C1 (walks, as the paper says it), C1p (with planted feet), C2..C16
const std::vector<ClaimSpec>& getClaimTable();

std::vector<Claim> evaluateClaims(const ClaimContext& ctx);
// the analysis maps the claims read (data/analysis/<name>.csv; C13, C15)
const std::vector<std::string>& getClaimMaps();
// the names of the walk variants the claims read (a context needs these only)
std::vector<std::string> getClaimVariants();

}  // namespace cpgwalk
