#include "robot/forces.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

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
    weights_.push_back({&mb, mbx, mp.getMassCenter(), mp.getMass() * g});
  }
  trunk_com_ = model.trunk().getBody().getDefaultRigidBodyMassProperties().getMassCenter();
}

namespace {

// calls f(r, contact, corner velocity) for every sole corner of a foot below the ground, r being
// the corner's offset from the foot origin in the ground frame. anchors: the spring friction's
// anchor of each corner (nullptr: none yet, A12)
template <class F>
void forEachContact(const FootKinematics& k, const GroundParams& ground,
                    const std::array<const SimTK::Vec3*, 4>& anchors, F&& f) {
  for (size_t i = 0; i < k.p.size(); ++i)
    if (k.p[i][2] < 0.0) f(k.r[i], calcGroundContact(ground, k.p[i], k.v[i], anchors[i]), k.v[i]);
}

// the elements of a force vector Simbody passes to calcForce (it owns them: contiguous)
template <class T>
T* updElements(SimTK::Vector_<T>& v) {
  if (!v.hasContiguousData()) throw std::logic_error("RobotForces: a non-contiguous force vector");
  return reinterpret_cast<T*>(v.updContiguousScalarData());
}

}  // namespace

void RobotForces::realizeTopology(SimTK::State& s) const {
  Held none;
  for (auto& foot : none.anchors.p) foot.fill(SimTK::Vec3(0));
  switches_ix_ = subsystem_.allocateDiscreteVariable(s, SimTK::Stage::Instance,
                                                     new SimTK::Value<ForceSwitches>());
  held_ix_ =
      subsystem_.allocateDiscreteVariable(s, SimTK::Stage::Dynamics, new SimTK::Value<Held>(none));
  feet_ix_ = subsystem_.allocateLazyCacheEntry(s, SimTK::Stage::Velocity,
                                               new SimTK::Value<FeetKinematics>());
}

// the variables are this force's, allocated in realizeTopology: their types are known (a
// static_cast: Value<T>::downcast is a dynamic_cast in a Simbody built without NDEBUG)
const ForceSwitches& RobotForces::getSwitches(const SimTK::State& s) const {
  return static_cast<const SimTK::Value<ForceSwitches>&>(
             subsystem_.getDiscreteVariable(s, switches_ix_))
      .get();
}
void RobotForces::setSwitches(SimTK::State& s, const ForceSwitches& sw) const {
  static_cast<SimTK::Value<ForceSwitches>&>(subsystem_.updDiscreteVariable(s, switches_ix_)).upd() =
      sw;
}
const RobotForces::Held& RobotForces::getHeld(const SimTK::State& s) const {
  return static_cast<const SimTK::Value<Held>&>(subsystem_.getDiscreteVariable(s, held_ix_)).get();
}
RobotForces::Held& RobotForces::updHeld(SimTK::State& s) const {
  return static_cast<SimTK::Value<Held>&>(subsystem_.updDiscreteVariable(s, held_ix_)).upd();
}

const HeldTorques& RobotForces::getHeldTorques(const SimTK::State& s) const {
  return getHeld(s).tau;
}
void RobotForces::setHeldTorques(SimTK::State& s, const HeldTorques& tau) const {
  updHeld(s).tau = tau;
}
void RobotForces::setTrunkForce(SimTK::State& s, const SimTK::Vec3& f) const {
  updHeld(s).push = f;
}
const FrictionAnchors& RobotForces::getAnchors(const SimTK::State& s) const {
  return getHeld(s).anchors;
}
void RobotForces::setAnchors(SimTK::State& s, const FrictionAnchors& a) const {
  updHeld(s).anchors = a;
}
void RobotForces::setForceTimer(SimTK::State& s, ForceTimer* timer) const {
  updHeld(s).timer = timer;
}

void RobotForces::copyRunState(const SimTK::State& from, SimTK::State& to) const {
  if (getSwitches(to) != getSwitches(from)) setSwitches(to, getSwitches(from));
  updHeld(to) = getHeld(from);
}

std::array<const SimTK::Vec3*, 4> RobotForces::anchorsOf(const FrictionAnchors& a, int side) {
  std::array<const SimTK::Vec3*, 4> out{};
  for (int i = 0; i < 4; ++i) out[i] = a.on[side][i] ? &a.p[side][i] : nullptr;
  return out;
}

double FootKinematics::calcSoleHeight() const {
  double z = SimTK::Infinity;
  for (const SimTK::Vec3& c : p) z = std::min(z, c[2]);
  return z;
}

