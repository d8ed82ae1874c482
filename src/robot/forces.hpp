#pragma once
// Every force on the robot, as one Simbody Force::Custom: gravity, the ground contact of
// contact/ground.hpp at the sole corners, the joint torques held over a sample (the
// controllers' output), and the mechanical joint stops of Sec. III-E.
//
// Joint stops (limits.mode = stop or both): a one-sided spring-damper
//   tau = -k_s (q - q_lim) - c_s qdot   while q is beyond q_lim (hip pitch +-limits.hip, knee
// 0 .. limits.knee), never pulling (the damper acts only while it pushes back).
// Each group can be switched off (tests run the passive robot without contact or actuation).
//
// The force is part of the constant model; what changes during a run lives in the State, as
// discrete state variables this force allocates in realizeTopology (Simbody's way): the
// switches (invalidate Stage::Instance), and the held torques, the spring friction's anchors
// with their anchored flags and the push, together in one variable (it invalidates
// Stage::Dynamics; one look-up per force evaluation). A SimTK::State plus the CPG's
// state (control/controllers.hpp) is therefore the whole run state of a walk (sim/walk_run.hpp).
// The force holds no mutable member (the discrete variables' and the cache entry's indices
// aside, set once when the system's topology is realized at construction): runs on one RobotModel,
// each with its own State, may be interleaved (not run on two threads at once: Simbody 3.7's System
// is not safe for that). make bench's force timer is a ForceTimer of the run, named in its State.

#include <SimTKsimbody.h>

#include <array>
#include <vector>

#include "params/params.hpp"
#include "robot/joints.hpp"

namespace cpgwalk {

class RobotModel;

struct ForceSwitches {
  bool gravity = true;
  bool contact = true;
  bool actuation = true;
  bool stops = true;  // only if limits.mode asks for them
  bool operator==(const ForceSwitches& o) const {
    return gravity == o.gravity && contact == o.contact && actuation == o.actuation &&
           stops == o.stops;
  }
  bool operator!=(const ForceSwitches& o) const { return !(*this == o); }
};

// sum of the contact forces under one foot
struct FootContact {
  SimTK::Vec3 force{0.0};        // total ground force on the foot [N]
  double normal = 0.0;           // its vertical part [N]
  int points = 0;                // sole corners below the ground
  double max_penetration = 0.0;  // [m]
  double slip_speed = 0.0;  // tangential speed of the corners, weighted by their normal force [m/s]
};

// one foot's pose and velocity and its sole corners', ground frame: what its contact, its
// anchors' update and its sole height are computed from (RobotForces::getFeetKinematics)
struct FootKinematics {
  SimTK::Transform X;             // the foot's pose
  SimTK::SpatialVec V;            // its spatial velocity (angular, linear)
  std::array<SimTK::Vec3, 4> r;   // each corner's offset from the foot origin [m]
  std::array<SimTK::Vec3, 4> p;   // each corner's position [m]
  std::array<SimTK::Vec3, 4> v;   // each corner's velocity [m/s]
  double calcSoleHeight() const;  // the lowest corner's height [m]
};
using FeetKinematics = std::array<FootKinematics, 2>;  // left, right

// the seconds a run spends in the force's calcForce (make bench; owned by the run, e.g. WalkRun)
struct ForceTimer {
  double seconds = 0.0;  // [s]
};

// joint torques held over a sample [N m], order of Joint
using HeldTorques = std::array<double, kNumJoints>;

// the spring friction's anchors (A12), per foot and sole corner
struct FrictionAnchors {
  std::array<std::array<SimTK::Vec3, 4>, 2> p{};  // anchor in the ground frame [m]
  std::array<std::array<bool, 4>, 2> on{};        // the corner is anchored
};

class RobotForces : public SimTK::Force::Custom::Implementation {
 public:
  // forces: the subsystem this force is added to (it holds the discrete variables)
  RobotForces(const RobotModel& model, const SimTK::GeneralForceSubsystem& forces);

