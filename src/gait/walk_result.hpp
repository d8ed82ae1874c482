#pragma once
// A walk judged: the Walker's record (sim/walker.hpp) with its gait measured on every sample
// (gait/gait.hpp) and its verdict by the planted-walk criteria (gait/criteria.hpp).
//
// judgeWalk is the one place a walk is judged: every caller (the `walk` command, the walk
// variants, the maps, the searches, the claims, the tests) goes through it, with the criteria
// of calcJudgingCriteria (the parameter file's, or the robustness criteria at a robustness
// friction other than the file's).

#include <string>

#include "gait/criteria.hpp"
#include "gait/gait.hpp"
#include "sim/walker.hpp"

namespace cpgwalk {

struct WalkResult : WalkRecord {
  GaitSummary gait;     // measured on every sample (calcSteppingGait: no stride period for a
                        // gait that does not step cleanly)
  WalkVerdict verdict;  // by calcJudgingCriteria(p)
  // summary.json text
  std::string summaryJson() const;
};

// the record's gait and verdict, for a walk with parameters p
WalkResult judgeWalk(WalkRecord record, const Params& p);
// Walker(p).run(o), judged
WalkResult runWalk(const Params& p, const WalkOptions& o);
// A walk judged by its outcome and gait summary only (searches): `duration` s from standing,
// one log row, the samples and each foot's stance list dropped to keep the memory small.
WalkResult runGaitWalk(const Params& p, double duration);

}  // namespace cpgwalk
