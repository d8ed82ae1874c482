#pragma once
// One walk's run state and its step: the sample-update-apply loop of Sec. IV, one sample at a
// time.
//
// The run state is a SimTK::State (robot q and u; the held torques, the spring friction's
// anchors and the force switches as discrete variables of robot/forces.hpp) plus the CPG's
// neuron states in the Controller; the model stays constant (runs on one RobotModel may be
// interleaved; parallel jobs build a model each, Simbody's System not being safe for concurrent
// realizes). Per sample:
//   calcSample()     (1) reads the joints, the trunk pose and the foot forces; changes nothing
//   updateControl()  (2) feeds that sample to the CPG, advances it over Ts and holds the new
//                    torques (in the State); once per sample
//   advance()        (3) the robot integrated to the next sample under those torques, then the
//                    friction anchors updated
// sample() is (1) and (2) once per sample (a second call at the same sample returns the first's
// result), step() is sample() then advance(). calcStateVector() / setStateVector() read and write
// everything that carries over from one sample to the next, so a walk can be stopped, copied,
// perturbed and resumed (setStateVector(calcStateVector()) resumes bit-identically at the same
// sample index with the fixed-step integrators; rkmerson restarts its step-size control there).

#include <SimTKsimbody.h>

#include <string>
#include <vector>

#include "control/controllers.hpp"
#include "robot/forces.hpp"
#include "robot/model.hpp"
#include "sim/integrator.hpp"

namespace cpgwalk {

// trunk centre and orientation (Z-Y-X body angles: yaw, pitch, roll) [m, rad]
struct TrunkPose {
  SimTK::Vec3 p;
  double yaw, pitch, roll;
  // in the order of walklog::TrunkCoord
  double coord(int c) const;
};

// the trunk pose of a state realized to Stage::Position
TrunkPose calcTrunkPose(const RobotModel& m, const SimTK::State& s);

// what one sample saw and decided
struct WalkSample {
  double t = 0.0;                       // sample time [s], rounded to 1 ns
  bool diverged = false;                // a non-finite or runaway state: nothing below is computed
  TrunkPose pose{};                     // at the sample
  RobotSample robot;                    // what the controllers read
  Controller::Output out;               // what they decided (held until the next sample)
  std::array<double, 2> sole_z{};       // height of each foot's lowest sole corner [m]
  std::array<SimTK::Vec3, 2> foot_p{};  // each foot's origin (ankle), ground frame [m]
};

// the flags of a run that are not parameters
struct RunSwitches {
  ForceSwitches forces;  // for ablations and tests
  bool feedback = true;  // the stretch reflex of eqs. 4-5
  bool timing = false;   // time the Simbody stages and the force (make bench)
  CpgStep cpg_step;      // another CPG in place of the parameters' network (empty: theirs)
};

class WalkRun {
 public:
  // the robot standing (RobotModel::makeInitialState), the CPG at its initial state, sample 0
  WalkRun(const RobotModel& m, const RunSwitches& sw);

  const RobotModel& model() const { return m_; }
  const SimTK::State& state() const { return s_; }  // realized to Stage::Velocity at least
  const Controller& controller() const { return ctrl_; }
  const RobotIntegrator& integrator() const { return integ_; }
  long getSampleIndex() const { return k_; }
  double getTime() const;  // k Ts, rounded to 1 ns [s]

  WalkRun(const WalkRun&) = delete;  // the State names this run's force timer
  WalkRun& operator=(const WalkRun&) = delete;

  // (1): what the robot is at the current sample (out left empty); no change to the run
  WalkSample calcSample() const;
  // (2): the controllers fed with smp (calcSample's at this sample), the torques held; sets
  // smp.out. Throws std::logic_error when called twice at one sample.
  void updateControl(WalkSample& smp);
  // (1) and (2) at the current sample, once (a second call returns the same sample); the result
  // is valid until the next call
  const WalkSample& sample();
  // (3): to the next sample
  void advance();
  // sample() then, unless the state diverged, advance(); false when it diverged
  bool step();
  // why the robot is down at the last controlled sample ("" while it stands; sim/fall.hpp)
  std::string calcFallReason() const;

  // the run state: robot q, u; CPG u, v; held torques; anchors (x, y, z) and anchored flags
  // (1 or 0) per foot and corner. Names as in getStateNames().
  std::vector<double> calcStateVector() const;
  // sets it (of calcStateVector's size) at the current sample index
  void setStateVector(const std::vector<double>& x);
  // moves the run to sample k (the time only; the state is kept)
  void setSampleIndex(long k);
  // the components' names (q_*, u_* for the robot's mobilities, cpg_*, tau_*, anchor_*)
  std::vector<std::string> getStateNames() const;
  // a force on the trunk's centre of mass [N], ground frame, held from now until changed (pushes)
  void setTrunkForce(const SimTK::Vec3& f);
  // with RunSwitches::timing: the seconds spent in the robot's force so far [s]
  double getForceSeconds() const { return force_timer_.seconds; }

 private:
  void realizeForSample();

  const RobotModel& m_;
  const Params& p_;
  Controller ctrl_;
  RobotIntegrator integ_;
  SimTK::State s_;
  long k_ = 0;
  long controlled_k_ = -1;  // the sample whose control update is done
  WalkSample last_;
  ForceTimer force_timer_;
};

}  // namespace cpgwalk
