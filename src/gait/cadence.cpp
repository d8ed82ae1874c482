#include "gait/cadence.hpp"

#include <cmath>

#include "gait/stats.hpp"
#include "params/params.hpp"
#include "util/crossing.hpp"

namespace cpgwalk {

double calcCleanStridePeriod(const GaitSummary& g, double spread) {
  const auto& td = g.touchdowns;
  if (td.size() < 4 || !(g.stride_period_s > 0)) return NAN;
  std::vector<double> periods;
  for (size_t k = td.size() / 2; k < td.size(); ++k) {
    if (k > td.size() / 2 && td[k].side == td[k - 1].side) return NAN;  // not alternating
    if (td[k].stride_period > 0) periods.push_back(td[k].stride_period);
  }
  if (periods.size() < 2) return NAN;
  const double m = calcMedian(periods);
  for (double p : periods)
    if (std::fabs(p / m - 1) > spread) return NAN;
  return g.stride_period_s;
}

GaitSummary calcSteppingGait(GaitSummary g, double spread) {
  g.stride_period_s = calcCleanStridePeriod(g, spread);
  if (!std::isfinite(g.stride_period_s)) g.entrainment_step = -1;
  return g;
}

double calcRhythmPeriod(const std::vector<double>& t, const std::vector<double>& x) {
  if (t.size() < 2 || t.size() != x.size()) return NAN;
  const double t_mid = 0.5 * (t.front() + t.back());
  const std::vector<double> up = calcUpCrossings(t, x, 0.0, t_mid);
  if (up.size() < 3) return NAN;
  std::vector<double> periods;
  for (size_t i = 1; i < up.size(); ++i) periods.push_back(up[i] - up[i - 1]);
  return calcMedian(periods);
}

GaitSummary calcLogGait(const DataTable& log, const Params& p) {
  return calcSteppingGait(calcGaitSummary(calcGaitSamplesFromLog(log), calcGaitOptions(p)),
                          p.analysis.stride_spread);
}

}  // namespace cpgwalk
