#pragma once
// The controllers of Sec. III, as pure functions of one sample, and the Controller that runs
// them with the CPG in the loop of Sec. IV.
//
//   eqs. 8-9   theta_ref = s (y_e - y_f), s = torque.output_scale (1 as printed, A7) at the
//              hips and s torque.knee_scale_ratio at the knees (1: the same scale), then
//              clipped to the Sec. III-E limits (hip +-limits.hip, knee 0..limits.knee) when
//              limits.mode is reference or both
//   eq. 6      tau_h = kp_h (theta_ref_h - theta_h) + kd_h (0 - dtheta_h)
//   eq. 7      tau_k = kp_k (theta_ref_k - theta_k) + kd_k (0 - dtheta_k)   (knee terms: A2;
//              torque.knee_from_hip = true uses the hip's terms, as printed)
//   eq. 11     theta_ref_a = theta_k - theta_h: the ankle angle that keeps the sole parallel to
//              the trunk, in cpgwalk's signs (hip and knee flexion, ankle dorsiflexion > 0; A4)
//   eq. 10     support foot:  tau_a = kp1 (theta_ref_a - theta_a) + kd (0 - dtheta_a)
//                                    + kp2 (0 - theta_tr) + kd2 (0 - dtheta_tr)
//              swing foot: the first line only (the paper applies eq. 10 to the support leg;
//              the swing ankle's control is not given: chosen, A6). A support foot carries more
//              than ankle.contact_force; with ankle.support = single only the one loaded foot of
//              a single support phase is one (A18)
//              ankle.posture_axis = roll moves eq. 10 to the ankle roll joint (A4's other
//              reading) and gives the ankle pitch the lateral ankle PD instead
//   lateral    hip roll, ankle roll: PD to zero (Sec. III-A); at a support ankle optionally
//              plus kp_trunk_roll theta_roll + kd_trunk_roll dtheta_roll (A8, default off)
//   eqs. 4-5   the stretch-reflex feedback of the hip and knee angles into the CPG
//
// theta_tr is the trunk pitch (forward lean > 0), theta_roll the trunk roll (leaning right > 0).

#include <array>
#include <utility>

#include "cpg/network.hpp"
#include "params/params.hpp"
#include "robot/joints.hpp"

namespace cpgwalk {

// the pitch joint each CPG oscillator drives (eqs. 6-9), oscillators in the order lh lk rh rk
constexpr std::array<int, 4> kOscillatorJoints = {kLHipPitch, kLKnee, kRHipPitch, kRKnee};

// what the controllers read at one sample
struct RobotSample {
  std::array<double, kNumJoints> q{};                // joint angles, order of Joint [rad]
  std::array<double, kNumJoints> qd{};               // joint rates [rad/s]
  double trunk_pitch = 0.0, trunk_pitch_rate = 0.0;  // [rad], [rad/s]
  double trunk_roll = 0.0, trunk_roll_rate = 0.0;    // [rad], [rad/s]
  std::array<double, 2> fn{};    // normal ground force under the left, right foot [N]
  std::array<double, 2> slip{};  // force-weighted slip speed of each sole [m/s]
};

// the PD law of eqs. 6, 7 and the first line of eq. 10 [N m]
inline double calcPdTorque(double kp, double kd, double ref, double q, double qd) {
  return kp * (ref - q) + kd * (0.0 - qd);
}

// theta0 of eqs. 4-5: the standing posture's hip and knee pitch, order lh lk rh rk [rad]
std::array<double, 4> calcStandingAngles(const InitParams& init);

// eqs. 8-9 with the output scale and the Sec. III-E reference limits; order lh lk rh rk
std::array<double, 4> calcJointReferences(const TorqueParams& t, const LimitParams& lim,
                                          const std::array<double, 4>& theta_hat);

// eqs. 6-7 for the four CPG-driven joints, order lh lk rh rk: references, angles, rates; with
// torque.knee_from_hip the knees use the hip's terms (A2) [N m]
std::array<double, 4> calcCpgJointTorques(const TorqueParams& t, const std::array<double, 4>& ref,
                                          const std::array<double, 4>& q,
                                          const std::array<double, 4>& qd);

// eq. 11 in cpgwalk's sign convention [rad]
inline double calcAnkleReference(double hip, double knee) {
  return knee - hip;
}

// eq. 10 (support) or its PD part (swing) [N m]
double calcPostureTorque(const AnkleParams& a, double ref, double q, double qd, double pitch,
                         double pitch_rate, bool support);

// lateral PD at an ankle roll, with the optional trunk-roll term at a support foot [N m]
double calcAnkleRollTorque(const LateralParams& l, double q, double qd, double roll,
                           double roll_rate, bool support);

// The sample-update-apply controller: holds the CPG state (the data; the network is the model).
class Controller {
 public:
  struct Output {
    std::array<double, kNumJoints> tau{};  // joint torques to hold until the next sample [N m]
    std::array<double, 4> theta_hat{};     // y_e - y_f after the update, lh lk rh rk [-]
    std::array<double, 4> theta_ref{};     // reference angles of eqs. 6-7 [rad]
    std::array<double, 2> ankle_ref{};     // eq. 11 [rad]
    std::array<bool, 2> support{};         // which feet the posture controller treats as support
  };

  explicit Controller(const Params& p);

  // samples the robot, feeds the CPG (eqs. 4-5), advances it by Ts and computes the torques
  Output update(const RobotSample& s);

  const CpgNetwork::State& cpgState() const { return x_; }
  void setCpgState(const CpgNetwork::State& x) { x_ = x; }
  // switch the stretch reflex off (ablation) or on
  void setFeedbackEnabled(bool on) { feedback_on_ = on; }
  // another CPG's step in place of the network's (empty: the network of the parameters)
  void setCpgStep(CpgStep step) { step_ = std::move(step); }

 private:
  Params p_;
  CpgNetwork net_;
  CpgNetwork::State x_;
  std::array<double, 4> theta0_{};  // standing hip and knee angles of eqs. 4-5, lh lk rh rk
  int cpg_steps_ = 1;               // CPG steps per sample
  bool feedback_on_ = true;
  CpgStep step_;  // empty: net_.step
};

}  // namespace cpgwalk
