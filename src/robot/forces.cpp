#include "robot/forces.hpp"

#include <chrono>

#include "contact/ground.hpp"
#include "robot/model.hpp"

namespace cpgwalk {

RobotForces::RobotForces(const RobotModel& model, const SimTK::GeneralForceSubsystem& forces)
    : model_(model),
      subsystem_(forces),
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

void RobotForces::realizeTopology(SimTK::State& s) const {
  FrictionAnchors none;
  for (auto& foot : none.p) foot.fill(SimTK::Vec3(0));
  switches_ix_ = subsystem_.allocateDiscreteVariable(s, SimTK::Stage::Instance,
                                                     new SimTK::Value<ForceSwitches>());
  held_ix_ = subsystem_.allocateDiscreteVariable(s, SimTK::Stage::Dynamics,
                                                 new SimTK::Value<HeldTorques>(HeldTorques{}));
  anchors_ix_ = subsystem_.allocateDiscreteVariable(s, SimTK::Stage::Dynamics,
                                                    new SimTK::Value<FrictionAnchors>(none));
  trunk_force_ix_ = subsystem_.allocateDiscreteVariable(
      s, SimTK::Stage::Dynamics, new SimTK::Value<SimTK::Vec3>(SimTK::Vec3(0.0)));
}

namespace {

template <class T>
const T& getVar(const SimTK::Subsystem& sub, const SimTK::State& s,
                SimTK::DiscreteVariableIndex i) {
  return SimTK::Value<T>::downcast(sub.getDiscreteVariable(s, i)).get();
}

template <class T>
void setVar(const SimTK::Subsystem& sub, SimTK::State& s, SimTK::DiscreteVariableIndex i,
            const T& x) {
  SimTK::Value<T>::updDowncast(sub.updDiscreteVariable(s, i)).upd() = x;
}

}  // namespace

const ForceSwitches& RobotForces::getSwitches(const SimTK::State& s) const {
  return getVar<ForceSwitches>(subsystem_, s, switches_ix_);
}
void RobotForces::setSwitches(SimTK::State& s, const ForceSwitches& sw) const {
  setVar(subsystem_, s, switches_ix_, sw);
}
const HeldTorques& RobotForces::getHeldTorques(const SimTK::State& s) const {
  return getVar<HeldTorques>(subsystem_, s, held_ix_);
}
void RobotForces::setHeldTorques(SimTK::State& s, const HeldTorques& tau) const {
  setVar(subsystem_, s, held_ix_, tau);
}
const SimTK::Vec3& RobotForces::getTrunkForce(const SimTK::State& s) const {
  return getVar<SimTK::Vec3>(subsystem_, s, trunk_force_ix_);
}
void RobotForces::setTrunkForce(SimTK::State& s, const SimTK::Vec3& f) const {
  setVar(subsystem_, s, trunk_force_ix_, f);
}
const FrictionAnchors& RobotForces::getAnchors(const SimTK::State& s) const {
  return getVar<FrictionAnchors>(subsystem_, s, anchors_ix_);
}
void RobotForces::setAnchors(SimTK::State& s, const FrictionAnchors& a) const {
  setVar(subsystem_, s, anchors_ix_, a);
}

void RobotForces::copyRunState(const SimTK::State& from, SimTK::State& to) const {
  if (getSwitches(to) != getSwitches(from)) setSwitches(to, getSwitches(from));
  setHeldTorques(to, getHeldTorques(from));
  setTrunkForce(to, getTrunkForce(from));
  setAnchors(to, getAnchors(from));
}

std::array<const SimTK::Vec3*, 4> RobotForces::anchorsOf(const FrictionAnchors& a, int side) {
  std::array<const SimTK::Vec3*, 4> out{};
  for (int i = 0; i < 4; ++i) out[i] = a.on[side][i] ? &a.p[side][i] : nullptr;
  return out;
}

void RobotForces::updateAnchors(SimTK::State& s) const {
  if (ground_.friction != FrictionModel::kSpring) return;
  FrictionAnchors next = getAnchors(s);
  for (int side : {kLeft, kRight}) {
    const SimTK::Transform& X = feet_[side]->getBodyTransform(s);
    const SimTK::SpatialVec& V = feet_[side]->getBodyVelocity(s);
    for (int i = 0; i < 4; ++i) {
      const SimTK::Vec3 r = X.R() * model_.soleCorners()[i];
      const SimTK::Vec3 p = X.p() + r;
      if (p[2] >= 0.0) {  // lifted off: the next touchdown sets a new anchor
        next.on[side][i] = false;
        continue;
      }
      const SimTK::Vec3* a = next.on[side][i] ? &next.p[side][i] : nullptr;
      const PointContact pc = calcGroundContact(ground_, p, V[1] + V[0] % r, a);
      next.p[side][i] = calcAnchorUpdate(ground_, p, a ? *a : p, pc.force[2]);
      next.on[side][i] = true;
    }
  }
  setAnchors(s, next);
}

FootContact RobotForces::calcFootContact(const SimTK::State& s, int side) const {
  FootContact fc;
  double weighted = 0.0;
  forEachContact(*feet_[side], model_.soleCorners(), ground_, anchorsOf(getAnchors(s), side), s,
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
  const ForceSwitches& sw = getSwitches(s);
  if (sw.gravity)
    for (const LinkWeight& w : weights_)
      body_forces[w.body->getMobilizedBodyIndex()] +=
          SimTK::SpatialVec((w.body->getBodyRotation(s) * w.com) % w.weight, w.weight);
  if (sw.contact) {
    const FrictionAnchors& anchors = getAnchors(s);
    for (int side : {kLeft, kRight}) {
      SimTK::SpatialVec& foot_force = body_forces[foot_index_[side]];
      forEachContact(*feet_[side], model_.soleCorners(), ground_, anchorsOf(anchors, side), s,
                     [&](const SimTK::Vec3& r, const PointContact& pc, const SimTK::Vec3&) {
                       foot_force += SimTK::SpatialVec(r % pc.force, pc.force);
                     });
    }
  }
  if (const SimTK::Vec3& push = getTrunkForce(s); push != SimTK::Vec3(0.0)) {
    // a push, at the trunk's centre of mass
    const auto& trunk = model_.trunk();
    body_forces[trunk.getMobilizedBodyIndex()] +=
        SimTK::SpatialVec((trunk.getBodyRotation(s) * trunk_com_) % push, push);
  }
  const SimTK::Vector &q = s.getQ(), &u = s.getU();
  const HeldTorques& held = getHeldTorques(s);
  for (int j = 0; j < kNumJoints; ++j) {
    double tau = sw.actuation ? held[j] : 0.0;
    const SimTK::UIndex ux = model_.getJointUIndex(j);
    if (sw.stops) tau += calcStopTorque(j, q[model_.getJointQIndex(j)], u[ux]);
    if (tau != 0.0) mobility_forces[ux] += tau;
  }
}

SimTK::Real RobotForces::calcPotentialEnergy(const SimTK::State& s) const {
  return getSwitches(s).gravity ? calcGravityPotential(s) : 0.0;
}

}  // namespace cpgwalk
