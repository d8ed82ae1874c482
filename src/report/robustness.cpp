#include "report/robustness.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <stdexcept>
#include <type_traits>

#include "params/params.hpp"

namespace cpgwalk {

void calcRobustness(const ClaimContext& ctx, std::vector<Claim>& claims) {
  std::vector<std::vector<std::string>> flips(claims.size());
  for (const std::string& key : kRobustKeys)
    for (double sign : {-1.0, 1.0}) {
      std::vector<bool> flipped(claims.size(), false);  // the nearest flip on this side
      for (double step : kRobustSteps) {
        if (step * sign < 0) continue;
        Params p = ctx.params;
        double* field = nullptr;  // the analysis threshold of that key
        visitParams(p, [&](const std::string& k, const Bounds&, auto& f) {
          if constexpr (std::is_same_v<std::decay_t<decltype(f)>, double>)
            if (k == key) field = &f;
        });
        if (!field) throw std::logic_error("kRobustKeys: '" + key + "' is no number key");
        *field *= 1 + step;
        const auto moved = evaluateClaims(calcReanalysedContext(ctx, p));
        const std::string& unit = getKeyDoc(key).unit;
        for (size_t i = 0; i < claims.size(); ++i) {
          if (flipped[i] || moved[i].verdict == claims[i].verdict) continue;
          flipped[i] = true;
          flips[i].push_back(fmt::format("{} at {} = {:g}{}{} ({:+.1f} %)",
                                         getVerdictWord(moved[i].verdict), key, *field,
                                         unit.empty() ? "" : " ", unit, 100 * step));
        }
      }
    }
  const double kMaxStep = *std::max_element(std::begin(kRobustSteps), std::end(kRobustSteps));
  for (size_t i = 0; i < claims.size(); ++i)
    claims[i].robustness = claims[i].verdict == Verdict::kReported ? "no verdict to move"
                           : flips[i].empty()
                               ? fmt::format(
                                     "holds across {:+g}..{:+g} % of every analysis "
                                     "threshold",
                                     -100 * kMaxStep, 100 * kMaxStep)
                               : "flips: " + fmt::format("{}", fmt::join(flips[i], "; "));
}

}  // namespace cpgwalk
