#include "gait/entrainment.hpp"

#include <algorithm>
#include <cmath>

#include "gait/stats.hpp"

namespace cpgwalk {

EntrainmentOptions calcEntrainmentOptions(const Params& p) {
  return {p.analysis.entrain_period_tolerance, p.analysis.entrain_phase_tolerance};
}

namespace {

// a phase difference wrapped to [-0.5, 0.5)
double wrapPhase(double d) {
  return d - std::floor(d + 0.5);
}

// the circular median of phases (as deviations from the last one, unwrapped), in [0, 1)
double calcPhaseMedian(const std::vector<double>& phases) {
  if (phases.empty()) return NAN;
  const double ref = phases.back();
  std::vector<double> d;
  for (double p : phases) d.push_back(wrapPhase(p - ref));
  const double m = ref + calcMedian(d);
  return m - std::floor(m);
}

}  // namespace

Entrainment calcEntrainment(const std::vector<double>& no_up, const GaitSummary& g, double t_end,
                            const EntrainmentOptions& o) {
  Entrainment e;
  e.no_starts = no_up;
  e.stride_period = g.stride_period_s > 0 ? g.stride_period_s : NAN;
  e.stride_step = g.entrainment_step;
  const double t_mid = 0.5 * t_end;
  const auto& td = g.touchdowns;
  // step k (from 1) is touchdown k - 1; the step by which time t is reached
  const auto stepAt = [&](double t) {
    return 1 +
           int(std::count_if(td.begin(), td.end(), [&](const Touchdown& d) { return d.t < t; }));
  };
  for (size_t i = 1; i < no_up.size(); ++i) e.no_periods.push_back(no_up[i] - no_up[i - 1]);
  std::vector<double> late;
  for (size_t i = 0; i < e.no_periods.size(); ++i)
    if (no_up[i] >= t_mid) late.push_back(e.no_periods[i]);
  if (e.no_periods.size() < 3 || late.empty()) return e;
  e.no_period = calcMedian(late);
  e.no_scatter = 0.0;
  for (size_t i = 0; i < e.no_periods.size(); ++i)
    if (no_up[i] >= t_mid)
      e.no_scatter = std::max(e.no_scatter, std::fabs(e.no_periods[i] / e.no_period - 1));
  for (int i = int(e.no_periods.size()) - 1; i >= 0; --i) {
    if (std::fabs(e.no_periods[i] / e.no_period - 1) > o.period_tolerance) break;
    e.no_cycle = i;
  }
  if (e.no_cycle >= 0) e.no_step = stepAt(no_up[e.no_cycle]);
  e.locked = std::isfinite(e.stride_period) &&
             std::fabs(e.no_period / e.stride_period - 1) <= o.period_tolerance;

  // each touchdown's phase within its NO cycle, each foot's final phase
  std::array<std::vector<double>, 2> late_phases;
  for (const Touchdown& d : td) {
    const size_t i = std::upper_bound(no_up.begin(), no_up.end(), d.t) - no_up.begin();
    double ph = NAN;
    if (i >= 1 && i < no_up.size()) ph = (d.t - no_up[i - 1]) / (no_up[i] - no_up[i - 1]);
    e.phases.push_back(ph);
    if (d.t >= t_mid && std::isfinite(ph)) late_phases[d.side].push_back(ph);
  }
  if (late_phases[0].empty() || late_phases[1].empty()) return e;
  for (int side : {0, 1}) e.phase[side] = calcPhaseMedian(late_phases[side]);
  e.phase_scatter = 0.0;
  for (int k = int(td.size()) - 1; k >= 0; --k) {
    const double dev = std::fabs(wrapPhase(e.phases[k] - e.phase[td[k].side]));
    if (td[k].t >= t_mid && std::isfinite(dev)) e.phase_scatter = std::max(e.phase_scatter, dev);
  }
  int k0 = -1;
  for (int k = int(td.size()) - 1; k >= 0; --k) {
    if (std::isnan(e.phases[k]) && td[k].t >= no_up.back()) continue;  // after the last cycle
    const double dev = std::fabs(wrapPhase(e.phases[k] - e.phase[td[k].side]));
    if (!(dev <= o.phase_tolerance)) break;  // NaN (before the first NO cycle) stops it too
    k0 = k;
  }
  e.phase_step = k0 >= 0 ? k0 + 1 : -1;
  return e;
}

bool isEntrainedAsPaper(const Entrainment& e) {
  return e.locked && e.no_step > 0 && e.phase_step > 0 &&
         std::max(e.no_step, e.phase_step) <= kEntrainedByStep;
}

}  // namespace cpgwalk
