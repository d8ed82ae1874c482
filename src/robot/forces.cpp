#include "robot/forces.hpp"

#include <chrono>

#include "contact/ground.hpp"
#include "robot/model.hpp"

namespace cpgwalk {

RobotForces::RobotForces(const RobotModel& model)
    : model_(model),
      ground_(model.params().ground),
      limits_(model.params().limits),
      has_stops_(model.hasStops()) {
  for (int side : {kLeft, kRight}) {
    feet_[side] = &model.foot(side);
    foot_index_[side] = model.foot(side).getMobilizedBodyIndex();
  }
  const SimTK::Vec3 g = calcGravityVector(ground_, model.params().sim.gravity);
  for (auto mbx : model.links()) {
    const auto& mb = model.matter().getMobilizedBody(mbx);
    const auto& mp = mb.getBody().getDefaultRigidBodyMassProperties();
    weights_.push_back({&mb, mp.getMassCenter(), mp.getMass() * g});
  }
  trunk_com_ = model.trunk().getBody().getDefaultRigidBodyMassProperties().getMassCenter();
}

namespace {

// calls f(r, contact, corner velocity) for every sole corner below the ground, r being the
// corner's offset from the foot origin in the ground frame; the foot's pose and velocity are
// read once. anchors: the spring friction's anchor of each corner (nullptr: none yet, A12)
template <class F>
void forEachContact(const SimTK::MobilizedBody& foot, const std::array<SimTK::Vec3, 4>& corners,
                    const GroundParams& ground, const std::array<const SimTK::Vec3*, 4>& anchors,
                    const SimTK::State& s, F&& f) {
  const SimTK::Transform& X = foot.getBodyTransform(s);
  const SimTK::SpatialVec& V = foot.getBodyVelocity(s);
  for (size_t i = 0; i < corners.size(); ++i) {
    const SimTK::Vec3 r = X.R() * corners[i];
    const SimTK::Vec3 p = X.p() + r;
    if (p[2] >= 0.0) continue;
    const SimTK::Vec3 v = V[1] + V[0] % r;
    f(r, calcGroundContact(ground, p, v, anchors[i]), v);
  }
}

}  // namespace

std::array<const SimTK::Vec3*, 4> RobotForces::anchorsOf(int side) const {
  std::array<const SimTK::Vec3*, 4> a{};
  for (int i = 0; i < 4; ++i) a[i] = anchored_[side][i] ? &anchors_[side][i] : nullptr;
  return a;
}

void RobotForces::updateAnchors(const SimTK::State& s) {
  if (ground_.friction != FrictionModel::kSpring) return;
  for (int side : {kLeft, kRight}) {
    const SimTK::Transform& X = feet_[side]->getBodyTransform(s);
    const SimTK::SpatialVec& V = feet_[side]->getBodyVelocity(s);
    for (int i = 0; i < 4; ++i) {
      const SimTK::Vec3 r = X.R() * model_.soleCorners()[i];
      const SimTK::Vec3 p = X.p() + r;
      if (p[2] >= 0.0) {  // lifted off: the next touchdown sets a new anchor
        anchored_[side][i] = false;
        continue;
      }
      const SimTK::Vec3* a = anchored_[side][i] ? &anchors_[side][i] : nullptr;
      const PointContact pc = calcGroundContact(ground_, p, V[1] + V[0] % r, a);
      anchors_[side][i] = calcAnchorUpdate(ground_, p, a ? *a : p, pc.force[2]);
      anchored_[side][i] = true;
    }
  }
}

FootContact RobotForces::calcFootContact(const SimTK::State& s, int side) const {
  FootContact fc;
  double weighted = 0.0;
  forEachContact(*feet_[side], model_.soleCorners(), ground_, anchorsOf(side), s,
                 [&](const SimTK::Vec3&, const PointContact& pc, const SimTK::Vec3& v) {
                   fc.force += pc.force;
                   weighted += pc.force[2] * std::hypot(v[0], v[1]);
                 });
  fc.normal = fc.force[2];
  fc.slip_speed = fc.normal > 0 ? weighted / fc.normal : 0.0;
  return fc;
}

double RobotForces::calcStopTorque(const SimTK::State& s, int j) const {
  return calcStopTorque(j, model_.getJointAngle(s, j), model_.getJointRate(s, j));
}

double RobotForces::calcStopTorque(int j, double q, double qd) const {
  const JointInfo& ji = model_.joint(j);
  if (!has_stops_ || !std::isfinite(ji.upper)) return 0.0;
  if (q > ji.upper)
    return std::min(0.0, -limits_.stop_stiffness * (q - ji.upper) - limits_.stop_damping * qd);
  if (q < ji.lower)
    return std::max(0.0, -limits_.stop_stiffness * (q - ji.lower) - limits_.stop_damping * qd);
  return 0.0;
}

double RobotForces::calcGravityPotential(const SimTK::State& s) const {
  // -m g . p, with g tilted on a slope
  const SimTK::Vec3 g = calcGravityVector(ground_, model_.params().sim.gravity);
  double pe = 0.0;
  for (auto mbx : model_.links()) {
    const auto& mb = model_.matter().getMobilizedBody(mbx);
    const auto& mp = mb.getBodyMassProperties(s);
    pe -= mp.getMass() * ~g * mb.findStationLocationInGround(s, mp.getMassCenter());
  }
  return pe;
}

void RobotForces::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                            SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const {
  if (!timing_) return addForces(s, body_forces, mobility_forces);
  const auto t0 = std::chrono::steady_clock::now();
  addForces(s, body_forces, mobility_forces);
  force_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void RobotForces::addForces(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                            SimTK::Vector& mobility_forces) const {
  // a force f at a point r from a body's origin (ground frame) adds (r x f, f) to the body
  // (what SimbodyMatterSubsystem::addInStationForce does)
  if (switches_.gravity)
    for (const LinkWeight& w : weights_)
      body_forces[w.body->getMobilizedBodyIndex()] +=
          SimTK::SpatialVec((w.body->getBodyRotation(s) * w.com) % w.weight, w.weight);
  if (switches_.contact)
    for (int side : {kLeft, kRight}) {
      SimTK::SpatialVec& foot_force = body_forces[foot_index_[side]];
      forEachContact(*feet_[side], model_.soleCorners(), ground_, anchorsOf(side), s,
                     [&](const SimTK::Vec3& r, const PointContact& pc, const SimTK::Vec3&) {
                       foot_force += SimTK::SpatialVec(r % pc.force, pc.force);
                     });
    }
  if (trunk_force_ != SimTK::Vec3(0.0)) {  // a push, at the trunk's centre of mass
    const auto& trunk = model_.trunk();
    body_forces[trunk.getMobilizedBodyIndex()] +=
        SimTK::SpatialVec((trunk.getBodyRotation(s) * trunk_com_) % trunk_force_, trunk_force_);
  }
  const SimTK::Vector &q = s.getQ(), &u = s.getU();
  for (int j = 0; j < kNumJoints; ++j) {
    double tau = switches_.actuation ? held_[j] : 0.0;
    const SimTK::UIndex ux = model_.getJointUIndex(j);
    if (switches_.stops) tau += calcStopTorque(j, q[model_.getJointQIndex(j)], u[ux]);
    if (tau != 0.0) mobility_forces[ux] += tau;
  }
}

SimTK::Real RobotForces::calcPotentialEnergy(const SimTK::State& s) const {
  return switches_.gravity ? calcGravityPotential(s) : 0.0;
}

}  // namespace cpgwalk
