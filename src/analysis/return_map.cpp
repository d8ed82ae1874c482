#include "analysis/return_map.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace cpgwalk {

namespace {

// the mean of v[from, to)
double meanOf(const std::vector<double>& v, size_t from, size_t to) {
  double s = 0;
  for (size_t i = from; i < to; ++i) s += v[i];
  return to > from ? s / double(to - from) : NAN;
}

}  // namespace

ReturnMap calcReturnMap(const std::vector<std::vector<double>>& states, const ReturnMapOptions& o,
                        const std::vector<double>& min_scale) {
  ReturnMap r;
  r.strides = int(states.size());
  const size_t w = size_t(o.window), dims = states.empty() ? 0 : states.front().size();
  if (states.size() < w || dims == 0 || w < size_t(4 * o.max_period)) {
    r.why = fmt::format("{} strides, fewer than the {} examined", states.size(), w);
    return r;
  }
  const size_t first = states.size() - w;
  // each component in units of its rms over the window
  std::vector<double> scale(dims, 0.0);
  for (size_t n = first; n < states.size(); ++n)
    for (size_t i = 0; i < dims; ++i) scale[i] += states[n][i] * states[n][i] / double(w);
  for (size_t i = 0; i < dims; ++i) {
    scale[i] = std::max(std::sqrt(scale[i]), i < min_scale.size() ? min_scale[i] : 0.0);
    if (!(scale[i] > 0)) scale[i] = 1.0;
  }
  const auto distance = [&](size_t a, size_t b) {
    double d = 0;
    for (size_t i = 0; i < dims; ++i)
      d = std::max(d, std::fabs(states[first + a][i] - states[first + b][i]) / scale[i]);
    return d;
  };
  double best = INFINITY;
  for (size_t k = 1; k <= size_t(o.max_period); ++k) {
    // the distance of each state to the state of its phase in the window's last k strides
    double early = 0, late = 0;
    for (size_t n = 0; n + k < w; ++n) {
      const size_t phase = w - k + (n % k + k - (w - k) % k) % k;
      const double e = distance(n, phase);
      (n < w / 2 ? early : late) = std::max(n < w / 2 ? early : late, e);
    }
    // the stride-to-stride change at this k
    std::vector<double> change;
    for (size_t n = 0; n + k < w; ++n) change.push_back(distance(n, n + k));
    const size_t third = change.size() / 3;
    const double a = meanOf(change, 0, third),
                 b = meanOf(change, change.size() - third, change.size());
    const double steps = double(change.size() - third) / double(k);  // k-strides apart
    const double contraction = a > 0 ? std::pow(b / a, 1.0 / steps) : NAN;
    if (late < best) best = late, r.residual = late, r.contraction = contraction;
    // on the cycle for the whole window, or approaching it
    const bool on = late <= o.tolerance,
               attracts = early <= o.tolerance || (late <= early && contraction < 1.0);
    if (!on || !attracts) continue;
    r.period = int(k);
    r.residual = late;
    r.contraction = contraction;
    r.settled = early <= o.tolerance;
    return r;
  }
  r.why = r.residual > o.tolerance
              ? fmt::format(
                    "no cycle of up to {} strides: the last {} strides stay {:.1f} % of their size "
                    "(rms) "
                    "from one at best (tolerance {:.1f} %)",
                    o.max_period, w / 2, 100 * r.residual, 100 * o.tolerance)
              : fmt::format(
                    "the cycle does not attract: the change from cycle to cycle grows by a "
                    "factor {:.2f} per cycle",
                    r.contraction);
  return r;
}

std::vector<std::vector<double>> calcStrideStates(
    const std::vector<Touchdown>& d, const std::function<std::vector<double>(double)>& at) {
  std::vector<std::vector<double>> states;
  double last_left = NAN, first_right = NAN;
  int rights = 0;  // right touchdowns since the last left one
  for (const Touchdown& td : d) {
    if (td.side == kRight) {
      if (rights++ == 0) first_right = td.t;
      continue;
    }
    if (std::isfinite(last_left)) {
      const double period = td.t - last_left;
      std::vector<double> x = {period, rights > 0 ? first_right - last_left : period,
                               double(rights)};
      if (at) {
        const std::vector<double> more = at(td.t);
        x.insert(x.end(), more.begin(), more.end());
      }
      if (std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); }))
        states.push_back(std::move(x));
    }
    last_left = td.t;
    rights = 0;
  }
  return states;
}

int calcLimitCycleStrides(const GaitSummary& g) {
  return calcReturnMap(calcStrideStates(g.touchdowns)).period;
}

}  // namespace cpgwalk