const FeetKinematics& RobotForces::getFeetKinematics(const SimTK::State& s) const {
  if (subsystem_.isCacheValueRealized(s, feet_ix_))
    return static_cast<const SimTK::Value<FeetKinematics>&>(subsystem_.getCacheEntry(s, feet_ix_))
        .get();
  FeetKinematics& feet =
      static_cast<SimTK::Value<FeetKinematics>&>(subsystem_.updCacheEntry(s, feet_ix_)).upd();
  for (int side : {kLeft, kRight}) {
    FootKinematics& k = feet[side];
    k.X = feet_[side]->getBodyTransform(s);
    k.V = feet_[side]->getBodyVelocity(s);
    for (size_t i = 0; i < k.r.size(); ++i) {
      k.r[i] = k.X.R() * model_.soleCorners()[i];
      k.p[i] = k.X.p() + k.r[i];  // the same sums as X * corner
      k.v[i] = k.V[1] + k.V[0] % k.r[i];
    }
  }
  subsystem_.markCacheValueRealized(s, feet_ix_);
  return feet;
}

void RobotForces::updateAnchors(SimTK::State& s) const {
  if (ground_.friction != FrictionModel::kSpring) return;
  // the feet's kinematics before the update invalidates Stage::Dynamics (they stay valid)
  const FeetKinematics& feet = getFeetKinematics(s);
  // each corner's update reads only its own anchor: in place
  FrictionAnchors& next = updHeld(s).anchors;
  for (int side : {kLeft, kRight}) {
    const FootKinematics& k = feet[side];
    for (int i = 0; i < 4; ++i) {
      const SimTK::Vec3& p = k.p[i];
      if (p[2] >= 0.0) {  // lifted off: the next touchdown sets a new anchor
        next.on[side][i] = false;
        continue;
      }
      const SimTK::Vec3* a = next.on[side][i] ? &next.p[side][i] : nullptr;
      const PointContact pc = calcGroundContact(ground_, p, k.v[i], a);
      next.p[side][i] = calcAnchorUpdate(ground_, p, a ? *a : p, pc.force[2]);
      next.on[side][i] = true;
    }
  }
}

FootContact RobotForces::calcFootContact(const SimTK::State& s, int side) const {
  return calcFootContact(getFeetKinematics(s)[side], getAnchors(s), side);
}

FootContact RobotForces::calcFootContact(const FootKinematics& k, const FrictionAnchors& a,
                                         int side) const {
  FootContact fc;
  double weighted = 0.0;
  forEachContact(k, ground_, anchorsOf(a, side),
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
  const Held& held = getHeld(s);
  if (!held.timer) return addForces(s, held, body_forces, mobility_forces);
  const auto t0 = std::chrono::steady_clock::now();
  addForces(s, held, body_forces, mobility_forces);
  held.timer->seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void RobotForces::addForces(const SimTK::State& s, const Held& held,
                            SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                            SimTK::Vector& mobility_forces) const {
  // a force f at a point r from a body's origin (ground frame) adds (r x f, f) to the body
  // (what SimbodyMatterSubsystem::addInStationForce does)
  SimTK::SpatialVec* F = updElements(body_forces);
  const ForceSwitches& sw = getSwitches(s);
  if (sw.gravity)
    for (const LinkWeight& w : weights_)
      F[w.index] += SimTK::SpatialVec((w.body->getBodyRotation(s) * w.com) % w.weight, w.weight);
  if (sw.contact) {
    const FeetKinematics& feet = getFeetKinematics(s);
    for (int side : {kLeft, kRight}) {
      SimTK::SpatialVec& foot_force = F[foot_index_[side]];
      forEachContact(feet[side], ground_, anchorsOf(held.anchors, side),
                     [&](const SimTK::Vec3& r, const PointContact& pc, const SimTK::Vec3&) {
                       foot_force += SimTK::SpatialVec(r % pc.force, pc.force);
                     });
    }
  }
  if (held.push != SimTK::Vec3(0.0)) {
    // a push, at the trunk's centre of mass
    const auto& trunk = model_.trunk();
    F[trunk.getMobilizedBodyIndex()] +=
        SimTK::SpatialVec((trunk.getBodyRotation(s) * trunk_com_) % held.push, held.push);
  }
  const double *q = getData(s.getQ()), *u = getData(s.getU());
  double* tau_out = updElements(mobility_forces);
  for (int j = 0; j < kNumJoints; ++j) {
    double tau = sw.actuation ? held.tau[j] : 0.0;
    const SimTK::UIndex ux = model_.getJointUIndex(j);
    if (sw.stops) tau += calcStopTorque(j, q[model_.getJointQIndex(j)], u[ux]);
    if (tau != 0.0) tau_out[ux] += tau;
  }
}

SimTK::Real RobotForces::calcPotentialEnergy(const SimTK::State& s) const {
  return getSwitches(s).gravity ? calcGravityPotential(s) : 0.0;
}

}  // namespace cpgwalk
