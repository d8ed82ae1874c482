#pragma once
// Every force on the robot, as one Simbody Force::Custom: gravity, the ground contact of
// contact/ground.hpp at the sole corners, the joint torques held over a sample (the
// controllers' output), and the mechanical joint stops of Sec. III-E.
//
// Joint stops (limits.mode = stop or both): a one-sided spring-damper
//   tau = -k_s (q - q_lim) - c_s qdot   while q is beyond q_lim (hip pitch +-limits.hip, knee
// 0 .. limits.knee), never pulling (the damper acts only while it pushes back).
// Each group can be switched off (tests run the passive robot without contact or actuation).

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
};

// sum of the contact forces under one foot
struct FootContact {
  SimTK::Vec3 force{0.0};        // total ground force on the foot [N]
  double normal = 0.0;           // its vertical part [N]
  int points = 0;                // sole corners below the ground
  double max_penetration = 0.0;  // [m]
  double slip_speed = 0.0;  // tangential speed of the corners, weighted by their normal force [m/s]
};

class RobotForces : public SimTK::Force::Custom::Implementation {
 public:
  explicit RobotForces(const RobotModel& model);

  void setSwitches(const ForceSwitches& s) { switches_ = s; }
  const ForceSwitches& switches() const { return switches_; }
  // joint torques applied until the next call [N m], order of Joint
  void setHeldTorques(const std::array<double, kNumJoints>& tau) { held_ = tau; }
  // a force on the trunk's centre of mass, ground frame, held until the next call [N] (pushes)
  void setTrunkForce(const SimTK::Vec3& f) { trunk_force_ = f; }
  // the spring friction's anchors after a sample (A12): set at touchdown, dragged while a point
  // slides, cleared when it lifts off; needs Stage::Velocity. No-op for regularised friction.
  void updateAnchors(const SimTK::State& s);
  void clearAnchors() { anchored_ = {}; }

  // ground force under a foot; needs Stage::Velocity
  FootContact calcFootContact(const SimTK::State& s, int side) const;
  // torque of the joint stops at joint j [N m]; needs Stage::Velocity
  double calcStopTorque(const SimTK::State& s, int j) const;
  // potential energy of gravity alone [J]; needs Stage::Position
  double calcGravityPotential(const SimTK::State& s) const;

  // times calcForce from now on (make bench)
  void setTiming(bool on) {
    timing_ = on;
    force_s_ = 0.0;
  }
  double getForceSeconds() const { return force_s_; }  // [s] spent in calcForce

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;

 private:
  // a link's weight at its centre of mass (constant: cached at construction)
  struct LinkWeight {
    const SimTK::MobilizedBody* body;
    SimTK::Vec3 com;     // in the body frame [m]
    SimTK::Vec3 weight;  // m g in the ground frame, tilted on a slope (ground.hpp) [N]
  };
  // the stop torque for angle q and rate qd at joint j [N m]
  double calcStopTorque(int j, double q, double qd) const;
  // calcForce's work: gravity, contact, held torques and stops
  void addForces(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector& mobility_forces) const;

  const RobotModel& model_;
  ForceSwitches switches_;
  std::array<double, kNumJoints> held_{};
  SimTK::Vec3 trunk_force_{0.0};
  SimTK::Vec3 trunk_com_{0.0};  // in the trunk frame [m]
  // constants and body handles read once (calcForce runs at every evaluation)
  GroundParams ground_;
  LimitParams limits_;
  bool has_stops_;
  std::array<const SimTK::MobilizedBody*, 2> feet_;
  std::array<SimTK::MobilizedBodyIndex, 2> foot_index_;
  std::vector<LinkWeight> weights_;
  bool timing_ = false;
  mutable double force_s_ = 0.0;
  // the spring friction's anchors (A12), per foot and sole corner [m]
  std::array<std::array<SimTK::Vec3, 4>, 2> anchors_{};
  std::array<std::array<bool, 4>, 2> anchored_{};
  std::array<const SimTK::Vec3*, 4> anchorsOf(int side) const;
};

}  // namespace cpgwalk
