#include "report/population.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "gait/stats.hpp"

namespace cpgwalk {

std::vector<PopulationRow> calcPopulationRows(const std::vector<std::vector<Claim>>& walks) {
  std::vector<PopulationRow> rows;
  const auto& table = getClaimTable();
  for (size_t k = 0; k < table.size(); ++k) {
    PopulationRow r;
    r.claim = table[k].id;
    r.headline = table[k].headline;
    std::vector<double> values;
    for (const auto& claims : walks) {
      if (k >= claims.size() || claims[k].id != r.claim)
        throw ClaimError("population: a walk's claims are not in the claim table's order");
      const Claim& c = claims[k];
      ++r.walks;
      r.holds += c.verdict == Verdict::kReproduced;
      r.partly += c.verdict == Verdict::kPartly;
      r.reported += c.verdict == Verdict::kReported;
      r.inconclusive += c.verdict == Verdict::kInconclusive;
      for (const auto& [name, x] : c.numbers)
        if (name == r.headline && std::isfinite(x)) values.push_back(x);
    }
    r.defined = int(values.size());
    if (values.empty()) {
      r.min = r.median = r.max = NAN;
    } else {
      r.min = *std::min_element(values.begin(), values.end());
      r.max = *std::max_element(values.begin(), values.end());
      r.median = calcMedian(values);
    }
    rows.push_back(r);
  }
  return rows;
}

std::string calcPopulationText(const PopulationRow& r) {
  if (r.walks == 0) return "no walk";
  if (r.reported == r.walks) return fmt::format("reported in {} walks", r.walks);
  std::string out = fmt::format("holds in {} of {} walks", r.holds, r.walks);
  if (r.partly > 0) out += fmt::format(", partly in {}", r.partly);
  if (r.inconclusive > 0) out += fmt::format(", inconclusive in {}", r.inconclusive);
  return out;
}

}  // namespace cpgwalk
