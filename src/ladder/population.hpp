#pragma once
// A population of walks on one rung of the ladder, and the claims judged over it.
//
// selectPopulation picks, from a search's candidates, the best `n` distinct admissible ones:
// admissible = ladder level (getLadderLevel of its score) at least `min_level`; taken best score
// first (ties: the earlier candidate), each only when it differs from every one taken by at
// least `distinct` in some box coordinate (calcBoxDistance, box units). Fewer may exist: the
// caller states how many it found against how many it asked for.
//
// calcPopulationRows counts, per claim, the walks judged, those where it is reproduced, partly
// reproduced, and the spread (min, median, max over the walks where it is defined) of the
// claim's headline number (ClaimSpec::headline).

#include <string>
#include <vector>

#include "report/claims.hpp"

namespace cpgwalk {

struct LadderCandidate {
  double score = 0.0;     // calcLadderScore
  std::vector<double> u;  // box coordinates
};

// indices into `all`, best first
std::vector<size_t> selectPopulation(const std::vector<LadderCandidate>& all, int n,
                                     double distinct, int min_level);

struct PopulationRow {
  std::string claim;                          // "C1"
  int walks = 0;                              // judged
  int holds = 0;                              // reproduced (with whatever departures the rung has)
  int partly = 0;                             // partly reproduced
  int reported = 0;                           // reported without a verdict
  int inconclusive = 0;                       // no run of its check decides it
  std::string headline;                       // the number spread below
  int defined = 0;                            // walks where it is a finite number
  double min = 0.0, median = 0.0, max = 0.0;  // NaN when defined == 0
};

// one row per claim of getClaimTable(), over walks each judged on every claim (same order)
std::vector<PopulationRow> calcPopulationRows(const std::vector<std::vector<Claim>>& walks);

// "holds in 37 of 40 walks" (", partly in 2", ", inconclusive in 1") / "reported in 20 walks" /
// "no walk"
std::string calcPopulationText(const PopulationRow& r);

}  // namespace cpgwalk