  // the run state in s (the State of a system built with this force)
  const ForceSwitches& getSwitches(const SimTK::State& s) const;
  void setSwitches(SimTK::State& s, const ForceSwitches& sw) const;
  // joint torques applied from now until the next call
  const HeldTorques& getHeldTorques(const SimTK::State& s) const;
  void setHeldTorques(SimTK::State& s, const HeldTorques& tau) const;
  const FrictionAnchors& getAnchors(const SimTK::State& s) const;
  void setAnchors(SimTK::State& s, const FrictionAnchors& a) const;
  // the anchors after a sample (A12): set at touchdown, dragged while a point slides, cleared
  // when it lifts off; needs Stage::Velocity. No-op for regularised friction.
  void updateAnchors(SimTK::State& s) const;
  // both feet's kinematics; needs Stage::Velocity. Kept in s as a lazy cache entry of
  // Stage::Velocity (computed at the first call after q or u changed: the anchors' update, the
  // sample and the force of one state share it)
  const FeetKinematics& getFeetKinematics(const SimTK::State& s) const;
  // copies switches, held torques and anchors from one State to another of the same system
  void copyRunState(const SimTK::State& from, SimTK::State& to) const;
  // a force on the trunk's centre of mass, ground frame, held like the torques [N] (pushes)
  void setTrunkForce(SimTK::State& s, const SimTK::Vec3& f) const;

  // ground force under a foot; needs Stage::Velocity
  FootContact calcFootContact(const SimTK::State& s, int side) const;
  // the same from the foot's kinematics and the anchors a
  FootContact calcFootContact(const FootKinematics& k, const FrictionAnchors& a, int side) const;
  // torque of the joint stops at joint j [N m]; needs Stage::Velocity
  double calcStopTorque(const SimTK::State& s, int j) const;
  // potential energy of gravity alone [J]; needs Stage::Position
  double calcGravityPotential(const SimTK::State& s) const;

  // times calcForce in s's run from now on into *timer (make bench; nullptr: no timing); the
  // timer must outlive every evaluation of s and of its copies
  void setForceTimer(SimTK::State& s, ForceTimer* timer) const;

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;
  void realizeTopology(SimTK::State& s) const override;

 private:
  // what is held over a sample: one discrete variable
  struct Held {
    HeldTorques tau{};
    FrictionAnchors anchors;
    SimTK::Vec3 push{0.0};        // [N]
    ForceTimer* timer = nullptr;  // make bench's, or none
  };
  const Held& getHeld(const SimTK::State& s) const;
  Held& updHeld(SimTK::State& s) const;  // invalidates Stage::Dynamics
  // a link's weight at its centre of mass (constant: cached at construction)
  struct LinkWeight {
    const SimTK::MobilizedBody* body;
    SimTK::MobilizedBodyIndex index;
    SimTK::Vec3 com;     // in the body frame [m]
    SimTK::Vec3 weight;  // m g in the ground frame, tilted on a slope (ground.hpp) [N]
  };
  // the stop torque for angle q and rate qd at joint j [N m]
  double calcStopTorque(int j, double q, double qd) const;
  // calcForce's work: gravity, contact, held torques and stops
  void addForces(const SimTK::State& s, const Held& held,
                 SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector& mobility_forces) const;
  // the anchors of one foot's corners (nullptr: none yet, A12)
  static std::array<const SimTK::Vec3*, 4> anchorsOf(const FrictionAnchors& a, int side);

  const RobotModel& model_;
  const SimTK::GeneralForceSubsystem& subsystem_;
  // the discrete variables and the feet's cache entry, allocated in realizeTopology
  mutable SimTK::DiscreteVariableIndex switches_ix_, held_ix_;
  mutable SimTK::CacheEntryIndex feet_ix_;
  SimTK::Vec3 trunk_com_{0.0};  // in the trunk frame [m]
  // constants and body handles read once (calcForce runs at every evaluation)
  GroundParams ground_;
  LimitParams limits_;
  bool has_stops_;
  std::array<const SimTK::MobilizedBody*, 2> feet_;
  std::array<SimTK::MobilizedBodyIndex, 2> foot_index_;
  std::vector<LinkWeight> weights_;
};

}  // namespace cpgwalk
