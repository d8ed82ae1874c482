#pragma once
// Footfalls: each foot's stances and swings, measured so that nothing hides a hop or a slide
// (the planted-walk criteria).
//
// Input: every sample of a walk (GaitSample), per foot its normal force f_n, its slip speed
// (the tangential speed of its loaded sole corners, weighted by their normal force), the
// height of its lowest sole corner and its ankle position.
//   loaded contact   a maximal run of samples with f_n > contact_force
//   stance           loaded contacts joined across airborne gaps shorter than min_swing (a
//                    bounce is not a swing); every gap it contains is counted, and those longer
//                    than max_gap are reported as in-stance hops
//   scuff            a stance shorter than min_stance: a touch of the swing foot, not a step
//   swing            the time between two stances that are not scuffs; its clearance is the
//                    highest the lowest sole corner gets during it (a foot that drags has ~0)
//   slide            the integral of the slip speed (the force-weighted speed of the loaded
//                    sole corners, 0 for an unloaded foot) from the stance's first loaded sample
//                    to its last: how far the loaded contact points travel [m]; taken from the
//                    running integral GaitSample::slide, so a log's rows give the loop's value
//   touchdown        the start of a stance that is not a scuff (the stance the feet start in
//                    at t = 0 is not one)
// Limits: the first and last stance of a foot are cut by the run's ends; swings and stances
// that are cut are not counted. Slide is exact for a sole that slides as a whole and counts
// rolling about a loaded corner as no slide.

#include <array>
#include <vector>

namespace cpgwalk {

struct GaitSample;

// thresholds of the footfall analysis (data/params/paper.toml [analysis])
struct FootfallOptions {
  double contact_force = 1.0;  // a foot is loaded above this normal force [N]
  double min_swing = 0.08;     // shorter airborne gaps are bounces inside a stance [s]
  double min_stance = 0.05;    // shorter stances are scuffs [s]
  double max_gap = 0.010;      // gaps inside a stance longer than this are hops [s]
};

struct Stance {
  double t_on = 0, t_off = 0;  // first and last loaded sample [s]
  int contacts = 0;            // loaded contacts it is made of (1: planted)
  int hops = 0;                // airborne gaps longer than max_gap inside it
  double longest_gap = 0;      // [s]
  double slide = 0;            // distance the loaded contact points travelled [m]
  double peak_slip_speed = 0;  // [m/s]
  double x_on = 0, y_on = 0;   // ankle position at touchdown [m]
  bool scuff = false;          // shorter than min_stance
  bool cut = false;            // begins at the run's start or ends at its end
};

struct Swing {
  double t_off = 0, t_on = 0;  // lift-off and the next touchdown [s]
  double clearance = 0;        // highest height of the lowest sole corner [m]
  int scuffs = 0;              // touches of the ground during it
};

struct FootGait {
  std::vector<Stance> stances;  // in time order, scuffs included
  std::vector<Swing> swings;
};

// the footfalls of one foot (side 0 left, 1 right)
FootGait calcFootGait(const std::vector<GaitSample>& samples, int side, const FootfallOptions& o);

// Footfall measures over the samples from t_from on, both feet (stances and swings that start
// there); NaN where there is nothing to measure.
struct FootfallSummary {
  int stances = 0;              // not scuffs, not cut
  int scuffs = 0;               // scuffs of the swing feet
  int max_contacts = 0;         // most loaded contacts in one stance
  double mean_contacts = 0;     // loaded contacts per stance
  int hops = 0;                 // in-stance airborne gaps longer than max_gap, all stances
  double longest_gap = 0;       // longest airborne gap inside a stance [s]
  double stance_time = 0;       // mean [s]
  double swing_time = 0;        // mean [s]
  double duty_factor = 0;       // stance time / (stance + swing time)
  double stride_length = 0;     // median distance between a foot's touchdowns [m]
  double step_length = 0;       // median distance between consecutive touchdowns of the feet [m]
  double slide_median = 0;      // per stance [m]
  double slide_p90 = 0;         // 90th percentile per stance [m]
  double slide_max = 0;         // [m]
  double peak_slip_speed = 0;   // over the stances [m/s]
  double clearance_min = 0;     // over the swings [m]
  double clearance_p10 = 0;     // 10th percentile [m]
  double clearance_median = 0;  // [m]
};

FootfallSummary calcFootfallSummary(const std::array<FootGait, 2>& feet, double t_from);

}  // namespace cpgwalk
