#include "report/signals.hpp"

#include <algorithm>
#include <cmath>

#include "cpg/analysis.hpp"
#include "util/crossing.hpp"

namespace cpgwalk {

// cycle periods of a signal from its upward crossings of its overall mid-range level
std::vector<double> calcCyclePeriods(const std::vector<double>& t, const std::vector<double>& x) {
  std::vector<double> p;
  if (t.size() < 3) return p;
  const OscillationStats s = calcOscillationStats(t, x, t.front());
  for (size_t i = 1; i < s.crossings.size(); ++i) p.push_back(s.crossings[i] - s.crossings[i - 1]);
  return p;
}

// cycle periods of a signal between its upward crossings of 0 (linearly interpolated): the NO
// output theta_hat = y_e - y_f swings about 0, and its start from rest is no crossing (C3)
std::vector<double> calcZeroCrossingPeriods(const std::vector<double>& t,
                                            const std::vector<double>& x) {
  const std::vector<double> up = calcUpCrossings(t, x);
  std::vector<double> p;
  for (size_t i = 1; i < up.size(); ++i) p.push_back(up[i] - up[i - 1]);
  return p;
}

// x at time tq, linearly interpolated between the rows of t (NaN outside them)
double calcValueAt(const std::vector<double>& t, const std::vector<double>& x, double tq) {
  const size_t j = std::lower_bound(t.begin(), t.end(), tq) - t.begin();
  if (j >= t.size() || (j == 0 && tq < t.front())) return NAN;
  if (j == 0) return x[0];
  const double a = (tq - t[j - 1]) / (t[j] - t[j - 1]);
  return x[j - 1] + a * (x[j] - x[j - 1]);
}

// rms of x(t) - x(t - T) over one period T, over the range of x there: the last period
// (back = 0), or the one `back` periods before it
double calcCycleMismatch(const std::vector<double>& t, const std::vector<double>& x, double T,
                         size_t back) {
  const double t_end = t.back() - double(back) * T;
  double sum = 0.0, lo = 1e300, hi = -1e300;
  int n = 0;
  for (size_t k = 0; k < t.size() && t[k] <= t_end; ++k) {
    if (t[k] < t_end - T) continue;
    const double xp = calcValueAt(t, x, t[k] - T);  // one period earlier
    if (std::isnan(xp)) continue;
    sum += (x[k] - xp) * (x[k] - xp);
    lo = std::min(lo, x[k]);
    hi = std::max(hi, x[k]);
    ++n;
  }
  if (n < 2 || hi <= lo) return NAN;
  return std::sqrt(sum / n) / (hi - lo);
}

double calcCorrelation(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = a.size();
  double ma = 0, mb = 0;
  for (size_t k = 0; k < n; ++k) ma += a[k] / n, mb += b[k] / n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t k = 0; k < n; ++k) {
    sab += (a[k] - ma) * (b[k] - mb);
    saa += (a[k] - ma) * (a[k] - ma);
    sbb += (b[k] - mb) * (b[k] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : NAN;
}

// rms of x's second difference x_k - (x_{k-1} + x_{k+1}) / 2 (the log's rows), over x's range,
// for t >= t0: a smooth curve leaves (w dt)^2 / 2 of its amplitude, a jump or noise its size
double calcRoughness(const std::vector<double>& t, const std::vector<double>& x, double t0) {
  double sum = 0, lo = 1e300, hi = -1e300;
  int n = 0;
  for (size_t k = 1; k + 1 < t.size(); ++k) {
    if (t[k] < t0) continue;
    const double d = x[k] - 0.5 * (x[k - 1] + x[k + 1]);
    sum += d * d;
    lo = std::min(lo, x[k]);
    hi = std::max(hi, x[k]);
    ++n;
  }
  return n > 1 && hi > lo ? std::sqrt(sum / n) / (hi - lo) : NAN;
}

}  // namespace cpgwalk
