#pragma once
// A population of walks on one rung of the ladder (the claims judged over it:
// report/population.hpp).
//
// selectPopulation picks, from a search's candidates, the best `n` distinct admissible ones:
// admissible = ladder level (getLadderLevel of its score) at least `min_level`; taken best score
// first (ties: the earlier candidate), each only when it differs from every one taken by at
// least `distinct` in some box coordinate (calcBoxDistance, box units). Fewer may exist: the
// caller states how many it found against how many it asked for.

#include <cstddef>
#include <vector>

namespace cpgwalk {

struct LadderCandidate {
  double score = 0.0;     // calcLadderScore
  std::vector<double> u;  // box coordinates
};

// indices into `all`, best first
std::vector<size_t> selectPopulation(const std::vector<LadderCandidate>& all, int n,
                                     double distinct, int min_level);

}  // namespace cpgwalk
