#pragma once
// The claims judged over a population of walks (ladder/population.hpp picks them).
//
// calcPopulationRows counts, per claim, the walks judged, those where it is reproduced, partly
// reproduced, and the spread (min, median, max over the walks where it is defined) of the
// claim's headline number (ClaimSpec::headline).

#include <string>
#include <vector>

#include "report/claims.hpp"

namespace cpgwalk {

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
