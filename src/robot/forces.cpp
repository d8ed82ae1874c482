#include "robot/forces.hpp"

#include "contact/ground.hpp"
#include "robot/model.hpp"

namespace cpgwalk {

RobotForces::RobotForces(const RobotModel& model) : model_(model) {}

namespace {

// calls f(corner in foot frame, contact, corner velocity) for every sole corner below the
// ground; the foot's pose and velocity are read once (each Simbody call costs a lookup).
// anchors: the spring friction's anchors of this foot's corners (nullptr entries: none yet)
template <class F>
void forEachContact(const RobotModel& m, const SimTK::State& s, int side,
                    const std::array<const SimTK::Vec3*, 4>& anchors, F&& f) {
  const auto& foot = m.foot(side);
  const SimTK::Transform& X = foot.getBodyTransform(s);
  const SimTK::SpatialVec& V = foot.getBodyVelocity(s);
  const auto& corners = m.soleCorners();
  for (size_t i = 0; i < corners.size(); ++i) {
    const SimTK::Vec3 r = X.R() * corners[i];
    const SimTK::Vec3 p = X.p() + r;
    if (p[2] >= 0.0) continue;
    const SimTK::Vec3 v = V[1] + V[0] % r;
    f(corners[i], calcGroundContact(m.params().ground, p, v, anchors[i]), v);
  }
}

}  // namespace

std::array<const SimTK::Vec3*, 4> RobotForces::anchorsOf(int side) const {
  std::array<const SimTK::Vec3*, 4> a{};
  for (int i = 0; i < 4; ++i) a[i] = anchored_[side][i] ? &anchors_[side][i] : nullptr;
  return a;
}

void RobotForces::updateAnchors(const SimTK::State& s) {
  const GroundParams& g = model_.params().ground;
  if (g.friction != FrictionModel::kSpring) return;
  for (int side : {kLeft, kRight}) {
    const SimTK::Transform& X = model_.foot(side).getBodyTransform(s);
    const SimTK::SpatialVec& V = model_.foot(side).getBodyVelocity(s);
    for (int i = 0; i < 4; ++i) {
      const SimTK::Vec3 r = X.R() * model_.soleCorners()[i];
      const SimTK::Vec3 p = X.p() + r;
      if (p[2] >= 0.0) {
        anchored_[side][i] = false;
        continue;
      }
      const PointContact pc = calcGroundContact(g, p, V[1] + V[0] % r,
                                                anchored_[side][i] ? &anchors_[side][i] : nullptr);
      anchors_[side][i] =
          calcAnchorUpdate(g, p, anchored_[side][i] ? anchors_[side][i] : p, pc.force[2]);
      anchored_[side][i] = true;
    }
  }
}

FootContact RobotForces::calcFootContact(const SimTK::State& s, int side) const {
  FootContact fc;
  double weighted = 0.0;
  forEachContact(model_, s, side, anchorsOf(side),
                 [&](const SimTK::Vec3&, const PointContact& pc, const SimTK::Vec3& v) {
                   fc.force += pc.force;
                   weighted += pc.force[2] * std::hypot(v[0], v[1]);
                 });
  fc.normal = fc.force[2];
  fc.slip_speed = fc.normal > 0 ? weighted / fc.normal : 0.0;
  return fc;
}

double RobotForces::calcStopTorque(const SimTK::State& s, int j) const {
  const JointInfo& ji = model_.joint(j);
  if (!model_.hasStops() || !std::isfinite(ji.upper)) return 0.0;
  const LimitParams& lim = model_.params().limits;
  const double q = model_.getJointAngle(s, j), qd = model_.getJointRate(s, j);
  if (q > ji.upper)
    return std::min(0.0, -lim.stop_stiffness * (q - ji.upper) - lim.stop_damping * qd);
  if (q < ji.lower)
    return std::max(0.0, -lim.stop_stiffness * (q - ji.lower) - lim.stop_damping * qd);
  return 0.0;
}

double RobotForces::calcGravityPotential(const SimTK::State& s) const {
  double pe = 0.0;
  for (auto mbx : model_.links()) {
    const auto& mb = model_.matter().getMobilizedBody(mbx);
    const auto& mp = mb.getBodyMassProperties(s);
    pe += mp.getMass() * model_.params().sim.gravity *
          mb.findStationLocationInGround(s, mp.getMassCenter())[2];
  }
  return pe;
}

void RobotForces::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                            SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const {
  const auto& matter = model_.matter();
  if (switches_.gravity) {
    const double g = model_.params().sim.gravity;
    for (auto mbx : model_.links()) {
      const auto& mp = matter.getMobilizedBody(mbx).getBodyMassProperties(s);
      matter.addInStationForce(s, mbx, mp.getMassCenter(), SimTK::Vec3(0, 0, -mp.getMass() * g),
                               body_forces);
    }
  }
  if (switches_.contact) {
    for (int side : {kLeft, kRight}) {
      const auto mbx = model_.foot(side).getMobilizedBodyIndex();
      forEachContact(model_, s, side, anchorsOf(side),
                     [&](const SimTK::Vec3& c, const PointContact& pc, const SimTK::Vec3&) {
                       matter.addInStationForce(s, mbx, c, pc.force, body_forces);
                     });
    }
  }
  for (int j = 0; j < kNumJoints; ++j) {
    double tau = switches_.actuation ? held_[j] : 0.0;
    if (switches_.stops) tau += calcStopTorque(s, j);
    if (tau == 0.0) continue;
    const JointInfo& ji = model_.joint(j);
    matter.getMobilizedBody(ji.body).applyOneMobilityForce(s, ji.q_index, tau, mobility_forces);
  }
}

SimTK::Real RobotForces::calcPotentialEnergy(const SimTK::State& s) const {
  return switches_.gravity ? calcGravityPotential(s) : 0.0;
}

}  // namespace cpgwalk
