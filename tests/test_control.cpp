// The control laws of Sec. III against hand-computed values.
#include <catch2/catch.hpp>
#include <cmath>
#include <tuple>

#include "control/controllers.hpp"
#include "robot/model.hpp"

using namespace cpgwalk;

TEST_CASE("eqs. 6-7: PD torque generators") {
  // kp (ref - q) + kd (0 - qd) with the printed hip gains 300, 10
  CHECK(calcPdTorque(300, 10, 0.2, 0.1, 0.5) == Approx(300 * 0.1 - 10 * 0.5));  // 25 N m
  CHECK(calcPdTorque(20, 0.5, 0.0, 0.4, -2.0) == Approx(-8.0 + 1.0));
}

TEST_CASE("eqs. 8-9 with the output scale and the Sec. III-E limits") {
  TorqueParams t = defaultParams().torque;
  t.output_scale = 0.5;
  t.knee_scale_ratio = 1.0;                  // one scale (A16)
  LimitParams lim = defaultParams().limits;  // hip 30 deg, knee 50 deg, mode both
  const auto ref = calcJointReferences(t, lim, {0.4, 2.0, -2.0, -0.3});
  CHECK(ref[kLeftHip] == Approx(0.2));
  CHECK(ref[kLeftKnee] == Approx(50 * M_PI / 180));   // 1.0 clipped to 50 deg
  CHECK(ref[kRightHip] == Approx(-30 * M_PI / 180));  // -1.0 clipped to -30 deg
  CHECK(ref[kRightKnee] == Approx(0.0));              // the knee does not hyperextend
  lim.mode = LimitMode::kStop;                        // stops only: the reference is not clipped
  CHECK(calcJointReferences(t, lim, {0.4, 2.0, -2.0, -0.3})[kLeftKnee] == Approx(1.0));
  t.knee_scale_ratio = 0.5;  // A16: the knees' scale is half the hips'
  const auto half = calcJointReferences(t, lim, {0.4, 2.0, -2.0, -0.3});
  CHECK(half[kLeftKnee] == Approx(0.5));
  CHECK(half[kLeftHip] == Approx(0.2));
}

TEST_CASE("eqs. 10-11: the ankle posture controller") {
  AnkleParams a = defaultParams().ankle;
  std::tie(a.kp1, a.kd, a.kp2, a.kd2) = std::make_tuple(10.0, 1.0, 5.0, 0.5);
  CHECK(calcAnkleReference(0.3, 0.5) == Approx(0.2));  // knee - hip keeps the sole level
  // support: kp1 (ref - q) - kd qd - kp2 pitch - kd2 pitch_rate
  CHECK(calcPostureTorque(a, 0.2, 0.1, 0.3, 0.05, -0.4, true) ==
        Approx(10 * 0.1 - 0.3 - 5 * 0.05 + 0.5 * 0.4));
  // swing: the trunk terms are left out
  CHECK(calcPostureTorque(a, 0.2, 0.1, 0.3, 0.05, -0.4, false) == Approx(10 * 0.1 - 0.3));
}

TEST_CASE("lateral PD and the optional trunk-roll term") {
  LateralParams l = defaultParams().lateral;
  std::tie(l.kp_ankle, l.kd_ankle, l.kp_trunk_roll, l.kd_trunk_roll) =
      std::make_tuple(10.0, 0.5, 4.0, 0.2);
  CHECK(calcAnkleRollTorque(l, 0.1, 1.0, 0.05, 0.5, false) == Approx(-1.0 - 0.5));
  CHECK(calcAnkleRollTorque(l, 0.1, 1.0, 0.05, 0.5, true) == Approx(-1.5 + 0.2 + 0.1));
}

TEST_CASE("the controller feeds the joint angles back and outputs the torque of eq. 6") {
  Params p = defaultParams();
  Controller with(p), without(p);
  without.setFeedbackEnabled(false);
  RobotSample s;
  s.q[kLHipPitch] = 0.3;  // the left hip is flexed
  s.fn = {10.0, 10.0};
  const auto a = with.update(s);
  const auto b = without.update(s);
  // eq. 4: the flexed hip inhibits the left hip extensor: its output grows less
  const double ye_with = neuronOutput(with.cpgState()[kUe]);
  const double ye_without = neuronOutput(without.cpgState()[kUe]);
  CHECK(ye_with < ye_without);
  // eq. 6 on the updated output
  const double ref = a.theta_ref[kLeftHip];
  CHECK(a.tau[kLHipPitch] == Approx(p.torque.gain_scale * p.torque.kp_h * (ref - 0.3)));  // A13
  CHECK(b.support[kLeft]);
  CHECK(a.ankle_ref[kLeft] == Approx(-0.3));  // eq. 11: knee - hip
}
