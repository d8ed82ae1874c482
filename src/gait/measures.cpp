#include "gait/measures.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "params/units.hpp"
#include "robot/walk_log.hpp"

namespace cpgwalk {

namespace {

// 100 a / b, rounded as written (NaN unless b > 0)
double percentOf(double a, double b) {
  return b > 0 ? 100 * a / b : NAN;
}

}  // namespace

const std::vector<WalkMeasure>& getWalkMeasures() {
  using In = MeasureInput;
  // clang-format off
  static const std::vector<WalkMeasure> k = {
    {"t_end_s", "s", "when the walk ended (its duration when it completed)",
     [](const In& i) { return i.t_end; }, false, false, false},
    {"completed", "-", "1 when the walk neither fell nor diverged, else 0",
     [](const In& i) { return i.completed ? 1.0 : 0.0; }, true, false, false},
    {"distance_m", "m", "forward travel of the trunk centre, x(t_end) - x(0)",
     [](const In& i) { return i.gait.distance_m; }},
    {"lateral_drift_m", "m", "|y(t_end) - y(0)| of the trunk centre",
     [](const In& i) { return i.gait.lateral_drift_m; }},
    {"steps", "-", "touchdowns (stances that are not scuffs)",
     [](const In& i) { return double(i.gait.steps); }, true},
    {"stride_period_s", "s", "median stride period over the second half (none: no clean stepping)",
     [](const In& i) { return i.gait.stride_period_s; }},
    {"speed_mps", "m/s", "forward speed over the second half",
     [](const In& i) { return i.gait.speed_mps; }},
    {"flight_fraction", "-", "fraction of the samples with both feet unloaded",
     [](const In& i) { return i.gait.flight_fraction; }},
    {"flight_percent", "%", "flight_fraction in percent",
     [](const In& i) { return 100 * i.gait.flight_fraction; }, false, false, false},
    {"double_support_fraction", "-", "fraction of the samples with both feet loaded",
     [](const In& i) { return i.gait.double_support_fraction; }},
    {"entrainment_step", "-",
     "first step after which every stride period stays within analysis.stride_tolerance of the "
     "final one (none: never)",
     [](const In& i) { return i.gait.entrainment_step > 0 ? double(i.gait.entrainment_step) : NAN; },
     true},
    {"max_abs_trunk_roll_deg", "deg", "largest |trunk roll| over the walk",
     [](const In& i) { return toDeg(i.gait.max_abs_roll_rad); }},
    {"max_abs_trunk_pitch_deg", "deg", "largest |trunk pitch| over the walk",
     [](const In& i) { return toDeg(i.gait.max_abs_pitch_rad); }},
    {"swing_fraction_l", "-", "fraction of the samples the left foot is unloaded",
     [](const In& i) { return i.gait.swing_fraction[0]; }},
    {"swing_fraction_r", "-", "fraction of the samples the right foot is unloaded",
     [](const In& i) { return i.gait.swing_fraction[1]; }},
    {"slip_distance_m", "m", "the feet's slip, each weighted by the share of the weight it carries",
     [](const In& i) { return i.gait.slip_distance_m; }},
    {"mechanical_work_j", "J", "integral of sum |tau * dq/dt| over the joints",
     [](const In& i) { return i.gait.mechanical_work_j; }},
    {"cost_of_transport", "-",
     "mechanical work over m g distance (C12's measure; none without forward progress)",
     [](const In& i) { return i.gait.distance_m > 0 ? i.gait.cost_of_transport : NAN; }},
    {"drift_percent", "%", "lateral over forward travel in the second half, in percent",
     [](const In& i) { return percentOf(i.gait.half_drift_m, i.gait.half_distance_m); },
     false, false, false},
    // the footfalls of the second half
    {"stances", "-", "stances of both feet",
     [](const In& i) { return double(i.gait.footfall.stances); }, true, true},
    {"scuffs", "-", "brief loaded contacts of a swing foot",
     [](const In& i) { return double(i.gait.footfall.scuffs); }, true, true},
    {"max_contacts_per_stance", "-", "loaded contacts in one stance at most",
     [](const In& i) { return double(i.gait.footfall.max_contacts); }, true, true},
    {"hops", "-", "airborne gaps over analysis.max_gap inside a stance",
     [](const In& i) { return double(i.gait.footfall.hops); }, true, true},
    {"mean_contacts_per_stance", "-", "loaded contacts per stance on average",
     [](const In& i) { return i.gait.footfall.mean_contacts; }, false, true},
    {"longest_in_stance_gap_s", "s", "the longest airborne gap inside a stance",
     [](const In& i) { return i.gait.footfall.longest_gap; }, false, true},
    {"stance_time_s", "s", "mean stance duration",
     [](const In& i) { return i.gait.footfall.stance_time; }, false, true},
    {"swing_time_s", "s", "mean swing duration",
     [](const In& i) { return i.gait.footfall.swing_time; }, false, true},
    {"duty_factor", "-", "stance time over stance plus swing time",
     [](const In& i) { return i.gait.footfall.duty_factor; }, false, true},
    {"stride_length_m", "m", "median distance between one foot's touchdowns",
     [](const In& i) { return i.gait.footfall.stride_length; }, false, true},
    {"step_length_m", "m", "median distance between the feet's successive touchdowns",
     [](const In& i) { return i.gait.footfall.step_length; }, false, true},
    {"slide_median_m", "m", "median loaded slide of a stance",
     [](const In& i) { return i.gait.footfall.slide_median; }, false, true},
    {"slide_p90_m", "m", "90th percentile of the loaded slide of a stance",
     [](const In& i) { return i.gait.footfall.slide_p90; }, false, true},
    {"slide_max_m", "m", "largest loaded slide of a stance",
     [](const In& i) { return i.gait.footfall.slide_max; }, false, true},
    {"peak_slip_speed_mps", "m/s", "largest slip speed over the stances",
     [](const In& i) { return i.gait.footfall.peak_slip_speed; }, false, true},
    {"clearance_min_m", "m", "lowest swing clearance of the sole",
     [](const In& i) { return i.gait.footfall.clearance_min; }, false, true},
    {"clearance_p10_m", "m", "10th percentile of the swing clearance",
     [](const In& i) { return i.gait.footfall.clearance_p10; }, false, true},
    {"clearance_median_m", "m", "median swing clearance",
     [](const In& i) { return i.gait.footfall.clearance_median; }, false, true},
    {"slide_percent", "%", "slide_p90_m over stride_length_m, in percent (the criteria's slide)",
     [](const In& i) {
       return percentOf(i.gait.footfall.slide_p90, i.gait.footfall.stride_length);
     }, false, true, false},
    {"clearance_mm", "mm", "clearance_p10_m in millimetres (the criteria's clearance)",
     [](const In& i) { return 1000 * i.gait.footfall.clearance_p10; }, false, true, false},
  };
  // clang-format on
  return k;
}

std::string findColumnUnit(const std::string& column) {
  if (std::string u = walklog::unit(column); !u.empty()) return u;
  for (const auto& m : getWalkMeasures())
    if (column == m.name) return m.unit;
  // the naming rule: the unit is the name's last part
  static const std::pair<const char*, const char*> kSuffixes[] = {
      {"_s", "s"},     {"_m", "m"},     {"_mps", "m/s"}, {"_Ns", "N s"}, {"_N", "N"},
      {"_deg", "deg"}, {"_rad", "rad"}, {"_j", "J"},     {"_w", "W"},    {"_hz", "Hz"}};
  for (const auto& [suffix, unit] : kSuffixes) {
    const std::string s = suffix;
    if (column.size() > s.size() && column.compare(column.size() - s.size(), s.size(), s) == 0)
      return unit;
  }
  return "";
}

std::string findColumnUnitOrDimensionless(const std::string& column) {
  const std::string u = findColumnUnit(column);
  return u.empty() ? "-" : u;
}

const WalkMeasure& getWalkMeasure(const std::string& name) {
  for (const WalkMeasure& m : getWalkMeasures())
    if (name == m.name) return m;
  std::string known;
  for (const WalkMeasure& m : getWalkMeasures())
    known += (known.empty() ? "" : ", ") + std::string(m.name);
  throw std::invalid_argument(fmt::format("no walk measure '{}' (measures: {})", name, known));
}

double calcWalkMeasure(const std::string& name, const MeasureInput& in) {
  return getWalkMeasure(name).get(in);
}

std::vector<double> calcWalkMeasures(const std::vector<std::string>& names,
                                     const MeasureInput& in) {
  std::vector<double> v;
  v.reserve(names.size());
  for (const auto& n : names) v.push_back(calcWalkMeasure(n, in));
  return v;
}

}  // namespace cpgwalk
