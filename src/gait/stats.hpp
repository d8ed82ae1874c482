#pragma once
// Order statistics of a list of measures (strides, slides, clearances): NaN for an empty list.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace cpgwalk {

// the middle value (the mean of the two middle values for an even count)
inline double calcMedian(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// nearest-rank percentile, q in [0, 1]
inline double calcPercentile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const size_t k = size_t(std::ceil(q * double(v.size())));
  return v[std::clamp<size_t>(k, 1, v.size()) - 1];
}

inline double calcMean(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (double x : v) s += x;
  return s / double(v.size());
}

}  // namespace cpgwalk
