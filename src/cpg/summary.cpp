#include "cpg/summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "cpg/network.hpp"

namespace cpgwalk {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// the measured window: the second half of the run, after the start-up
double measureFrom(double duration) {
  return 0.5 * duration;
}

std::string periodText(double x) {
  return std::isfinite(x) ? formatPeriodValue(x) + " s" : formatPeriodValue(x);
}

}  // namespace

MatsuokaPrediction calcMatsuokaPrediction(const CpgParams& p) {
  MatsuokaPrediction m;
  m.region = calcMatsuokaRegion(p.w_ef, p.beta, p.tau, p.tau_adapt);
  m.omega = calcMatsuokaFrequency(p.w_ef, p.beta, p.tau, p.tau_adapt);
  m.period = std::isfinite(m.omega) && m.omega > 0 ? 2 * M_PI / m.omega : kNaN;
  return m;
}

SingleNoSummary calcSingleNo(const CpgParams& p, double duration, double dt) {
  SingleNoSummary s;
  s.duration = duration;
  s.t_from = measureFrom(duration);
  s.matsuoka = calcMatsuokaPrediction(p);
  const auto trace = simulateCpg(isolateOscillators(p), duration, dt, dt);
  s.diverged_at = trace.diverged_at;
  s.stats = calcOscillationStats(trace.t, trace.thetaHat(kLeftHip), s.t_from);
  return s;
}

CpgSummary calcCpgSummary(const CpgParams& p, double duration, double dt) {
  CpgSummary s;
  s.duration = duration;
  s.t_from = measureFrom(duration);
  const auto trace = simulateCpg(p, duration, dt, dt);
  s.diverged_at = trace.diverged_at;
  std::array<std::vector<double>, 4> th;
  s.oscillating = !trace.diverged();
  for (int i = 0; i < 4; ++i) {
    th[i] = trace.thetaHat(i);
    s.osc[i] = calcOscillationStats(trace.t, th[i], s.t_from);
    s.oscillating = s.oscillating && s.osc[i].oscillating;
  }
  for (int i = 0; i < 4; ++i)
    s.lag[i] = i == kLeftHip ? (s.osc[i].oscillating ? 0.0 : kNaN)
                             : calcPhaseLag(trace.t, th[kLeftHip], th[i], s.t_from);
  s.single = calcSingleNo(p, duration, dt);
  return s;
}

double calcNetworkPeriod(const CpgSummary& s) {
  return s.osc[kLeftHip].oscillating ? s.osc[kLeftHip].period : kNaN;
}

std::string formatPeriodValue(double period) {
  return std::isfinite(period) ? fmt::format("{:.4f}", period) : std::string("none");
}

std::string formatCpgDivergence(double t, const CpgParams& p) {
  return fmt::format(
      "diverged at t = {:.6g} s: the state left the finite range (tau = {} s, tau' = {} s; an "
      "integration step sim.cpg_dt far above them is unstable)",
      t, p.tau, p.tau_adapt);
}

std::string formatSingleNo(const SingleNoSummary& s, const CpgParams& p) {
  const auto& m = s.matsuoka;
  std::string out = fmt::format(
      "one NO alone (eqs. 1-3): u0 = {}, beta = {}, tau = {} s, tau' = {} s, w_ef = {}\n"
      "matsuoka region: {:.4f} < w_ef < {:.4f} (1 + tau/tau' < w_ef < 1 + beta): w_ef = {} is "
      "{}\n"
      "matsuoka frequency: {}\n",
      p.u0, p.beta, p.tau, p.tau_adapt, p.w_ef, m.region.w_ef_min, m.region.w_ef_max, p.w_ef,
      m.region.inside ? "inside (oscillates)" : "outside (no sustained oscillation)",
      // outside the region there is no oscillation whose period the formula would predict
      !m.region.inside         ? std::string("none outside the region (no oscillation to predict)")
      : std::isfinite(m.omega) ? fmt::format("omega = {:.4f} rad/s, period 2 pi/omega = {}",
                                             m.omega, periodText(m.period))
                               : std::string("omega = none rad/s, period 2 pi/omega = none"));
  out += fmt::format("simulated ({} s, measured from {} s): oscillating = {}, period = {}",
                     s.duration, s.t_from, s.stats.oscillating ? "yes" : "no",
                     s.stats.oscillating ? periodText(s.stats.period) : std::string("none"));
  if (s.stats.oscillating && std::isfinite(m.period))
    out +=
        fmt::format(" ({:+.1f} % from Matsuoka's)", 100 * (s.stats.period - m.period) / m.period);
  out += fmt::format(", amplitude of theta_hat = {:.4f}\n", s.stats.amplitude);
  if (std::isfinite(s.diverged_at)) out += formatCpgDivergence(s.diverged_at, p) + "\n";
  return out;
}

