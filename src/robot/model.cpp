#include "robot/model.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "robot/forces.hpp"
#include "robot/walk_log.hpp"

namespace cpgwalk {

namespace {

using SimTK::Inertia;
using SimTK::MassProperties;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// Table I inertia about the centre of mass `com`, shifted to the body origin
MassProperties linkMass(const LinkParams& l, const Vec3& com) {
  const Inertia central(Vec3(l.inertia[0], l.inertia[1], l.inertia[2]));
  return MassProperties(l.mass, com, central.shiftFromMassCenter(-com, l.mass));
}

// joint frames (see model.hpp): columns are the frame's axes in the body
const Rotation kHipFrame(kPi, SimTK::XAxis);         // x, -y, -z: roll about x, pitch about -y
const Rotation kKneeFrame(-kPi / 2, SimTK::XAxis);   // z along +y
const Rotation kAnkleFrame(-kPi / 2, SimTK::ZAxis);  // x along -y, y along x

double clean(double x) {
  return std::fabs(x) < 1e-15 ? 0.0 : x;
}

std::string vecJson(const Vec3& v) {
  return fmt::format("[{:.9g}, {:.9g}, {:.9g}]", v[0], v[1], v[2]);
}

}  // namespace

RobotModel::RobotModel(const Params& p) : p_(p), matter_(system_), force_subsystem_(system_) {
  p_.validate();
  const BodyParams& b = p_.body;
  const double lt = b.trunk.length, lth = b.thigh.length, lsh = b.shank.length;
  const SimTK::Body::Rigid trunk_body(linkMass(b.trunk, Vec3(0)));
  const SimTK::Body::Rigid thigh_body(linkMass(b.thigh, Vec3(0, 0, -lth / 2)));
  const SimTK::Body::Rigid shank_body(linkMass(b.shank, Vec3(0, 0, -lsh / 2)));
  const double toe = b.foot.length - b.heel_length;
  const Vec3 foot_com((toe - b.heel_length) / 2, 0, -b.ankle_height / 2);
  const SimTK::Body::Rigid foot_body(linkMass(b.foot, foot_com));

  SimTK::MobilizedBody::Free trunk(matter_.Ground(), Transform(), trunk_body, Transform());
  trunk_ = trunk.getMobilizedBodyIndex();
  links_ = {trunk_};
  link_names_ = {"trunk"};

  for (int side : {kLeft, kRight}) {
    const std::string sd = side == kLeft ? "l" : "r";
    const double y = (side == kLeft ? 0.5 : -0.5) * b.hip_width;
    SimTK::MobilizedBody::Universal thigh(trunk, Transform(kHipFrame, Vec3(0, y, -lt / 2)),
                                          thigh_body, Transform(kHipFrame));
    SimTK::MobilizedBody::Pin shank(thigh, Transform(kKneeFrame, Vec3(0, 0, -lth)), shank_body,
                                    Transform(kKneeFrame));
    SimTK::MobilizedBody::Universal foot(shank, Transform(kAnkleFrame, Vec3(0, 0, -lsh)), foot_body,
                                         Transform(kAnkleFrame));
    foot_[side] = foot.getMobilizedBodyIndex();
    for (auto [mb, n] : {std::pair{thigh.getMobilizedBodyIndex(), "thigh"},
                         std::pair{shank.getMobilizedBodyIndex(), "shank"},
                         std::pair{foot.getMobilizedBodyIndex(), "foot"}}) {
      links_.push_back(mb);
      link_names_.push_back(sd + "_" + n);
    }
    const double hip = p_.limits.hip, knee = p_.limits.knee;  // Sec. III-E
    const auto th = thigh.getMobilizedBodyIndex(), shk = shank.getMobilizedBodyIndex();
    joints_[legJoint(side, 0)] = {
        kJointNames[legJoint(side, 0)], th, 1, Vec3(0, -1, 0), "trunk", sd + "_thigh", -hip, hip};
    joints_[legJoint(side, 1)] = {
        kJointNames[legJoint(side, 1)], th, 0, Vec3(1, 0, 0), "trunk", sd + "_thigh", -kInf, kInf};
    joints_[legJoint(side, 2)] = {kJointNames[legJoint(side, 2)],
                                  shk,
                                  0,
                                  Vec3(0, 1, 0),
                                  sd + "_thigh",
                                  sd + "_shank",
                                  p_.limits.knee_min,
                                  knee};
    joints_[legJoint(side, 3)] = {kJointNames[legJoint(side, 3)],
                                  foot_[side],
                                  0,
                                  Vec3(0, -1, 0),
                                  sd + "_shank",
                                  sd + "_foot",
                                  -kInf,
                                  kInf};
    joints_[legJoint(side, 4)] = {kJointNames[legJoint(side, 4)],
                                  foot_[side],
                                  1,
                                  Vec3(1, 0, 0),
                                  sd + "_shank",
                                  sd + "_foot",
                                  -kInf,
                                  kInf};
  }
  // the points of walklog::kTrunkPoints and kLegPoints, in their order
  skeleton_names_ = walklog::kTrunkPoints;
  skeleton_ = {{trunk_, Vec3(0, 0, lt / 2)}, {trunk_, Vec3(0, 0, -lt / 2)}};
  for (int side : {kLeft, kRight}) {
    const auto th = joints_[legJoint(side, 0)].body, sh = joints_[legJoint(side, 2)].body;
    const std::pair<SimTK::MobilizedBodyIndex, Vec3> leg[] = {
        {th, Vec3(0)},                                            // hip
        {sh, Vec3(0)},                                            // knee
        {foot_[side], Vec3(0)},                                   // ankle
        {foot_[side], Vec3(-b.heel_length, 0, -b.ankle_height)},  // heel
        {foot_[side], Vec3(toe, 0, -b.ankle_height)}};            // toe
    static_assert(std::size(leg) == 5, "one position per walklog::kLegPoints name");
    for (size_t i = 0; i < walklog::kLegPoints.size(); ++i) {
      skeleton_names_.push_back(walklog::legPoint(side, walklog::kLegPoints[i]));
      skeleton_.push_back(leg[i]);
    }
  }
  corners_ = {Vec3(-b.heel_length, b.foot_width / 2, -b.ankle_height),
              Vec3(-b.heel_length, -b.foot_width / 2, -b.ankle_height),
              Vec3(toe, b.foot_width / 2, -b.ankle_height),
              Vec3(toe, -b.foot_width / 2, -b.ankle_height)};

  trunk_body_ = &matter_.getMobilizedBody(trunk_);
  for (int side : {kLeft, kRight}) foot_body_[side] = &matter_.getMobilizedBody(foot_[side]);
  for (int j = 0; j < kNumJoints; ++j) joint_body_[j] = &matter_.getMobilizedBody(joints_[j].body);
  forces_ = new RobotForces(*this, force_subsystem_);
  SimTK::Force::Custom(force_subsystem_, forces_);  // the subsystem owns forces_
  system_.realizeTopology();
  SimTK::State layout = system_.getDefaultState();
  matter_.setUseEulerAngles(layout, true);  // as in buildInitialState()
  system_.realizeModel(layout);
  for (int j = 0; j < kNumJoints; ++j) {
    const auto& mb = matter_.getMobilizedBody(joints_[j].body);
    q_index_[j] = SimTK::QIndex(mb.getFirstQIndex(layout) + joints_[j].q_index);
    u_index_[j] = SimTK::UIndex(mb.getFirstUIndex(layout) + joints_[j].q_index);
  }
  trunk_q0_ = trunk_body_->getFirstQIndex(layout);
  trunk_u0_ = trunk_body_->getFirstUIndex(layout);
  if (trunk_body_->getNumQ(layout) != 6)
    throw std::logic_error("RobotModel: the trunk's Free mobilizer must use Euler angles");
  // the standing state, built once: a run copies it (no realizeModel after construction, so
  // threads may share the model)
  std::tie(initial_state_, standing_height_) = buildInitialState();
}

RobotModel::~RobotModel() = default;

std::string RobotModel::getCornerName(int side, int corner) {
  const bool left_edge = corner % 2 == 0;  // y > 0: the left foot's outer edge
  return std::string(side == kLeft ? "l_" : "r_") + (corner < 2 ? "heel_" : "toe_") +
         (left_edge == (side == kLeft) ? "out" : "in");
}

void RobotModel::calcQDot(const SimTK::State& s, const double* u, double* qdot) const {
  // slots Simbody keeps but does not use (the Free mobilizer's room for a quaternion) stay 0
  for (int i = 0, n = s.getNQ(); i < n; ++i) qdot[i] = 0.0;
  for (int j = 0; j < kNumJoints; ++j) qdot[q_index_[j]] = u[u_index_[j]];
  // the trunk: body-fixed x-y-z Euler angles under the angular velocity, then the position
  // under the linear velocity
  const double* q = getData(s.getQ()) + trunk_q0_;
  const SimTK::Vec3& w = SimTK::Vec3::getAs(u + trunk_u0_);
  const double cy = std::cos(q[1]);
  const SimTK::Vec3 qdot_r = SimTK::Rotation::multiplyByBodyXYZ_N_P(
      SimTK::Vec2(std::cos(q[0]), cy), SimTK::Vec2(std::sin(q[0]), std::sin(q[1])), 1 / cy, w);
  for (int i = 0; i < 3; ++i) {
    qdot[trunk_q0_ + i] = qdot_r[i];
    qdot[trunk_q0_ + 3 + i] = u[trunk_u0_ + 3 + i];
  }
}

void RobotModel::setJointAngle(SimTK::State& s, int j, double q) const {
  matter_.getMobilizedBody(joints_[j].body).setOneQ(s, joints_[j].q_index, q);
}

SimTK::State RobotModel::makeInitialState() const {
  SimTK::State s = initial_state_;
  s.invalidateAll(SimTK::Stage::Position);  // a copied State's cache is not to be trusted
  system_.realize(s, SimTK::Stage::Acceleration);
  return s;
}

std::pair<SimTK::State, double> RobotModel::buildInitialState() const {
  SimTK::State s = system_.getDefaultState();
  matter_.setUseEulerAngles(s, true);
  system_.realizeModel(s);
  for (int side : {kLeft, kRight}) {
    setJointAngle(s, legJoint(side, 0), p_.init.hip_pitch);
    setJointAngle(s, legJoint(side, 2), p_.init.knee);
    setJointAngle(s, legJoint(side, 3), p_.init.ankle_pitch);
  }
  // put the lowest sole corner at the static penetration of the weight on all eight corners
  system_.realize(s, SimTK::Stage::Position);
  double lowest = kInf;
  for (int side : {kLeft, kRight})
    for (const auto& c : corners_)
      lowest = std::min(lowest, foot(side).findStationLocationInGround(s, c)[2]);
  const double weight = calcTotalMass() * p_.sim.gravity;
  const double penetration = weight / (8 * p_.ground.stiffness);
  const double z = -lowest - penetration;
  trunk().setQToFitTranslation(s, Vec3(0, 0, z));
  system_.realize(s, SimTK::Stage::Position);
  const double height = trunk().getBodyOriginLocation(s)[2];
  system_.realize(s, SimTK::Stage::Acceleration);
  return {s, height};
}

std::vector<SimTK::Vec3> RobotModel::calcSkeleton(const SimTK::State& s) const {
  std::vector<SimTK::Vec3> out;
  calcSkeleton(s, out);
  return out;
}

void RobotModel::calcSkeleton(const SimTK::State& s, std::vector<SimTK::Vec3>& out) const {
  out.resize(skeleton_.size());
  for (size_t i = 0; i < skeleton_.size(); ++i)
    out[i] = matter_.getMobilizedBody(skeleton_[i].first)
                 .findStationLocationInGround(s, skeleton_[i].second);
}

double RobotModel::calcTotalMass() const {
  return cpgwalk::calcTotalMass(p_.body);
}

std::string RobotModel::calcInfoJson() const {
  SimTK::State s = makeInitialState();
  std::string out = "{\n  \"bodies\": [\n";
  for (size_t i = 0; i < links_.size(); ++i) {
    const auto& mb = matter_.getMobilizedBody(links_[i]);
    const MassProperties mp = mb.getBodyMassProperties(s);
    const Inertia central = mp.calcCentralInertia();
    out += fmt::format(
        "    {{\"name\": \"{}\", \"mass_kg\": {:.9g}, \"com_in_body_m\": {}, "
        "\"com_in_ground_m\": {}, \"inertia_about_com_kgm2\": {{\"ixx\": {:.9g}, \"iyy\": "
        "{:.9g}, \"izz\": {:.9g}, \"ixy\": {:.9g}, \"ixz\": {:.9g}, \"iyz\": {:.9g}}}}}{}\n",
        link_names_[i], mp.getMass(), vecJson(mp.getMassCenter()),
        vecJson(mb.findStationLocationInGround(s, mp.getMassCenter())), central.getMoments()[0],
        central.getMoments()[1], central.getMoments()[2], clean(central.getProducts()[0]),
        clean(central.getProducts()[1]), clean(central.getProducts()[2]),
        i + 1 < links_.size() ? "," : "");
  }
  out += fmt::format("  ],\n  \"total_mass_kg\": {:.9g},\n  \"joints\": [\n", calcTotalMass());
  auto lim = [](double x) { return std::isfinite(x) ? fmt::format("{:.9g}", x) : "null"; };
  for (int j = 0; j < kNumJoints; ++j) {
    const JointInfo& ji = joints_[j];
    out += fmt::format(
        "    {{\"name\": \"{}\", \"parent\": \"{}\", \"child\": \"{}\", \"axis_in_parent\": {}, "
        "\"lower_rad\": {}, \"upper_rad\": {}}}{}\n",
        ji.name, ji.parent, ji.child, vecJson(ji.axis_in_parent), lim(ji.lower), lim(ji.upper),
        j + 1 < kNumJoints ? "," : "");
  }
  out += fmt::format(
      "  ],\n  \"limit_mode\": \"{}\",\n  \"sole_corners_in_foot_m\": [{}, {}, {}, {}],\n"
      "  \"standing_trunk_height_m\": {:.9g}\n}}\n",
      getLimitModeName(p_.limits.mode), vecJson(corners_[0]), vecJson(corners_[1]),
      vecJson(corners_[2]), vecJson(corners_[3]), standing_height_);
  return out;
}

}  // namespace cpgwalk
