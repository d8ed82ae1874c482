#include "sim/walk_run.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "robot/walk_log.hpp"
#include "sim/fall.hpp"

namespace cpgwalk {

double TrunkPose::coord(int c) const {
  switch (c) {
    case walklog::kX:
    case walklog::kY:
    case walklog::kZ:
      return p[c];
    case walklog::kPitch:
      return pitch;
    case walklog::kRoll:
      return roll;
    default:
      return yaw;
  }
}

TrunkPose calcTrunkPose(const RobotModel& m, const SimTK::State& s) {
  const SimTK::Transform& X = m.trunk().getBodyTransform(s);
  const SimTK::Vec3 a = X.R().convertThreeAxesRotationToThreeAngles(
      SimTK::BodyRotationSequence, SimTK::ZAxis, SimTK::YAxis, SimTK::XAxis);
  return {X.p(), a[0], a[1], a[2]};
}

namespace {

bool isFinite(const SimTK::Vector& v) {
  const double* x = getData(v);
  for (int i = 0, n = v.size(); i < n; ++i)
    if (!std::isfinite(x[i])) return false;
  return true;
}

// max |v_i| without a temporary vector
double calcMaxAbs(const SimTK::Vector& v) {
  const double* x = getData(v);
  double m = 0.0;
  for (int i = 0, n = v.size(); i < n; ++i) m = std::max(m, std::fabs(x[i]));
  return m;
}

// what the controllers see in a state realized to Stage::Velocity, with the trunk pose and the
// feet's kinematics of that state
void readSample(const RobotModel& m, const SimTK::State& s, const FeetKinematics& feet,
                WalkSample& ws) {
  RobotSample& r = ws.robot;
  const double *q = getData(s.getQ()), *u = getData(s.getU());
  for (int j = 0; j < kNumJoints; ++j) {
    r.q[j] = q[m.getJointQIndex(j)];
    r.qd[j] = u[m.getJointUIndex(j)];
  }
  r.trunk_pitch = ws.pose.pitch;
  r.trunk_roll = ws.pose.roll;
  // angular velocity in the heading frame: x forward (roll rate), y left (pitch rate)
  const SimTK::Vec3 w = m.trunk().getBodyAngularVelocity(s);
  const double c = std::cos(ws.pose.yaw), sn = std::sin(ws.pose.yaw);
  r.trunk_roll_rate = c * w[0] + sn * w[1];
  r.trunk_pitch_rate = -sn * w[0] + c * w[1];
  const FrictionAnchors& anchors = m.forces().getAnchors(s);
  for (int side : {kLeft, kRight}) {
    const FootContact fc = m.forces().calcFootContact(feet[side], anchors, side);
    r.fn[side] = fc.normal;
    r.slip[side] = fc.slip_speed;
    ws.sole_z[side] = feet[side].calcSoleHeight();
    ws.foot_p[side] = feet[side].X.p();
  }
}

constexpr int kCpgSize = std::tuple_size<CpgNetwork::State>::value;

}  // namespace

WalkRun::WalkRun(const RobotModel& m, const RunSwitches& sw)
    : m_(m), p_(m.params()), ctrl_(m.params()), integ_(m, m.params().sim) {
  ctrl_.setFeedbackEnabled(sw.feedback);
  if (sw.cpg_step) ctrl_.setCpgStep(sw.cpg_step);
  integ_.setTiming(sw.timing);
  s_ = m.makeInitialState();
  m.forces().setSwitches(s_, sw.forces);
  if (sw.timing) m.forces().setForceTimer(s_, &force_timer_);
  m.system().realize(s_, SimTK::Stage::Acceleration);
  integ_.initialize(s_);
}

double WalkRun::getTime() const {
  // rounded to 1 ns so that it prints without float noise
  return std::round(k_ * p_.sim.ts * 1e9) / 1e9;
}

WalkSample WalkRun::calcSample() const {
  WalkSample ws;
  ws.t = getTime();
  ws.pose = calcTrunkPose(m_, s_);
  ws.diverged =
      !isFinite(s_.getQ()) || !isFinite(s_.getU()) || calcMaxAbs(s_.getU()) > p_.sim.max_rate;
  if (!ws.diverged) readSample(m_, s_, m_.forces().getFeetKinematics(s_), ws);
  return ws;
}

void WalkRun::updateControl(WalkSample& smp) {
  if (controlled_k_ == k_)
    throw std::logic_error(fmt::format("WalkRun: control updated twice at sample {}", k_));
  controlled_k_ = k_;
  smp.out = ctrl_.update(smp.robot);
  m_.forces().setHeldTorques(s_, smp.out.tau);
  if (&smp != &last_) last_ = smp;  // for calcFallReason
}

const WalkSample& WalkRun::sample() {
  if (controlled_k_ == k_) return last_;
  last_ = calcSample();
  if (!last_.diverged) updateControl(last_);
  return last_;
}

void WalkRun::advance() {
  integ_.advance(s_, (k_ + 1) * p_.sim.ts);
  m_.forces().updateAnchors(s_);
  ++k_;
}

bool WalkRun::step() {
  if (sample().diverged) return false;
  advance();
  return true;
}

std::string WalkRun::calcFallReason() const {
  const TrunkPose& pose = last_.pose;
  FallPose fp{pose.p[2], m_.standingTrunkHeight(), pose.pitch, pose.roll, last_.robot.q, {}, {}};
  // height of a joint: the origin of its child body [m]
  auto height = [&](int joint) { return m_.jointBody(joint).getBodyOriginLocation(s_)[2]; };
  for (int side : {kLeft, kRight}) {
    fp.hip_z[side] = height(legJoint(side, kHipPitch));
    fp.knee_z[side] = height(legJoint(side, kKnee));
  }
  return cpgwalk::calcFallReason(fp, p_.sim);
}

std::vector<double> WalkRun::calcStateVector() const {
  std::vector<double> x;
  const SimTK::Vector &q = s_.getQ(), &u = s_.getU();
  for (int i = 0; i < q.size(); ++i) x.push_back(q[i]);
  for (int i = 0; i < u.size(); ++i) x.push_back(u[i]);
  for (double v : ctrl_.cpgState()) x.push_back(v);
  for (double tau : m_.forces().getHeldTorques(s_)) x.push_back(tau);
  const FrictionAnchors& a = m_.forces().getAnchors(s_);
  for (int side : {kLeft, kRight})
    for (int i = 0; i < 4; ++i)
      for (int c = 0; c < 3; ++c) x.push_back(a.p[side][i][c]);
  for (int side : {kLeft, kRight})
    for (int i = 0; i < 4; ++i) x.push_back(a.on[side][i] ? 1.0 : 0.0);
  return x;
}

void WalkRun::setStateVector(const std::vector<double>& x) {
  const int nq = s_.getNQ(), nu = s_.getNU();
  const size_t n = nq + nu + kCpgSize + kNumJoints + 2 * 4 * 4;
  if (x.size() != n)
    throw std::invalid_argument(fmt::format("run state of {} numbers, expected {}", x.size(), n));
  size_t at = 0;
  SimTK::Vector& y = s_.updY();
  for (int i = 0; i < nq + nu; ++i) y[i] = x[at++];
  CpgNetwork::State cpg;
  for (double& v : cpg) v = x[at++];
  ctrl_.setCpgState(cpg);
  HeldTorques tau;
  for (double& t : tau) t = x[at++];
  m_.forces().setHeldTorques(s_, tau);
  FrictionAnchors a;
  for (int side : {kLeft, kRight})
    for (int i = 0; i < 4; ++i)
      for (int c = 0; c < 3; ++c) a.p[side][i][c] = x[at++];
  for (int side : {kLeft, kRight})
    for (int i = 0; i < 4; ++i) a.on[side][i] = x[at++] != 0.0;
  m_.forces().setAnchors(s_, a);
  controlled_k_ = -1;  // a new state: its sample is not controlled yet
  realizeForSample();
}

void WalkRun::setSampleIndex(long k) {
  k_ = k;
  controlled_k_ = -1;
  s_.updTime() = k * p_.sim.ts;
  realizeForSample();
}

void WalkRun::realizeForSample() {
  m_.system().realize(s_, SimTK::Stage::Velocity);
  integ_.initialize(s_);  // rkmerson restarts from the new state
}

std::vector<std::string> WalkRun::getStateNames() const {
  const int nq = s_.getNQ(), nu = s_.getNU();
  std::vector<std::string> qn(nq), un(nu);
  // the trunk's Free mobilizer: three Euler angles then the position; angular then linear
  // velocity, in the ground frame
  const int q0 = m_.trunk().getFirstQIndex(s_), u0 = m_.trunk().getFirstUIndex(s_);
  const char* const tq[] = {"rx", "ry", "rz", "x", "y", "z"};
  const char* const tu[] = {"wx", "wy", "wz", "vx", "vy", "vz"};
  for (int i = 0; i < 6; ++i) {
    qn[q0 + i] = std::string("q_trunk_") + tq[i];
    un[u0 + i] = std::string("u_trunk_") + tu[i];
  }
  for (int j = 0; j < kNumJoints; ++j) {
    qn[m_.getJointQIndex(j)] = std::string("q_") + kJointNames[j];
    un[m_.getJointUIndex(j)] = std::string("u_") + kJointNames[j];
  }
  std::vector<std::string> names = qn;
  names.insert(names.end(), un.begin(), un.end());
  for (int i = 0; i < kCpgSize; ++i) names.push_back(CpgNetwork::getStateName(i));
  for (int j = 0; j < kNumJoints; ++j) names.push_back(std::string("tau_") + kJointNames[j]);
  for (int side : {kLeft, kRight})
    for (int i = 0; i < 4; ++i)
      for (const char* c : {"x", "y", "z"})
        names.push_back(fmt::format("anchor_{}_{}", RobotModel::getCornerName(side, i), c));
  for (int side : {kLeft, kRight})
    for (int i = 0; i < 4; ++i) names.push_back("anchored_" + RobotModel::getCornerName(side, i));
  return names;
}

void WalkRun::setTrunkForce(const SimTK::Vec3& f) {
  m_.forces().setTrunkForce(s_, f);
}

}  // namespace cpgwalk