std::string formatCpgSummary(const CpgSummary& s, const CpgParams& p) {
  std::string out = fmt::format(
      "four-NO network (Fig. 4, zero feedback), {} s, measured from {} s: oscillating = {}\n",
      s.duration, s.t_from, s.oscillating ? "yes" : "no");
  if (std::isfinite(s.diverged_at)) out += formatCpgDivergence(s.diverged_at, p) + "\n";
  out += "NO  oscillating  period [s]  amplitude [-]  lag behind lh [cycles]\n";
  for (int i = 0; i < 4; ++i) {
    const auto& o = s.osc[i];
    out += fmt::format(
        "{:<3} {:<12} {:<11} {:<14.4f} {}\n", kOscNames[i], o.oscillating ? "yes" : "no",
        o.oscillating ? fmt::format("{:.4f}", o.period) : std::string("-"), o.amplitude,
        std::isfinite(s.lag[i]) ? fmt::format("{:.3f}", s.lag[i]) : "-");
  }
  const double net = calcNetworkPeriod(s);
  out += fmt::format(
      "network period {} beside one NO alone: simulated {}, Matsuoka's prediction {}\n",
      periodText(net),
      s.single.stats.oscillating ? periodText(s.single.stats.period) : std::string("none"),
      periodText(s.single.matsuoka.period));
  out += formatSingleNo(s.single, p);
  return out;
}

std::array<CpgParams, 3> calcTimeConstantParams(const CpgParams& p) {
  CpgParams b = p, printed = p;
  std::swap(b.tau, b.tau_adapt);
  printed.tau = std::max(p.tau, p.tau_adapt);  // Table II prints the larger one first
  printed.tau_adapt = std::min(p.tau, p.tau_adapt);
  printed.adaptation_input = AdaptationInput::kPotential;  // eq. 2 prints u
  return {p, b, printed};
}

const std::vector<std::string>& getTimeConstantColumns() {
  static const std::vector<std::string> cols = {"reading",
                                                "tau_s",
                                                "tau_adapt_s",
                                                "condition_w_ef_min",
                                                "isolated_inside_region",
                                                "network_oscillates",
                                                "network_period_s",
                                                "network_amplitude",
                                                "isolated_oscillates",
                                                "lh_rh_phase_lag_cycles",
                                                "adaptation_by_u"};
  return cols;
}

std::vector<double> calcTimeConstantReading(int reading, const CpgParams& cp, const CpgTrace& tr,
                                            double duration, double t_from, double dt) {
  const auto region = calcMatsuokaRegion(cp.w_ef, cp.beta, cp.tau, cp.tau_adapt);
  const auto net = calcOscillationStats(tr.t, tr.thetaHat(kLeftHip), t_from);
  const auto iso = measureOscillation(isolateOscillators(cp), kLeftHip, duration, t_from, dt);
  const double lag = calcPhaseLag(tr.t, tr.thetaHat(kLeftHip), tr.thetaHat(kRightHip), t_from);
  return {double(reading),
          cp.tau,
          cp.tau_adapt,
          region.w_ef_min,
          double(region.inside),
          double(net.oscillating),
          net.period,
          net.amplitude,
          double(iso.oscillating),
          lag,
          double(cp.adaptation_input == AdaptationInput::kPotential)};
}

std::vector<std::map<std::string, double>> calcTimeConstantReadings(const CpgParams& p,
                                                                    double duration, double dt) {
  const auto readings = calcTimeConstantParams(p);
  std::vector<std::map<std::string, double>> rows;
  int reading = 0;
  for (const CpgParams* cp : {&readings[0], &readings[1], &readings[2]}) {
    const CpgTrace tr = simulateCpg(*cp, duration, dt, 0.002);
    const auto v = calcTimeConstantReading(reading++, *cp, tr, duration, duration / 2, dt);
    std::map<std::string, double> row;
    for (size_t i = 0; i < v.size(); ++i) row[getTimeConstantColumns()[i]] = v[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace cpgwalk
