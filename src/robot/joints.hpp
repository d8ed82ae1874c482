#pragma once
// The ten actuated joints and the two sides of the robot, without Simbody: for the
// controllers, the log schema and the readers of the log.

#include <array>

namespace cpgwalk {

// the ten actuated joints, in log-column order
enum Joint : int {
  kLHipPitch,
  kLHipRoll,
  kLKnee,
  kLAnklePitch,
  kLAnkleRoll,
  kRHipPitch,
  kRHipRoll,
  kRKnee,
  kRAnklePitch,
  kRAnkleRoll,
  kNumJoints
};
inline constexpr std::array<const char*, kNumJoints> kJointNames = {
    "l_hip_pitch", "l_hip_roll", "l_knee", "l_ankle_pitch", "l_ankle_roll",
    "r_hip_pitch", "r_hip_roll", "r_knee", "r_ankle_pitch", "r_ankle_roll"};

enum Side : int { kLeft = 0, kRight = 1 };

// the joints of one leg, as offsets from its hip pitch
enum LegJoint : int { kHipPitch = 0, kHipRoll = 1, kKnee = 2, kAnklePitch = 3, kAnkleRoll = 4 };

// first joint of a side's five (hip pitch); add 1..4 for hip roll, knee, ankle pitch, roll
inline constexpr int legJoint(int side, int offset) {
  return 5 * side + offset;
}

}  // namespace cpgwalk
