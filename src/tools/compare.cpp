#include "tools/compare.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "files/output.hpp"
#include "gait/cadence.hpp"
#include "gait/measures.hpp"

namespace cpgwalk {

GaitSummary calcGaitFromLog(const RunLog& log, const Params& p) {
  return calcLogGait(log.table(), p);
}

Params loadRunParams(const RunLog& log, const Params& fallback) {
  const auto side = sidecarPath(log.path());
  if (!std::filesystem::exists(side)) return fallback;
  return loadParams(side);
}

std::string formatMissing(double v, int decimals) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : std::string("-");
}

std::string formatRelativeChange(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b) || std::fabs(a) <= 1e-12) return "-";
  return fmt::format("{:+.1f} %", 100 * (b / a - 1));
}

namespace {

// the rows of the table: measures of gait/measures.hpp (their names and units)
const char* const kCompareMeasures[] = {"t_end_s",
                                        "distance_m",
                                        "speed_mps",
                                        "stride_period_s",
                                        "steps",
                                        "entrainment_step",
                                        "flight_fraction",
                                        "double_support_fraction",
                                        "swing_fraction_l",
                                        "swing_fraction_r",
                                        "slip_distance_m",
                                        "lateral_drift_m",
                                        "max_abs_trunk_roll_deg",
                                        "max_abs_trunk_pitch_deg",
                                        "mechanical_work_j",
                                        "cost_of_transport"};

// the outcome's first word: "completed", "fell", "diverged"; "-" when not recorded
std::string outcomeWord(const RunSidecar& s) {
  return s.outcome.empty() ? "-" : s.outcome.substr(0, s.outcome.find(' '));
}

}  // namespace

std::string formatGaitComparison(const RunLog& a, const GaitSummary& ga, const RunSidecar& sa,
                                 const RunLog& b, const GaitSummary& gb, const RunSidecar& sb) {
  auto outcome = [](const RunSidecar& s) {
    return s.found ? s.outcome : std::string("not recorded (no sidecar)");
  };
  const MeasureInput ia{ga, a.time().back(), outcomeWord(sa) == "completed"},
      ib{gb, b.time().back(), outcomeWord(sb) == "completed"};
  // what the numbers are measured on: the logs' rows, not every sample as the walk's summary
  const auto every = [](const RunLog& r) {
    const auto& t = r.time();
    return t.size() > 1 ? fmt::format("{:g} ms", 1e3 * (t[1] - t[0])) : std::string("-");
  };
  std::string out = fmt::format(
      "A = {} ({})\nB = {} ({})\nmeasured on the logs' rows (every {} and {}); a walk's "
      "summary (walk --summary) measures every 0.5 ms sample and differs in the last digits: "
      "the exercises ask for the summary's\n{:<26} {:>5} {:>12} {:>12} {:>12} {:>9}\n",
      a.path().string(), outcome(sa), b.path().string(), outcome(sb), every(a), every(b),
      "quantity", "unit", "A", "B", "B - A", "B/A - 1");
  out += fmt::format("{:<26} {:>5} {:>12} {:>12} {:>12} {:>9}\n", "outcome", "-", outcomeWord(sa),
                     outcomeWord(sb), "-", "-");
  // a missing value (no stride period, no entrainment: NaN) is "-", and so is any difference
  // or ratio with it
  for (const char* name : kCompareMeasures) {
    const WalkMeasure& m = getWalkMeasure(name);
    const double va = m.get(ia), vb = m.get(ib);
    const int decimals = m.integer ? 0 : 4;
    const double diff = vb - va;
    out += fmt::format("{:<26} {:>5} {:>12} {:>12} {:>12} {:>9}\n", m.name, m.unit,
                       formatMissing(va, decimals), formatMissing(vb, decimals),
                       std::isfinite(diff) ? fmt::format("{:+.{}f}", diff, decimals) : "-",
                       formatRelativeChange(va, vb));
  }
  return out;
}

}  // namespace cpgwalk
