#pragma once
// Falls: is the robot still standing on its feet? A pure function of one sampled pose.
//
// A fall is any of (thresholds in [sim], all chosen):
//   trunk low       trunk centre below fall_height x its start height
//   trunk tilted    |trunk pitch| or |trunk roll| above fall_tilt_deg
//   trunk below hip the trunk centre below either hip joint (the body is upside down)
//   knee down       a knee joint below the ground
//   legs splayed    |hip roll| above fall_hip_roll_deg (the legs no longer carry the trunk)
//   joint overrun   |hip pitch| above fall_hip_pitch_deg, a knee bent backwards beyond
//                   fall_knee_back_deg, or |ankle pitch| or |ankle roll| above fall_ankle_deg
// It sees a robot that is going down before its state runs away (a divergence).

#include <array>
#include <string>

#include "params/params.hpp"

namespace cpgwalk {

// what the detector reads at one sample
struct FallPose {
  double trunk_z = 0.0;            // trunk centre height [m]
  double trunk_z0 = 0.0;           // its height when standing at t = 0 [m]
  double pitch = 0.0, roll = 0.0;  // trunk [rad]
  std::array<double, 10> q{};      // joint angles, order of Joint [rad]
  std::array<double, 2> hip_z{};   // height of the left, right hip joint [m]
  std::array<double, 2> knee_z{};  // height of the left, right knee joint [m]
};

// why the robot is down ("" while it stands)
std::string calcFallReason(const FallPose& pose, const SimParams& sim);

}  // namespace cpgwalk
