#pragma once
// Advances the robot's state between two samples, the joint torques held (Sec. IV's loop).
//
// symplectic-euler  u += h udot(q, u); q += h qdot(q, u_new)      fixed h = Ts / substeps
// rk4               classical fourth-order Runge-Kutta on (q, u)   fixed h = Ts / substeps
// rkmerson          Simbody's RungeKuttaMersonIntegrator, error-controlled at sim.accuracy,
//                   stopped exactly at each sample (no interpolation)
// The first two call Simbody for the dynamics only (realize to Stage::Acceleration), which
// avoids the bookkeeping of Simbody's integrators; rkmerson is the reference they are tested
// against. The trunk's Free mobilizer uses Euler angles, so q needs no normalisation.

#include <SimTKsimbody.h>

#include <memory>

#include "robot/model.hpp"

namespace cpgwalk {

// wall time spent realizing each Simbody stage (Stage::Time is counted with Position; the
// robot's own Force::Custom runs inside Dynamics) [s]
struct StageSeconds {
  double position = 0.0, velocity = 0.0, dynamics = 0.0, acceleration = 0.0;
  double total() const { return position + velocity + dynamics + acceleration; }
};

class RobotIntegrator {
 public:
  // rkmerson's internal steps within one sample before the run ends with an error (at the
  // default accuracy it takes 1-3; an accuracy that cannot be met would never finish)
  static constexpr int kMaxInternalSteps = 100000;

  RobotIntegrator(const RobotModel& model, const SimParams& sim);
  ~RobotIntegrator();

  // Starts from s (copied for rkmerson).
  void initialize(const SimTK::State& s);
  // Advances s to t_next with the forces as they are now; afterwards s is realized to
  // Stage::Velocity (enough to sample it). The held torques may change between calls.
  void advance(SimTK::State& s, double t_next);
  // times every realize stage by stage from now on (make bench; symplectic-euler and rk4 only)
  void setTiming(bool on) { timing_ = on; }
  const StageSeconds& getStageSeconds() const { return stage_s_; }

 private:
  // realizes s up to `stage`, timing each stage when asked to
  void realize(SimTK::State& s, SimTK::Stage stage);
  // rk4: y = (q0 + c dq, u0 + c du), one in-place update
  void setY(SimTK::State& s, double c, const SimTK::Vector& dq, const SimTK::Vector& du) const;

  const RobotModel& model_;
  SimParams sim_;
  std::unique_ptr<SimTK::RungeKuttaMersonIntegrator> merson_;
  SimTK::Vector q0_, u0_, dq_, du_, kq_, ku_;  // scratch for rk4
  SimTK::Vector u_new_, qdot_;                 // scratch for symplectic Euler
  bool timing_ = false;
  StageSeconds stage_s_;
};

}  // namespace cpgwalk
