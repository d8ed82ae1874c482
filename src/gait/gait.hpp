#pragma once
// Gait measures computed from every sample of a walk.
//
// A foot is on the ground while its normal force is above analysis.contact_force. Its stances,
// swings, in-stance hops, scuffs, slides and swing clearances are measured by footfall.hpp; a
// touchdown is the start of a stance that is not a scuff (the stance the feet start in at
// t = 0 is not one). A step is any touchdown; the stride period at a touchdown is the time
// since the same foot's previous touchdown.
//   distance_m          x(t_end) - x(0) of the trunk centre
//   lateral_drift_m     |y(t_end) - y(0)|
//   speed_mps           forward speed over the second half of the walk
//   stride_period_s     median stride period over the second half
//   flight_fraction     fraction of samples with neither foot above the contact force
//   double_support_fraction   ... with both feet above it
//   entrainment_step    first step after which every stride period stays within
//                       `stride_tolerance` of the final one (-1: never)
//   cost_of_transport   sum over joints of the integral of |tau * dq/dt|, over m g distance
//   swing_fraction      per foot, the fraction of samples it carries no more than the contact
//                       force (a shuffling foot that never leaves the ground has ~0)
//   slip_distance_m     integral over time of the feet's slip speed, each weighted by the
//                       fraction of the body weight it carries (a scuff of the swing foot
//                       counts little, the stance foot sliding counts fully)

#include <array>
#include <string>
#include <vector>

#include "gait/footfall.hpp"
#include "io/csv_table.hpp"
#include "params/params.hpp"
#include "sim/gait_sample.hpp"

namespace cpgwalk {

struct Touchdown {
  double t;              // [s]
  int side;              // 0 left, 1 right
  double stride_period;  // since the same foot's previous touchdown [s]; 0 for the first
};

struct GaitSummary {
  double distance_m = 0, lateral_drift_m = 0, speed_mps = 0, stride_period_s = 0;
  double flight_fraction = 0, double_support_fraction = 0;
  int steps = 0;
  int entrainment_step = -1;
  double max_abs_roll_rad = 0, max_abs_pitch_rad = 0;
  double mechanical_work_j = 0, cost_of_transport = 0;
  std::array<double, 2> swing_fraction{};        // fraction of samples each foot is unloaded
  double slip_distance_m = 0;                    // weight-weighted sliding of the feet [m]
  double half_distance_m = 0, half_drift_m = 0;  // second half: forward, |lateral| travel [m]
  std::vector<Touchdown> touchdowns;
  std::array<FootGait, 2> feet;  // stances and swings of each foot (footfall.hpp)
  FootfallSummary footfall;      // over the second half
};

class DataTable;

// the gait samples of a walk log written by `cpgwalk walk` (its rows, not every sample)
std::vector<GaitSample> calcGaitSamplesFromLog(const DataTable& log);

// The walk's gait record (`cpgwalk walk --samples`, data/walk-samples.csv): every GaitSample
// of the walk (every 0.5 ms sample, not the log's 5 ms rows) as one row, its columns named as
// the walk log names the same quantities (robot/walk_log.hpp) plus "power_w", each number
// written so that it reads back as the same double. The claims measure the gait on it: the
// gait numbers of the claims and of the walk's summary are then one measure.
const std::vector<std::string>& getGaitSampleColumns();
CsvTable calcGaitSampleTable(const std::vector<GaitSample>& samples);
// the samples of such a table; throws OutputError naming a missing column
std::vector<GaitSample> readGaitSampleTable(const DataTable& table);

// what the gait measures depend on, in SI units
struct GaitOptions {
  FootfallOptions footfall;  // contact threshold, bounce, scuff and hop times (footfall.hpp)
  double total_mass;         // robot mass, for the cost of transport [kg]
  double gravity;            // [m/s^2]
  double stride_tolerance;   // entrained: stride periods within this fraction [-]
};

// the options of a walk with parameters p (analysis.*, the body's mass, sim.gravity): the one
// way to make them
GaitOptions calcGaitOptions(const Params& p);

GaitSummary calcGaitSummary(const std::vector<GaitSample>& samples, const GaitOptions& o);

}  // namespace cpgwalk
