#pragma once
// What the claims' checks measure on a logged signal x(t) (report/claims.cpp): its cycle periods,
// its value between rows, how far its last cycle is from the one before, its roughness, and the
// correlation of two signals.

#include <cstddef>
#include <vector>

namespace cpgwalk {

// cycle periods of a signal from its upward crossings of its overall mid-range level [s]
std::vector<double> calcCyclePeriods(const std::vector<double>& t, const std::vector<double>& x);
// cycle periods between its upward crossings of 0 (linearly interpolated): the NO output
// theta_hat = y_e - y_f swings about 0, and its start from rest is no crossing (C3) [s]
std::vector<double> calcZeroCrossingPeriods(const std::vector<double>& t,
                                            const std::vector<double>& x);
// x at time tq, linearly interpolated between the rows of t (NaN outside them)
double calcValueAt(const std::vector<double>& t, const std::vector<double>& x, double tq);
// rms of x(t) - x(t - T) over one period T, over the range of x there: the last period
// (back = 0), or the one `back` periods before it [-]
double calcCycleMismatch(const std::vector<double>& t, const std::vector<double>& x, double T,
                         size_t back = 0);
// Pearson's correlation of two series of one length (NaN when one is constant)
double calcCorrelation(const std::vector<double>& a, const std::vector<double>& b);
// rms of x's second difference x_k - (x_{k-1} + x_{k+1}) / 2 (the log's rows), over x's range,
// for t >= t0: a smooth curve leaves (w dt)^2 / 2 of its amplitude, a jump or noise its size
double calcRoughness(const std::vector<double>& t, const std::vector<double>& x, double t0);

}  // namespace cpgwalk
