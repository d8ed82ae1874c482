#include "tools/compare.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "gait/cadence.hpp"
#include "io/output.hpp"
#include "params/units.hpp"

namespace cpgwalk {

GaitSummary calcGaitFromLog(const RunLog& log, const Params& p) {
  return calcLogGait(log.table(), p);
}

Params loadRunParams(const RunLog& log, const Params& fallback) {
  const auto side = sidecarPath(log.path());
  if (!std::filesystem::exists(side)) return fallback;
  return loadParams(side);
}

std::string formatGaitComparison(const RunLog& a, const GaitSummary& ga, const RunLog& b,
                                 const GaitSummary& gb) {
  struct Row {
    const char* name;
    double va, vb;
  };
  const double deg = kDegPerRad;
  const Row rows[] = {
      {"t_end [s]", a.time().back(), b.time().back()},
      {"distance [m]", ga.distance_m, gb.distance_m},
      {"speed (second half) [m/s]", ga.speed_mps, gb.speed_mps},
      {"stride period [s]", ga.stride_period_s, gb.stride_period_s},
      {"steps", double(ga.steps), double(gb.steps)},
      {"entrainment step", ga.entrainment_step >= 0 ? double(ga.entrainment_step) : NAN,
       gb.entrainment_step >= 0 ? double(gb.entrainment_step) : NAN},
      {"flight fraction", ga.flight_fraction, gb.flight_fraction},
      {"double support fraction", ga.double_support_fraction, gb.double_support_fraction},
      {"swing fraction left", ga.swing_fraction[0], gb.swing_fraction[0]},
      {"swing fraction right", ga.swing_fraction[1], gb.swing_fraction[1]},
      {"slip distance [m]", ga.slip_distance_m, gb.slip_distance_m},
      {"lateral drift [m]", ga.lateral_drift_m, gb.lateral_drift_m},
      {"max trunk roll [deg]", ga.max_abs_roll_rad * deg, gb.max_abs_roll_rad * deg},
      {"max trunk pitch [deg]", ga.max_abs_pitch_rad * deg, gb.max_abs_pitch_rad * deg},
      {"mechanical work [J]", ga.mechanical_work_j, gb.mechanical_work_j},
      {"cost of transport", ga.cost_of_transport, gb.cost_of_transport},
  };
  std::string out =
      fmt::format("A = {}\nB = {}\n{:<28} {:>12} {:>12} {:>12} {:>9}\n", a.path().string(),
                  b.path().string(), "quantity", "A", "B", "B - A", "B/A - 1");
  // a missing value (no entrainment, no stride period: NaN or a negative count) is "-"
  auto num = [](double v, const char* f) {
    return std::isfinite(v) ? fmt::format(f, v) : std::string("-");
  };
  for (const auto& r : rows) {
    const bool both = std::isfinite(r.va) && std::isfinite(r.vb);
    const std::string rel = both && std::fabs(r.va) > 1e-12
                                ? fmt::format("{:+.1f} %", 100 * (r.vb / r.va - 1))
                                : std::string("-");
    out += fmt::format("{:<28} {:>12} {:>12} {:>12} {:>9}\n", r.name, num(r.va, "{:.4f}"),
                       num(r.vb, "{:.4f}"), both ? fmt::format("{:+.4f}", r.vb - r.va) : "-", rel);
  }
  return out;
}

}  // namespace cpgwalk
