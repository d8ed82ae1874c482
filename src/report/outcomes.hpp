#pragma once
// The outcome of one walk as the claims read it: completed, fell (when, why) or diverged (when,
// why), with its gait measures by name; written and read as JSON (nlohmann-json).
//
// data/walk-variants.json   {"variants": [{"name", "label", "sets", "about", "outcome", "reason",
//                            "t_end", "walks", "walks_as_paper", "measures": {name: number or
//                            null}}]}
// data/walk-summary.json    the main walk (`cpgwalk walk --summary`): "outcome", "reason",
//                           "t_end" are read from it

#include <map>
#include <string>
#include <vector>

#include "gait/gait.hpp"

namespace cpgwalk {

struct WalkOutcome {
  std::string name;                        // variant name ("no-feedback"), "main" for the main walk
  std::string label;                       // legend text
  std::vector<std::string> sets;           // the overrides
  std::string about;                       // the ambiguity entry or claim it bears on
  std::string outcome;                     // "completed", "fell" or "diverged"
  std::string reason;                      // why it ended early ("" if completed)
  double t_end = 0.0;                      // [s]
  bool walks = false;                      // meets the walking criteria
  std::map<std::string, double> measures;  // by name; NaN where not defined
  bool walks_as_paper = false;             // walks as the paper says it (calcPaperWalkVerdict)

  bool completed() const { return outcome == "completed"; }
  // a measure by name; throws OutputError naming it when absent
  double getMeasure(const std::string& key) const;
};

// "completed 30 s", "fell at 1.18 s (legs splayed ...)", "diverged at 1.24 s (...)"
std::string calcOutcomeText(const WalkOutcome& w);

// one row per walk: variant, outcome, t_end, walks, reason (quoted text), then its measures
std::string writeOutcomesCsv(const std::vector<WalkOutcome>& walks);
std::string writeOutcomesJson(const std::vector<WalkOutcome>& walks);
// throws OutputError naming `name` on malformed text
std::vector<WalkOutcome> readOutcomesJson(const std::string& text, const std::string& name);
// the main walk's outcome, reason and t_end from a walk summary
WalkOutcome readWalkSummaryJson(const std::string& text, const std::string& name);

// What the claims measure on every 0.5 ms sample of the main walk rather than on its log: the
// summary's "every_sample" and "footfall" entries (sim/walker.hpp writes them).
struct SampleGait {
  bool present = false;                 // the summary had them
  std::vector<double> no_up_crossings;  // [s] the left hip NO's upward zero crossings
  // from the summary: touchdowns, stride_period_s, entrainment_step, footfall.max_contacts and
  // .stances only; the whole gait summary when `samples` are there (calcReanalysedContext)
  GaitSummary gait;
  // the walk's gait record (gait/gait.hpp): every sample, when given; the claims measure the
  // gait on it (the summary's own measure), else on the log's rows
  std::vector<GaitSample> samples;
};
// throws OutputError naming `name` on malformed text; present = false when a summary lacks them
SampleGait readSampleGaitJson(const std::string& text, const std::string& name);

}  // namespace cpgwalk
