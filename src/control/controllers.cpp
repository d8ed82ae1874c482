#include "control/controllers.hpp"

#include <algorithm>
#include <cmath>

#include "robot/joints.hpp"

namespace cpgwalk {

std::array<double, 4> calcStandingAngles(const InitParams& init) {
  return {init.hip_pitch, init.knee, init.hip_pitch, init.knee};
}

std::array<double, 4> calcJointReferences(const TorqueParams& t, const LimitParams& lim,
                                          const std::array<double, 4>& theta_hat) {
  const bool clip = lim.mode == LimitMode::kReference || lim.mode == LimitMode::kBoth;
  std::array<double, 4> ref;
  for (int i = 0; i < 4; ++i) {
    const bool knee = i == kLeftKnee || i == kRightKnee;
    ref[i] = t.output_scale * (knee ? t.knee_scale_ratio : 1.0) * theta_hat[i];  // eqs. 8-9
    if (!clip) continue;
    if (i == kLeftHip || i == kRightHip)
      ref[i] = std::clamp(ref[i], -lim.hip, lim.hip);
    else
      ref[i] = std::clamp(ref[i], lim.knee_min, lim.knee);
  }
  return ref;
}

std::array<double, 4> calcCpgJointTorques(const TorqueParams& t, const std::array<double, 4>& ref,
                                          const std::array<double, 4>& q,
                                          const std::array<double, 4>& qd) {
  std::array<double, 4> tau;
  const double g = t.gain_scale;  // A13: 1 = the printed gains
  for (int i = 0; i < 4; ++i) {
    const bool hip = i == kLeftHip || i == kRightHip;
    if (hip)
      tau[i] = calcPdTorque(g * t.kp_h, g * t.kd_h, ref[i], q[i], qd[i]);  // eq. 6
    else if (!t.knee_from_hip)
      tau[i] = calcPdTorque(g * t.kp_k, g * t.kd_k, ref[i], q[i], qd[i]);  // eq. 7
    else  // eq. 7 as printed: the hip's reference, angle and rate (A2)
      tau[i] = calcPdTorque(g * t.kp_k, g * t.kd_k, ref[i - 1], q[i - 1], qd[i - 1]);
  }
  return tau;
}

double calcPostureTorque(const AnkleParams& a, double ref, double q, double qd, double pitch,
                         double pitch_rate, bool support) {
  double tau = calcPdTorque(a.kp1, a.kd, ref, q, qd);                      // eq. 10, first line
  if (support) tau += a.kp2 * (0.0 - pitch) + a.kd2 * (0.0 - pitch_rate);  // second line
  return tau;
}

double calcAnkleRollTorque(const LateralParams& l, double q, double qd, double roll,
                           double roll_rate, bool support) {
  double tau = calcPdTorque(l.kp_ankle, l.kd_ankle, 0.0, q, qd);
  // leaning right (roll > 0) is corrected by a positive ankle-roll torque of the support foot
  if (support) tau += l.kp_trunk_roll * roll + l.kd_trunk_roll * roll_rate;
  return tau;
}

Controller::Controller(const Params& p) : p_(p), net_(p.cpg), x_(net_.initialState()) {
  theta0_ = calcStandingAngles(p.init);
  cpg_steps_ = std::max(1, int(std::lround(p.sim.ts / p.sim.cpg_dt)));
}

Controller::Output Controller::update(const RobotSample& s) {
  // step 3 of Sec. IV: joint information fed back to the CPG (eqs. 4-5)
  std::array<double, 4> theta;
  for (int i = 0; i < 4; ++i) theta[i] = s.q[kOscillatorJoints[i]];
  const Feed feed = feedback_on_ ? calcStretchReflex(p_.feedback, theta, theta0_) : Feed{};
  // step 4: the CPG recalculated over one sample
  const double h = p_.sim.ts / cpg_steps_;
  if (step_)
    for (int k = 0; k < cpg_steps_; ++k) step_(x_, feed, h);
  else
    for (int k = 0; k < cpg_steps_; ++k) net_.step(x_, feed, h);

  Output out;
  out.theta_hat = CpgNetwork::calcThetaHat(x_);
  out.theta_ref = calcJointReferences(p_.torque, p_.limits, out.theta_hat);
  std::array<double, 4> rate;
  for (int i = 0; i < 4; ++i) rate[i] = s.qd[kOscillatorJoints[i]];
  const auto tau4 = calcCpgJointTorques(p_.torque, out.theta_ref, theta, rate);
  for (int i = 0; i < 4; ++i) out.tau[kOscillatorJoints[i]] = tau4[i];
  // the support feet of eq. 10's trunk terms (A18)
  std::array<bool, 2> loaded{};
  for (int side : {kLeft, kRight}) loaded[side] = s.fn[side] > p_.ankle.contact_force;
  for (int side : {kLeft, kRight}) {
    const int hp = legJoint(side, 0), hr = legJoint(side, 1), kn = legJoint(side, 2),
              ap = legJoint(side, 3), ar = legJoint(side, 4);
    out.support[side] = loaded[side] && (p_.ankle.support == SupportPhase::kLoaded ||
                                         !loaded[side == kLeft ? kRight : kLeft]);
    out.ankle_ref[side] = calcAnkleReference(s.q[hp], s.q[kn]);  // eq. 11
    out.tau[hr] = calcPdTorque(p_.lateral.kp_hip, p_.lateral.kd_hip, 0.0, s.q[hr], s.qd[hr]);
    if (p_.ankle.axis == PostureAxis::kPitch) {
      out.tau[ap] = calcPostureTorque(p_.ankle, out.ankle_ref[side], s.q[ap], s.qd[ap],
                                      s.trunk_pitch, s.trunk_pitch_rate, out.support[side]);
      out.tau[ar] = calcAnkleRollTorque(p_.lateral, s.q[ar], s.qd[ar], s.trunk_roll,
                                        s.trunk_roll_rate, out.support[side]);
    } else {  // A4's other reading: eq. 10 at the roll joint, with the trunk roll
      // leaning right (roll > 0) needs a positive ankle-roll torque: the trunk terms change sign
      out.ankle_ref[side] = 0.0;
      out.tau[ar] = calcPostureTorque(p_.ankle, 0.0, s.q[ar], s.qd[ar], -s.trunk_roll,
                                      -s.trunk_roll_rate, out.support[side]);
      out.tau[ap] = calcPdTorque(p_.lateral.kp_ankle, p_.lateral.kd_ankle, 0.0, s.q[ap], s.qd[ap]);
    }
  }
  return out;
}

}  // namespace cpgwalk
