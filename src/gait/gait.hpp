#pragma once
// Gait measures computed from every sample of a walk.
//
// A foot is on the ground while its normal force is above ankle.contact_force. Its contact
// intervals are cleaned in two passes: intervals shorter than min_stance are dropped (a scuff
// of the swing foot is not a step), then gaps shorter than min_swing are closed (a bounce is
// not a swing). A touchdown is the start of a remaining interval; the stance the feet start in at
// t = 0 is not one. A step is any touchdown; the stride
// period at a touchdown is the time since the same foot's previous touchdown.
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
#include <vector>

#include "params/params.hpp"

namespace cpgwalk {

struct GaitSample {
  double t;                      // [s]
  double x, y, z;                // trunk centre [m]
  double pitch, roll;            // trunk [rad]
  std::array<double, 2> fn;      // normal force under left, right foot [N]
  double power;                  // sum over joints of |tau * qdot| [W]
  std::array<double, 2> slip{};  // force-weighted slip speed under each foot [m/s]
};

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
  std::array<double, 2> swing_fraction{};  // fraction of samples each foot is unloaded
  double slip_distance_m = 0;              // weight-weighted sliding of the feet [m]
  std::vector<Touchdown> touchdowns;
};

class DataTable;
// the gait samples of a walk log written by `cpgwalk walk` (its rows, not every sample)
std::vector<GaitSample> calcGaitSamplesFromLog(const DataTable& log);

// what the gait measures depend on, in SI units
struct GaitOptions {
  double contact_force;     // a foot is on the ground above this normal force [N]
  double total_mass;        // robot mass, for the cost of transport [kg]
  double gravity;           // [m/s^2]
  double min_swing;         // shorter lifts of a foot are bounces [s]
  double min_stance;        // shorter contacts are scuffs [s]
  double stride_tolerance;  // entrained: stride periods within this fraction [-]
};

// the options of a walk with parameters p (ankle.contact_force, the body's mass, sim.gravity,
// analysis.*): the one way to make them
GaitOptions calcGaitOptions(const Params& p);

GaitSummary calcGaitSummary(const std::vector<GaitSample>& samples, const GaitOptions& o);

}  // namespace cpgwalk

namespace cpgwalk {

// What "walks" means in cpgwalk (issue 3): the whole duration without a fall, forward speed of
// at least 0.1 m/s, both feet off the ground less than 1 % of the time (no hopping or running),
// lateral drift below 10 % of the distance, trunk roll small (below 10 deg).
// cpgwalk adds that each foot must swing: be off the ground at least 20 % of the time (a
// shuffle that never lifts its feet is not a walk). How far the loaded feet slide is measured
// (slip_distance_m) and reported, and the search prefers less of it, but it is no criterion:
// with the printed hip gains (kp_h = 300 N m/rad on a 2.8 kg robot) the chosen gait slides its
// stance foot after each touchdown (paper/ambiguities.md A11).
struct WalkCriteria {
  double min_speed_mps = 0.1;
  double max_flight_fraction = 0.01;
  double max_drift_ratio = 0.1;
  double max_roll_deg = 10.0;
  double min_swing_fraction = 0.2;
};

struct WalkVerdict {
  bool completed = false, fast_enough = false, no_flight = false, straight = false, upright = false,
       steps = false;
  bool walks() const {
    return completed && fast_enough && no_flight && straight && upright && steps;
  }
};

WalkVerdict calcWalkVerdict(const GaitSummary& g, bool completed, const WalkCriteria& c = {});

// Search objective, higher is better: t_end / duration (< 1) for a walk that fell;
// 1 + 1 / (1 + penalties) (in (1, 2)) for one that completed but misses a criterion, each
// criterion (the swing fraction included) adding its shortfall relative to its threshold and a
// trunk pitch beyond 15 deg a mild penalty; for a clean walk 2 + 0.5 (speed margin up to twice
// the threshold) + 0.25 (1 - max pitch / 30 deg) + 0.25 (1 - slip / distance), in [2, 3].
double calcWalkScore(const GaitSummary& g, bool completed, double t_end, double duration,
                     const WalkCriteria& c = {});

}  // namespace cpgwalk
