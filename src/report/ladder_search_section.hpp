#pragma once
// The search behind the faithfulness ladder in the report, from what `make ladder` writes
// (experiments/ladder.cpp): per rung, the walks, the starts, how many starts reached the best
// level, the best walk and the box's coverage (data/ladder/ladder-rungs.csv); and the
// leave-one-out table (data/ladder/leave-one-out.csv): per departure of the package's walk,
// whether C1 and C1p still hold without it and the best walk found.

#include <string>

#include "io/table.hpp"
#include "ladder/ladder.hpp"
#include "report/ladder_section.hpp"

namespace cpgwalk {

// the per-rung search, summed over each rung's units
struct RungSearchRow {
  int rung = 0;
  std::string departures;  // "A7, A16" or "none"
  int walks = 0, units = 0, starts_at_best = 0;
  double best_score = 0.0;                                                // [-] calcLadderScore
  int level = 0;                                                          // getLadderLevel
  double sample_empty_radius = 0.0, empty_radius = 0.0, cells_min = 0.0;  // [-] box units
};
std::vector<RungSearchRow> readRungSearch(const DataTable& rungs, const LadderSpec& spec);

// the budget of every rung, summed: "9000 walks of 20 s in 3 rungs, 33 units"
std::string calcLadderBudgetText(const std::vector<RungSearchRow>& rows, double eval_duration);

// the markdown of both tables; `loo` may have no rows (not run yet: said so)
std::string calcLadderSearchSection(const std::vector<RungSearchRow>& rows, const DataTable* loo,
                                    const LadderSpec& spec);

// Why the last rung is not planted though paper.toml's values are in its box (it admits every
// departure of the package's walk): how near its walks came to those values in the record
// (data/ladder/ladder-search.csv; max-norm in units of the box's side, like the coverage), and
// how many came within 0.25 and 0.5 of them. "" when the last rung is planted or admits fewer
// departures.
std::string calcLastRungNote(const std::vector<RungSearchRow>& rows, const DataTable& record,
                             const LadderSpec& spec);

// One line per claim of getClaimTable(), whether the ladder settles it: "reproduced at rung R
// (departures ..), in k of n population walks", "reproduced in k of n population walks of rung
// R (departures ..), at no rung's own walk", "partly at rung R ..", or "not reproduced at any rung
// (0..R) nor in any of N admissible population walks (budget: ..)".
std::string calcSettledLines(const std::vector<LadderClaimRow>& ladder,
                             const std::vector<PopulationClaimRow>& population,
                             const std::vector<RungSearchRow>& rungs, double eval_duration);

}  // namespace cpgwalk
