#include "exercise/single_joint.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "cpg/analysis.hpp"
#include "params/params.hpp"

namespace cpgwalk {

double calcThighInertia(const BodyParams& b) {
  const auto& t = b.thigh;
  return t.inertia[1] + t.mass * 0.25 * t.length * t.length;
}

double calcSampleHoldRadius(double inertia, double kp, double kd, double ts) {
  // theta+ = theta + ts omega + ts^2 tau / (2 I), omega+ = omega + ts tau / I
  const double a = ts * ts / (2 * inertia), b = ts / inertia;
  const double m00 = 1 - kp * a, m01 = ts - kd * a, m10 = -kp * b, m11 = 1 - kd * b;
  const double tr = m00 + m11, det = m00 * m11 - m01 * m10;
  const std::complex<double> root = std::sqrt(std::complex<double>(0.25 * tr * tr - det));
  return std::max(std::abs(0.5 * tr + root), std::abs(0.5 * tr - root));
}

namespace {

// the boundary of stable(x) on (0, hi], stable below it
template <class F>
double bisectBound(F stable, double hi) {
  double lo = 0.0;
  while (stable(hi)) hi *= 2;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

double calcMaxStableTs(double inertia, double kp, double kd) {
  return bisectBound([&](double ts) { return calcSampleHoldRadius(inertia, kp, kd, ts) < 1.0; },
                     1e-3);
}

double calcMaxStableKd(double inertia, double kp, double ts) {
  return bisectBound([&](double kd) { return calcSampleHoldRadius(inertia, kp, kd, ts) < 1.0; },
                     1.0);
}

Tracking calcSineTracking(double inertia, double kp, double kd, double ts, double period) {
  const long n = std::lround(20 * period / ts);
  std::vector<double> t(n), ref(n), q(n);
  double th = 0, om = 0;
  for (long k = 0; k < n; ++k) {
    t[k] = k * ts;
    ref[k] = std::sin(2 * M_PI * t[k] / period);
    q[k] = th;
    const double tau = kp * (ref[k] - th) - kd * om;
    th += ts * om + ts * ts * tau / (2 * inertia);
    om += ts * tau / inertia;
  }
  const double from = 10 * period;
  const auto sr = calcOscillationStats(t, ref, from), sq = calcOscillationStats(t, q, from);
  Tracking tr;
  tr.amplitude_ratio = sr.amplitude > 0 ? sq.amplitude / sr.amplitude : 0.0;
  tr.lag_s = calcPhaseLag(t, ref, q, from) * period;
  return tr;
}

}  // namespace cpgwalk
