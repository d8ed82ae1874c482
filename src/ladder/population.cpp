#include "ladder/population.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "gait/criteria.hpp"
#include "ladder/ladder.hpp"

namespace cpgwalk {

std::vector<size_t> selectPopulation(const std::vector<LadderCandidate>& all, int n,
                                     double distinct, int min_level) {
  std::vector<size_t> order(all.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return all[a].score > all[b].score; });
  std::vector<size_t> taken;
  for (size_t i : order) {
    if (int(taken.size()) >= n) break;
    if (!std::isfinite(all[i].score) || getLadderLevel(all[i].score) < min_level) continue;
    const bool apart = std::all_of(taken.begin(), taken.end(), [&](size_t t) {
      return calcBoxDistance(all[i].u, all[t].u) >= distinct;
    });
    if (apart) taken.push_back(i);
  }
  return taken;
}

}  // namespace cpgwalk
