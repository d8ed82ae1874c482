#include "sim/fall.hpp"

#include <fmt/format.h>

#include <cmath>

#include "params/units.hpp"
#include "robot/model.hpp"

namespace cpgwalk {

namespace {
const char* sideName(int side) {
  return side == kLeft ? "left" : "right";
}
}  // namespace

std::string calcFallReason(const FallPose& p, const SimParams& sim) {
  if (p.trunk_z < sim.fall_height * p.trunk_z0)
    return fmt::format("trunk centre at {:.3f} m, below {:.0f} % of its start height", p.trunk_z,
                       100 * sim.fall_height);
  if (std::fabs(p.pitch) > sim.fall_tilt || std::fabs(p.roll) > sim.fall_tilt)
    return fmt::format("trunk tilted (pitch {:.1f} deg, roll {:.1f} deg)", p.pitch * kDegPerRad,
                       p.roll * kDegPerRad);
  for (int side : {kLeft, kRight}) {
    const char* sd = sideName(side);
    if (p.trunk_z < p.hip_z[side]) return fmt::format("trunk centre below the {} hip", sd);
    if (p.knee_z[side] < 0.0) return fmt::format("{} knee touched the ground", sd);
    const double hip_roll = p.q[legJoint(side, 1)], hip_pitch = p.q[legJoint(side, 0)];
    const double knee = p.q[legJoint(side, 2)];
    const double ankle_pitch = p.q[legJoint(side, 3)], ankle_roll = p.q[legJoint(side, 4)];
    if (std::fabs(hip_roll) > sim.fall_hip_roll)
      return fmt::format("legs splayed ({} hip roll {:.1f} deg)", sd, hip_roll * kDegPerRad);
    if (std::fabs(hip_pitch) > sim.fall_hip_pitch)
      return fmt::format("{} hip pitch {:.1f} deg, far past its range", sd, hip_pitch * kDegPerRad);
    if (knee < -sim.fall_knee_back)
      return fmt::format("{} knee bent backwards ({:.1f} deg)", sd, knee * kDegPerRad);
    if (std::fabs(ankle_pitch) > sim.fall_ankle || std::fabs(ankle_roll) > sim.fall_ankle)
      return fmt::format("{} ankle far past its range (pitch {:.1f} deg, roll {:.1f} deg)", sd,
                         ankle_pitch * kDegPerRad, ankle_roll * kDegPerRad);
  }
  return "";
}

}  // namespace cpgwalk
