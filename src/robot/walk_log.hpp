#pragma once
// The walk log (data/walk.csv): the name of every column, spelled once. The writer
// (walkLogSchema in sim/walker.cpp) builds the header and fills each row from these names;
// every reader (gait, report, experiments) asks for a column by the same function, so a
// renamed or added column is one change.

#include <map>
#include <string>
#include <vector>

#include "params/params.hpp"
#include "robot/joints.hpp"

namespace cpgwalk::walklog {

// trunk centre position and orientation (Z-Y-X body angles)
enum TrunkCoord : int { kX, kY, kZ, kPitch, kRoll, kYaw, kNumTrunkCoords };

// one line per column name: a table
// clang-format off
inline std::string time() { return "t"; }
inline std::string trunk(TrunkCoord c) {
  static const char* const names[] = {"x", "y", "z", "pitch", "roll", "yaw"};
  return std::string("trunk_") + names[c];
}
// joint angle [rad], rate [rad/s] and held torque [N m]
inline std::string q(int joint) { return std::string("q_") + kJointNames[joint]; }
inline std::string qd(int joint) { return std::string("qd_") + kJointNames[joint]; }
inline std::string tau(int joint) { return std::string("tau_") + kJointNames[joint]; }
// NO output y_e - y_f and the reference angle of eqs. 6-7 of an oscillator [rad]
inline std::string thetaHat(int osc) { return std::string("theta_hat_") + kOscNames[osc]; }
inline std::string thetaRef(int osc) { return std::string("theta_ref_") + kOscNames[osc]; }
// per foot: eq. 11's reference [rad], normal force [N], slip speed [m/s], support flag [0/1]
inline std::string sideSuffix(int side) { return side == kLeft ? "_l" : "_r"; }
inline std::string ankleRef(int side) { return "ankle_ref" + sideSuffix(side); }
inline std::string fn(int side) { return "fn" + sideSuffix(side); }
inline std::string slip(int side) { return "slip" + sideSuffix(side); }
inline std::string support(int side) { return "support" + sideSuffix(side); }
// running integral of the slip speed since t = 0: the loaded sole's travel [m]
inline std::string slide(int side) { return "slide" + sideSuffix(side); }
// height of the foot's lowest sole corner above the ground [m]
inline std::string soleHeight(int side) { return "sole_z" + sideSuffix(side); }
// clang-format on
// the stick figure's points (RobotModel::skeletonNames), in drawing order per chain: the trunk's,
// then each leg's with the prefix "l_" or "r_"
inline const std::vector<std::string> kTrunkPoints = {"trunk_top", "trunk_bottom"};
inline const std::vector<std::string> kLegPoints = {"hip", "knee", "ankle", "heel", "toe"};
inline std::string legPoint(int side, const std::string& name) {
  return (side == kLeft ? "l_" : "r_") + name;
}

// a skeleton point (RobotModel::skeletonNames) [m]; axis 0, 1, 2 = x, y, z
inline std::string point(const std::string& name, int axis) {
  static const char* const axes[] = {"_x", "_y", "_z"};
  return "p_" + name + axes[axis];
}

// The unit of a walk log column ("-" for a flag or a dimensionless NO output), "" for a name
// that is not one: the units table beside the names above, built from the same functions (the
// log's sidecar lists it as its [units] table; `cpgwalk plot` labels its axes from it).
inline std::string unit(const std::string& column) {
  static const std::map<std::string, std::string> units = [] {
    std::map<std::string, std::string> u;
    u[time()] = "s";
    for (int c = 0; c < kNumTrunkCoords; ++c) u[trunk(TrunkCoord(c))] = c < kPitch ? "m" : "rad";
    for (int j = 0; j < kNumJoints; ++j) {
      u[q(j)] = "rad";
      u[qd(j)] = "rad/s";
      u[tau(j)] = "N m";
    }
    for (int o = 0; o < int(kOscNames.size()); ++o) {
      u[thetaHat(o)] = "-";
      u[thetaRef(o)] = "rad";
    }
    for (int side : {kLeft, kRight}) {
      u[ankleRef(side)] = "rad";
      u[fn(side)] = "N";
      u[slip(side)] = "m/s";
      u[support(side)] = "-";
      u[slide(side)] = "m";
      u[soleHeight(side)] = "m";
    }
    return u;
  }();
  if (const auto it = units.find(column); it != units.end()) return it->second;
  // a skeleton point: "p_<name>_x|y|z"
  const auto n = column.size();
  if (column.rfind("p_", 0) == 0 && n > 4 && column[n - 2] == '_' &&
      (column[n - 1] == 'x' || column[n - 1] == 'y' || column[n - 1] == 'z'))
    return "m";
  return "";
}

}  // namespace cpgwalk::walklog
