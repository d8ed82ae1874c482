#pragma once
// Analysis of oscillator outputs: Matsuoka's analytic results and measurements on time series.
//
//   calcMatsuokaRegion     1 + tau/tau' < w_ef < 1 + beta  (Matsuoka 1985, isolated pair)
//   calcMatsuokaFrequency  omega_n = (1/tau') sqrt(((tau + tau') beta - tau w_ef) / (tau w_ef))
//                          (Matsuoka 2011, describing-function approximation) [rad/s]
//   calcOscillationStats   period, amplitude and cycle count of a sampled signal
//   calcPhaseLag           lag of one periodic signal behind another, in cycles

#include <vector>

namespace cpgwalk {

struct MatsuokaRegion {
  double w_ef_min;  // 1 + tau/tau': below it the equilibrium is stable [-]
  double w_ef_max;  // 1 + beta: above it one neuron wins and stays on [-]
  bool inside;      // w_ef_min < w_ef < w_ef_max
};
MatsuokaRegion calcMatsuokaRegion(double w_ef, double beta, double tau, double tau_adapt);

// natural angular frequency [rad/s]; NaN where the approximation has no real value
double calcMatsuokaFrequency(double w_ef, double beta, double tau, double tau_adapt);

struct OscillationStats {
  bool oscillating = false;       // at least 3 upward crossings and amplitude above the threshold
  double period = 0.0;            // mean time between upward crossings of the mean [s]
  double amplitude = 0.0;         // (max - min) / 2 over the window [same unit as x]
  double mean = 0.0;              // mean over the window
  int cycles = 0;                 // number of complete cycles in the window
  std::vector<double> crossings;  // times of upward crossings of the mean [s]
};

// Measures x(t) over t >= t_from. Crossings are of the window's mid-range level, located by
// linear interpolation. amplitude_min: smaller amplitudes count as not oscillating.
OscillationStats calcOscillationStats(const std::vector<double>& t, const std::vector<double>& x,
                                      double t_from, double amplitude_min = 1e-2);

// Lag of y behind x in cycles, in [0, 1): the mean over x's crossings of
// (next crossing of y - crossing of x) / period. NaN if either does not oscillate.
double calcPhaseLag(const std::vector<double>& t, const std::vector<double>& x,
                    const std::vector<double>& y, double t_from);

}  // namespace cpgwalk
