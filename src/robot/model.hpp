#pragma once
// The seven-link biped of Table I and Sec. III-A as a Simbody multibody system.
//
// Frames: z up, x forward, y to the left. Links: trunk, and per leg thigh, shank, foot. The
// trunk floats (a Free mobilizer with Euler angles, so that q has no quaternion); per leg:
//   hip    Universal: roll about x, then pitch about -y     (pitch > 0: thigh forward, flexion)
//   knee   Pin about +y                                     (> 0: shank back, flexion)
//   ankle  Universal: pitch about -y, then roll about x     (pitch > 0: toe up, dorsiflexion)
// ten actuated joints in all (paper/ambiguities.md A5). With this convention the sole is
// parallel to the trunk when ankle pitch = knee - hip (eq. 11's reading, A4).
//
// Body frames: the trunk's at its centre of mass (hips at the bottom, hip_width apart); a
// thigh's and a shank's at the proximal joint, centre of mass half-way down, next joint at
// -length; a foot's at the ankle axis, sole ankle_height below it from heel_length behind to
// (length - heel_length) in front of the axis, centre of mass at the centre of that sole box.
// Inertias are Table I's, about each centre of mass, on the link's own axes (a foot's Izz is
// about the vertical, as printed). Contact points: the four corners of each sole.
//
// RobotModel holds the constant model (the System and the indices into it); the changing data
// is a SimTK::State made by makeInitialState(), which also holds the forces' run state (the
// switches, held torques and friction anchors of robot/forces.hpp) as discrete variables.

#include <SimTKsimbody.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "params/params.hpp"
#include "robot/joints.hpp"

namespace cpgwalk {

struct JointInfo {
  std::string name;
  SimTK::MobilizedBodyIndex body;  // the child body of the mobilizer
  int q_index;                     // which of that mobilizer's q (and u)
  SimTK::Vec3 axis_in_parent;      // rotation axis at q = 0, in the parent body frame
  std::string parent, child;
  double lower, upper;  // Sec. III-E limit [rad], +-inf when none
};

class RobotForces;  // the Force::Custom of robot/forces.hpp

// the elements of a State's q, u, udot, ... (contiguous slices of its y) without an indexed
// call per element
inline const double* getData(const SimTK::Vector& v) {
  return v.getContiguousScalarData();
}

class RobotModel {
 public:
  explicit RobotModel(const Params& p);
  ~RobotModel();
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  const Params& params() const { return p_; }
  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  const RobotForces& forces() const { return *forces_; }

  // the bodies' handles, looked up once (they are read at every sample)
  const SimTK::MobilizedBody& trunk() const { return *trunk_body_; }
  const SimTK::MobilizedBody& foot(int side) const { return *foot_body_[side]; }
  // the child body of joint j's mobilizer
  const SimTK::MobilizedBody& jointBody(int j) const { return *joint_body_[j]; }
  const std::vector<SimTK::MobilizedBodyIndex>& links() const { return links_; }
  const std::vector<std::string>& linkNames() const { return link_names_; }
  const JointInfo& joint(int j) const { return joints_[j]; }
  // the four sole corners of a foot, in its body frame [m]: heel and toe, each at y > 0 then
  // y < 0
  const std::array<SimTK::Vec3, 4>& soleCorners() const { return corners_; }
  // a corner's name: side, heel or toe, inner or outer edge ("l_toe_out")
  static std::string getCornerName(int side, int corner);

  // joint angle and rate [rad, rad/s], read by index from a state of makeInitialState()'s
  // layout (Euler angles at the trunk)
  double getJointAngle(const SimTK::State& s, int j) const {
    return getData(s.getQ())[q_index_[j]];
  }
  double getJointRate(const SimTK::State& s, int j) const { return getData(s.getU())[u_index_[j]]; }
  // where joint j sits in the State's q and u (and in a vector of mobility forces)
  SimTK::QIndex getJointQIndex(int j) const { return q_index_[j]; }
  SimTK::UIndex getJointUIndex(int j) const { return u_index_[j]; }
  void setJointAngle(SimTK::State& s, int j, double q) const;

  // qdot = N(q) u for a state of makeInitialState()'s layout: the numbers of Simbody's
  // SimbodyMatterSubsystem::multiplyByN, bit for bit, without its dispatch over the mobilizers
  // (a fifth of the project's time per sample with Debian's Simbody). N is the identity for the
  // Pin and Universal joints; the trunk's Free mobilizer in Euler-angle mode maps its angular
  // velocity with Rotation::multiplyByBodyXYZ_N_P from the sines and cosines of its q, which
  // Simbody computes the same way; q slots Simbody keeps unused get 0, as Simbody gives them (a
  // test compares the two). u, qdot: nu and nq numbers.
  void calcQDot(const SimTK::State& s, const double* u, double* qdot) const;

  // Upright standing state: joints at init.*, feet flat with the static penetration that the
  // weight and ground.stiffness predict, at rest. Realized to Stage::Acceleration.
  SimTK::State makeInitialState() const;
  // true when limits.mode puts mechanical stops at the hip and knee limits
  bool hasStops() const {
    return p_.limits.mode == LimitMode::kStop || p_.limits.mode == LimitMode::kBoth;
  }
  double standingTrunkHeight() const { return standing_height_; }  // trunk centre at t = 0 [m]

  // named points of the stick figure: trunk top and bottom, per leg hip, knee, ankle, heel,
  // toe (the last two on the sole's centre line)
  const std::vector<std::string>& skeletonNames() const { return skeleton_names_; }
  // their positions in the ground frame [m]; needs Stage::Position
  std::vector<SimTK::Vec3> calcSkeleton(const SimTK::State& s) const;
  void calcSkeleton(const SimTK::State& s, std::vector<SimTK::Vec3>& out) const;  // into out

  double calcTotalMass() const;
  // the model as JSON: bodies (mass, centre of mass, inertia), total mass, joints
  std::string calcInfoJson() const;

 private:
  std::pair<SimTK::State, double> buildInitialState() const;  // state, trunk height

  Params p_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem force_subsystem_;
  RobotForces* forces_ = nullptr;  // owned by force_subsystem_
  SimTK::MobilizedBodyIndex trunk_;
  std::array<SimTK::MobilizedBodyIndex, 2> foot_;
  std::vector<SimTK::MobilizedBodyIndex> links_;
  std::vector<std::string> link_names_;
  std::array<JointInfo, kNumJoints> joints_;
  std::array<SimTK::QIndex, kNumJoints> q_index_;
  std::array<SimTK::UIndex, kNumJoints> u_index_;
  int trunk_q0_ = 0, trunk_u0_ = 0;  // where the trunk's Free mobilizer sits in q and u
  const SimTK::MobilizedBody* trunk_body_ = nullptr;
  std::array<const SimTK::MobilizedBody*, 2> foot_body_{};
  std::array<const SimTK::MobilizedBody*, kNumJoints> joint_body_{};
  std::array<SimTK::Vec3, 4> corners_;
  std::vector<std::string> skeleton_names_;
  std::vector<std::pair<SimTK::MobilizedBodyIndex, SimTK::Vec3>> skeleton_;
  double standing_height_ = 0.0;
  SimTK::State initial_state_;  // buildInitialState()'s, realized to Stage::Acceleration
};

}  // namespace cpgwalk
