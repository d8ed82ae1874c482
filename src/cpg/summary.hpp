#pragma once
// What a student asks of a CPG run: does it oscillate, at which period and amplitude, with
// which phase lags, and how does that compare with Matsuoka's analytic results.
//
//   calcCpgSummary     the four-NO network of Table II with zero feedback (Fig. 4)
//   calcSingleNo       one NO alone (every cross-oscillator weight zero), the isolated pair
//                      of eqs. 1-3 for which Matsuoka's region and frequency are derived
// Both measure theta_hat = y_e - y_f (eqs. 8-9) over the second half of the run.

#include <array>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "cpg/analysis.hpp"
#include "cpg/network.hpp"
#include "params/params.hpp"

namespace cpgwalk {

// Matsuoka's predictions for one isolated NO with the given parameters
struct MatsuokaPrediction {
  MatsuokaRegion region;  // 1 + tau/tau' < w_ef < 1 + beta (Matsuoka 1985)
  double omega = 0.0;     // natural angular frequency (Matsuoka 2011) [rad/s]; NaN if none
  double period = 0.0;    // 2 pi / omega [s]; NaN if none
};
MatsuokaPrediction calcMatsuokaPrediction(const CpgParams& p);

struct SingleNoSummary {
  double duration = 0.0;  // simulated [s]
  double t_from = 0.0;    // start of the measured window [s]
  MatsuokaPrediction matsuoka;
  OscillationStats stats;                                         // theta_hat of the NO
  double diverged_at = std::numeric_limits<double>::quiet_NaN();  // when its state left the finite
                                                                  // range [s]; NaN: it did not
};
SingleNoSummary calcSingleNo(const CpgParams& p, double duration, double dt);

struct CpgSummary {
  double duration = 0.0;                // simulated [s]
  double t_from = 0.0;                  // start of the measured window [s]
  std::array<OscillationStats, 4> osc;  // theta_hat of lh lk rh rk
  std::array<double, 4> lag{};          // lag behind the left hip NO [cycles], NaN if none
  bool oscillating = false;             // all four NOs oscillate
  SingleNoSummary single;               // one NO alone with the same parameters
  double diverged_at = std::numeric_limits<double>::quiet_NaN();  // when the network's state left
                                                                  // the finite range [s]
};
CpgSummary calcCpgSummary(const CpgParams& p, double duration, double dt);

// the run of `cpgwalk cpg` (its --duration) and of the lab's period, unless told otherwise [s]
inline constexpr double kCpgRunDuration = 10.0;

// the network's period: the left hip NO's [s]; NaN when it does not oscillate
double calcNetworkPeriod(const CpgSummary& s);
// a period as the summary prints it, without its unit: "0.6123", or "none" when not finite
std::string formatPeriodValue(double period);

// One reading of Table II's time constants (A1) in the columns of
// data/cpg-time-constants-summary.csv (getTimeConstantColumns(), "reading" first): Matsuoka's
// condition w_ef_min = 1 + tau/tau', whether w_ef is inside the region, whether the network
// (trace `tr`, zero feedback) and an isolated NO oscillate over t >= t_from, the network's period
// and amplitude, the left-right hip phase lag and whether eq. 2 is driven by u. Every reading:
// calcTimeConstantReadings.
const std::vector<std::string>& getTimeConstantColumns();
std::vector<double> calcTimeConstantReading(int reading, const CpgParams& cp, const CpgTrace& tr,
                                            double duration, double t_from, double dt);
// the readings of Table II's time constants: 0 the parameters as given, 1 tau and tau' swapped,
// 2 the printed form (the larger constant as the membrane's tau, as Table II's order prints it,
// and eq. 2 driven by u, as printed)
std::array<CpgParams, 3> calcTimeConstantParams(const CpgParams& p);
// the readings of calcTimeConstantParams, each simulated for `duration` s, as rows by column
// name (what claim C10 reads)
std::vector<std::map<std::string, double>> calcTimeConstantReadings(const CpgParams& p,
                                                                    double duration, double dt);

// plain-text reports, one quantity a line ("name: value unit")
std::string formatSingleNo(const SingleNoSummary& s, const CpgParams& p);
std::string formatCpgSummary(const CpgSummary& s, const CpgParams& p);
// "diverged at t = 0.0105 s: the state left the finite range (...)"
std::string formatCpgDivergence(double t, const CpgParams& p);

}  // namespace cpgwalk
