#include "cpg/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "util/crossing.hpp"

namespace cpgwalk {

MatsuokaRegion calcMatsuokaRegion(double w_ef, double beta, double tau, double tau_adapt) {
  MatsuokaRegion r;
  r.w_ef_min = 1.0 + tau / tau_adapt;
  r.w_ef_max = 1.0 + beta;
  r.inside = w_ef > r.w_ef_min && w_ef < r.w_ef_max;
  return r;
}

double calcMatsuokaFrequency(double w_ef, double beta, double tau, double tau_adapt) {
  const double arg = ((tau + tau_adapt) * beta - tau * w_ef) / (tau * w_ef);
  if (!(arg > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return std::sqrt(arg) / tau_adapt;
}

OscillationStats calcOscillationStats(const std::vector<double>& t, const std::vector<double>& x,
                                      double t_from, double amplitude_min) {
  OscillationStats s;
  const auto first = std::lower_bound(t.begin(), t.end(), t_from) - t.begin();
  const size_t n = t.size();
  if (n < 3 || size_t(first) + 2 >= n) return s;
  double lo = x[first], hi = x[first], sum = 0.0;
  for (size_t k = first; k < n; ++k) {
    lo = std::min(lo, x[k]);
    hi = std::max(hi, x[k]);
    sum += x[k];
  }
  s.amplitude = 0.5 * (hi - lo);
  s.mean = sum / double(n - first);
  const double level = 0.5 * (hi + lo);
  for (size_t k = first + 1; k < n; ++k)
    if (isUpCrossing(x[k - 1], x[k], level))
      s.crossings.push_back(calcCrossingTime(t[k - 1], x[k - 1], t[k], x[k], level));
  s.cycles = s.crossings.size() >= 2 ? int(s.crossings.size()) - 1 : 0;
  if (s.cycles >= 1) s.period = (s.crossings.back() - s.crossings.front()) / s.cycles;
  s.oscillating = s.cycles >= 2 && s.amplitude > amplitude_min;
  return s;
}

double calcPhaseLag(const std::vector<double>& t, const std::vector<double>& x,
                    const std::vector<double>& y, double t_from) {
  const auto sx = calcOscillationStats(t, x, t_from), sy = calcOscillationStats(t, y, t_from);
  if (!sx.oscillating || !sy.oscillating) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  int count = 0;
  for (double tx : sx.crossings) {
    auto it = std::lower_bound(sy.crossings.begin(), sy.crossings.end(), tx);
    if (it == sy.crossings.end()) break;
    sum += std::fmod((*it - tx) / sx.period, 1.0);
    ++count;
  }
  return count ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace cpgwalk
