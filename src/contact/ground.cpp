#include "contact/ground.hpp"

#include <algorithm>
#include <cmath>

namespace cpgwalk {

PointContact calcGroundContact(const GroundParams& g, const SimTK::Vec3& position,
                               const SimTK::Vec3& velocity, const SimTK::Vec3* anchor) {
  PointContact c;
  c.penetration = -position[2];
  if (c.penetration <= 0.0) return c;
  const double fn = std::max(0.0, g.stiffness * c.penetration - g.damping * velocity[2]);
  const double vx = velocity[0], vy = velocity[1];
  if (g.friction == FrictionModel::kSpring) {
    const SimTK::Vec3 a = anchor ? *anchor : position;
    double fx = -g.tangential_stiffness * (position[0] - a[0]) - g.tangential_damping * vx;
    double fy = -g.tangential_stiffness * (position[1] - a[1]) - g.tangential_damping * vy;
    const double ft = std::hypot(fx, fy), cap = g.mu * fn;
    if (ft > cap) {  // sliding: Coulomb's limit
      fx *= cap / ft;
      fy *= cap / ft;
    }
    c.force = SimTK::Vec3(fx, fy, fn);
    return c;
  }
  const double speed = std::sqrt(vx * vx + vy * vy);
  const double scale = g.mu * fn / std::max(speed, g.slip_velocity);
  c.force = SimTK::Vec3(-scale * vx, -scale * vy, fn);
  return c;
}

SimTK::Vec3 calcAnchorUpdate(const GroundParams& g, const SimTK::Vec3& position,
                             const SimTK::Vec3& anchor, double normal_force) {
  const double sx = position[0] - anchor[0], sy = position[1] - anchor[1];
  const double stretch = std::hypot(sx, sy), cap = g.mu * std::max(0.0, normal_force);
  if (g.tangential_stiffness * stretch <= cap) return anchor;
  const double keep = cap / (g.tangential_stiffness * stretch);  // in [0, 1)
  return {position[0] - keep * sx, position[1] - keep * sy, 0.0};
}

SimTK::Vec3 calcGravityVector(const GroundParams& g, double gravity) {
  return gravity * SimTK::Vec3(-std::sin(g.slope), 0.0, -std::cos(g.slope));
}

}  // namespace cpgwalk
