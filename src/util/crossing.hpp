#pragma once
// The upward crossings of a sampled signal, linearly interpolated: the one crossing rule of the
// package (the CPG's period and phase, a stride's period, the NO starts of entrainment, the
// walker's record of the left hip NO).
//
// x crosses `level` upward between samples (t0, x0) and (t1, x1) when x0 < level <= x1; the
// crossing is at t0 + (t1 - t0) (level - x0) / (x1 - x0).

#include <cstddef>
#include <limits>
#include <vector>

namespace cpgwalk {

inline bool isUpCrossing(double x0, double x1, double level = 0.0) {
  return x0 < level && x1 >= level;
}

// the time of an upward crossing (isUpCrossing(x0, x1, level))
inline double calcCrossingTime(double t0, double x0, double t1, double x1, double level = 0.0) {
  return t0 + (t1 - t0) * (level - x0) / (x1 - x0);
}

// every upward crossing of `level` by x(t) whose later sample is at t_from or later
inline std::vector<double> calcUpCrossings(
    const std::vector<double>& t, const std::vector<double>& x, double level = 0.0,
    double t_from = -std::numeric_limits<double>::infinity()) {
  std::vector<double> up;
  for (std::size_t k = 1; k < t.size() && k < x.size(); ++k)
    if (t[k] >= t_from && isUpCrossing(x[k - 1], x[k], level))
      up.push_back(calcCrossingTime(t[k - 1], x[k - 1], t[k], x[k], level));
  return up;
}

}  // namespace cpgwalk
