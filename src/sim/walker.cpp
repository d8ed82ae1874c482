#include "sim/walker.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "cpgwalk/version.hpp"
#include "gait/criteria.hpp"

namespace cpgwalk {

namespace {

using clock_type = std::chrono::steady_clock;

double seconds(clock_type::duration d) {
  return std::chrono::duration<double>(d).count();
}

struct TrunkPose {
  SimTK::Vec3 p;
  double yaw, pitch, roll;
};

TrunkPose calcTrunkPose(const RobotModel& m, const SimTK::State& s) {
  const auto& R = m.trunk().getBodyRotation(s);
  const SimTK::Vec3 a = R.convertThreeAxesRotationToThreeAngles(
      SimTK::BodyRotationSequence, SimTK::ZAxis, SimTK::YAxis, SimTK::XAxis);
  return {m.trunk().getBodyOriginLocation(s), a[0], a[1], a[2]};
}

bool isFinite(const SimTK::Vector& v) {
  for (int i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

}  // namespace

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kFell:
      return "fell";
    case Outcome::kDiverged:
      return "diverged";
  }
  return "?";
}

std::vector<std::string> walkLogColumns(const RobotModel& m) {
  std::vector<std::string> c = {"t",           "trunk_x",    "trunk_y",  "trunk_z",
                                "trunk_pitch", "trunk_roll", "trunk_yaw"};
  for (const char* j : kJointNames)
    for (const char* v : {"q_", "qd_", "tau_"}) c.push_back(std::string(v) + j);
  for (const char* n : kOscNames) c.push_back(std::string("theta_hat_") + n);
  for (const char* n : kOscNames) c.push_back(std::string("theta_ref_") + n);
  for (const char* x :
       {"ankle_ref_l", "ankle_ref_r", "fn_l", "fn_r", "slip_l", "slip_r", "support_l", "support_r",
        "sole_z_l", "sole_z_r"})
    c.push_back(x);
  for (const auto& n : m.skeletonNames())
    for (const char* a : {"_x", "_y", "_z"}) c.push_back("p_" + n + a);
  return c;
}

Walker::Walker(const Params& p) : p_(p), model_(std::make_unique<RobotModel>(p)) {}
Walker::~Walker() = default;

RobotSample Walker::calcSample(const SimTK::State& s) const {
  RobotSample r;
  for (int j = 0; j < kNumJoints; ++j) {
    r.q[j] = model_->getJointAngle(s, j);
    r.qd[j] = model_->getJointRate(s, j);
  }
  const TrunkPose pose = calcTrunkPose(*model_, s);
  r.trunk_pitch = pose.pitch;
  r.trunk_roll = pose.roll;
  // angular velocity in the heading frame: x forward (roll rate), y left (pitch rate)
  const SimTK::Vec3 w = model_->trunk().getBodyAngularVelocity(s);
  const double c = std::cos(pose.yaw), sn = std::sin(pose.yaw);
  r.trunk_roll_rate = c * w[0] + sn * w[1];
  r.trunk_pitch_rate = -sn * w[0] + c * w[1];
  for (int side : {kLeft, kRight}) {
    const FootContact fc = model_->forces().calcFootContact(s, side);
    r.fn[side] = fc.normal;
    r.slip[side] = fc.slip_speed;
  }
  return r;
}

WalkResult Walker::run(const WalkOptions& opts) {
  const auto t_start = clock_type::now();
  RobotForces& forces = model_->forces();
  forces.setSwitches(opts.switches);
  forces.clearAnchors();
  Controller ctrl(p_);
  ctrl.setFeedbackEnabled(opts.feedback);
  RobotIntegrator integ(*model_, p_.sim);
  SimTK::State s = model_->makeInitialState();
  integ.initialize(s);

  WalkResult res;
  res.log = CsvTable(walkLogColumns(*model_));
  const double ts = p_.sim.ts;
  const long n_samples = std::lround(opts.duration / ts);
  const long log_stride = std::max(1L, std::lround(opts.log_every / ts));
  const long progress_stride = std::lround(1.0 / ts);
  const double height0 = model_->standingTrunkHeight();
  res.samples.reserve(n_samples + 1);
  std::vector<double> row(res.log.columns().size());

  for (long k = 0;; ++k) {
    const double t = k * ts;
    // (1) sample
    const auto t0 = clock_type::now();
    const TrunkPose pose = calcTrunkPose(*model_, s);
    if (!isFinite(s.getQ()) || !isFinite(s.getU()) ||
        SimTK::max(SimTK::abs(s.getU())) > p_.sim.max_rate) {
      res.outcome = Outcome::kDiverged;
      res.reason = fmt::format("non-finite or runaway state at t = {:.4f} s", t);
      res.t_end = t;
      break;
    }
    const RobotSample smp = calcSample(s);
    // (2) update the CPG and the controllers
    const Controller::Output out = ctrl.update(smp);
    forces.setHeldTorques(out.tau);
    const auto t1 = clock_type::now();
    res.wall_control_s += seconds(t1 - t0);

    double power = 0.0;
    for (int j = 0; j < kNumJoints; ++j) power += std::fabs(out.tau[j] * smp.qd[j]);
    const std::array<double, 2> sole_z = {model_->calcSoleHeight(s, kLeft),
                                          model_->calcSoleHeight(s, kRight)};
    const SimTK::Vec3 al = model_->foot(kLeft).getBodyOriginLocation(s),
                      ar = model_->foot(kRight).getBodyOriginLocation(s);
    res.samples.push_back({t, pose.p[0], pose.p[1], pose.p[2], pose.pitch, pose.roll, smp.fn,
                           opts.switches.actuation ? power : 0.0, smp.slip, sole_z,
                           {al[0], ar[0]}, {al[1], ar[1]}});
    if (k % log_stride == 0) {
      size_t c = 0;
      for (double v : {t, pose.p[0], pose.p[1], pose.p[2], pose.pitch, pose.roll, pose.yaw})
        row[c++] = v;
      for (int j = 0; j < kNumJoints; ++j) {
        row[c++] = smp.q[j];
        row[c++] = smp.qd[j];
        row[c++] = out.tau[j];
      }
      for (double v : out.theta_hat) row[c++] = v;
      for (double v : out.theta_ref) row[c++] = v;
      for (double v : {out.ankle_ref[0], out.ankle_ref[1], smp.fn[0], smp.fn[1], smp.slip[0],
                       smp.slip[1], double(out.support[0]), double(out.support[1]), sole_z[0],
                       sole_z[1]})
        row[c++] = v;
      for (const auto& p : model_->calcSkeleton(s))
        for (int a = 0; a < 3; ++a) row[c++] = p[a];
      res.log.addRow(row);
    }
    // falls end the walk after their sample is logged
    std::string fall;
    if (pose.p[2] < p_.sim.fall_height * height0)
      fall = fmt::format("trunk centre at {:.3f} m, below {:.0f} % of its start height", pose.p[2],
                         100 * p_.sim.fall_height);
    else if (std::fabs(pose.pitch) > p_.sim.fall_tilt || std::fabs(pose.roll) > p_.sim.fall_tilt)
      fall = fmt::format("trunk tilted (pitch {:.1f} deg, roll {:.1f} deg)",
                         pose.pitch * 180 / M_PI, pose.roll * 180 / M_PI);
    else
      for (int side : {kLeft, kRight})
        if (model_->matter()
                .getMobilizedBody(model_->joint(legJoint(side, 2)).body)
                .getBodyOriginLocation(s)[2] < 0.0)
          fall = fmt::format("{} knee touched the ground", side == kLeft ? "left" : "right");
    if (!fall.empty()) {
      res.outcome = Outcome::kFell;
      res.reason = fall;
      res.t_end = t;
      break;
    }
    if (k == n_samples) {
      res.t_end = t;
      break;
    }
    if (opts.progress && k > 0 && k % progress_stride == 0) opts.progress(t);
    // (3) hold the torques and integrate to the next sample
    integ.advance(s, (k + 1) * ts);
    forces.updateAnchors(s);
    res.wall_dynamics_s += seconds(clock_type::now() - t1);
    ++res.samples_run;
  }
  res.gait =
      calcGaitSummary(res.samples, model_->calcTotalMass(), p_.sim.gravity, calcGaitOptions(p_));
  res.wall_s = seconds(clock_type::now() - t_start);
  return res;
}

namespace {

std::string num(double x) {
  return std::isfinite(x) ? fmt::format("{:.6g}", x) : "null";
}

// the footfall measures of the second half (gait/footfall.hpp), SI units
std::string footfallJson(const FootfallSummary& f) {
  return fmt::format(
      "{{\"stances\": {}, \"scuffs\": {}, \"max_contacts_per_stance\": {}, "
      "\"mean_contacts_per_stance\": {}, \"in_stance_hops\": {}, \"longest_in_stance_gap_s\": {}, "
      "\"stance_time_s\": {}, \"swing_time_s\": {}, \"duty_factor\": {}, "
      "\"stride_length_m\": {}, \"step_length_m\": {}, \"slide_median_m\": {}, "
      "\"slide_p90_m\": {}, \"slide_max_m\": {}, \"peak_slip_speed_mps\": {}, "
      "\"clearance_min_m\": {}, \"clearance_p10_m\": {}, \"clearance_median_m\": {}}}",
      f.stances, f.scuffs, f.max_contacts, num(f.mean_contacts), f.hops, num(f.longest_gap),
      num(f.stance_time), num(f.swing_time), num(f.duty_factor), num(f.stride_length),
      num(f.step_length), num(f.slide_median), num(f.slide_p90), num(f.slide_max),
      num(f.peak_slip_speed), num(f.clearance_min), num(f.clearance_p10),
      num(f.clearance_median));
}

}  // namespace

std::string WalkResult::summaryJson() const {
  const WalkVerdict verdict = calcWalkVerdict(gait, outcome == Outcome::kCompleted);
  const double rtf = wall_s > 0 ? t_end / wall_s : 0.0;
  return fmt::format(
      "{{\n  \"version\": \"cpgwalk {}\",\n  \"outcome\": \"{}\",\n  \"reason\": \"{}\",\n  "
      "\"t_end\": {},\n"
      "  \"distance_m\": {},\n  \"lateral_drift_m\": {},\n  \"steps\": {},\n"
      "  \"stride_period_s\": {},\n  \"speed_mps\": {},\n  \"flight_fraction\": {},\n"
      "  \"double_support_fraction\": {},\n  \"entrainment_step\": {},\n"
      "  \"max_abs_trunk_roll_deg\": {},\n  \"max_abs_trunk_pitch_deg\": {},\n"
      "  \"swing_fraction_l\": {},\n  \"swing_fraction_r\": {},\n  \"slip_distance_m\": {},\n"
      "  \"mechanical_work_j\": {},\n  \"cost_of_transport\": {},\n"
      "  \"footfall\": {},\n  \"walks\": {},\n  \"failed_criteria\": \"{}\",\n"
      "  \"wall_s\": {},\n  \"realtime_factor\": {}\n}}\n",
      kVersion, outcomeName(outcome), reason, num(t_end), num(gait.distance_m),
      num(gait.lateral_drift_m), gait.steps, num(gait.stride_period_s), num(gait.speed_mps),
      num(gait.flight_fraction), num(gait.double_support_fraction),
      gait.entrainment_step >= 0 ? std::to_string(gait.entrainment_step) : "null",
      num(gait.max_abs_roll_rad * 180 / M_PI), num(gait.max_abs_pitch_rad * 180 / M_PI),
      num(gait.swing_fraction[0]), num(gait.swing_fraction[1]), num(gait.slip_distance_m),
      num(gait.mechanical_work_j), num(gait.cost_of_transport), footfallJson(gait.footfall),
      verdict.walks() ? "true" : "false", verdict.failed(), num(wall_s), num(rtf));
}

}  // namespace cpgwalk
