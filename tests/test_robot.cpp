// The Simbody robot: Table I mass properties, joint conventions, energy, standing contact.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>
#include <sstream>

#include "contact/ground.hpp"
#include "io/table.hpp"
#include "robot/forces.hpp"
#include "robot/model.hpp"
#include "sim/integrator.hpp"
#include "sim/walker.hpp"

using namespace cpgwalk;

namespace {

double energyOf(const RobotModel& m, const SimTK::State& s) {
  return m.matter().calcKineticEnergy(s) + m.forces().calcGravityPotential(s);
}

}  // namespace

TEST_CASE("the mass properties are Table I's") {
  const Params p = defaultParams();
  const RobotModel m(p);
  SimTK::State s = m.makeInitialState();
  CHECK(m.matter().calcSystemMass(s) == Approx(2.8).epsilon(1e-12));
  const struct {
    const char* name;
    const LinkParams& link;
  } links[] = {{"trunk", p.body.trunk},
               {"l_thigh", p.body.thigh},
               {"r_shank", p.body.shank},
               {"l_foot", p.body.foot}};
  for (const auto& l : links) {
    INFO(l.name);
    size_t i = 0;
    while (m.linkNames()[i] != l.name) ++i;
    const auto mp = m.matter().getMobilizedBody(m.links()[i]).getBodyMassProperties(s);
    CHECK(mp.getMass() == l.link.mass);
    // 1e-12: round-off of shifting the inertia to the body origin and back
    const auto moments = mp.calcCentralInertia().getMoments();
    for (int k = 0; k < 3; ++k) CHECK(moments[k] == Approx(l.link.inertia[k]).epsilon(1e-12));
  }
}

TEST_CASE("joint angle signs: hip and knee flexion, ankle dorsiflexion are positive") {
  Params p = defaultParams();
  p.init.hip_pitch = p.init.knee = p.init.ankle_pitch = 0.0;  // from straight legs
  const RobotModel m(p);
  SimTK::State s = m.makeInitialState();
  const auto& sys = m.system();
  const SimTK::Vec3 toe(0.05, 0, -0.01);
  auto footPoint = [&](const SimTK::Vec3& p) {
    return m.foot(kLeft).findStationLocationInGround(s, p);
  };
  sys.realize(s, SimTK::Stage::Position);
  const SimTK::Vec3 ankle0 = footPoint(SimTK::Vec3(0)), toe0 = footPoint(toe);

  m.setJointAngle(s, kLHipPitch, 0.3);
  sys.realize(s, SimTK::Stage::Position);
  CHECK(footPoint(SimTK::Vec3(0))[0] > ankle0[0] + 0.04);  // the leg swings forward
  m.setJointAngle(s, kLHipPitch, 0.0);

  m.setJointAngle(s, kLKnee, 0.3);
  sys.realize(s, SimTK::Stage::Position);
  CHECK(footPoint(SimTK::Vec3(0))[0] < ankle0[0] - 0.02);  // the shank folds back
  m.setJointAngle(s, kLKnee, 0.0);

  m.setJointAngle(s, kLAnklePitch, 0.3);
  sys.realize(s, SimTK::Stage::Position);
  CHECK(footPoint(toe)[2] > toe0[2] + 0.01);  // the toe rises
}

TEST_CASE("without contact and actuation the passive robot conserves energy") {
  Params p = defaultParams();
  p.sim.integrator = Integrator::kRkMerson;
  p.sim.accuracy = 1e-6;
  p.limits.mode = LimitMode::kReference;  // no stops
  const RobotModel m(p);
  SimTK::State s = m.makeInitialState();
  m.forces().setSwitches(s, {true, false, false, false});
  // set the joints swinging and the trunk tumbling
  m.matter().getMobilizedBody(m.joint(kLHipPitch).body).setOneU(s, 1, 3.0);
  m.matter().getMobilizedBody(m.joint(kRKnee).body).setOneU(s, 0, -2.0);
  m.trunk().setOneU(s, 0, 1.0);
  m.system().realize(s, SimTK::Stage::Acceleration);
  const double e0 = energyOf(m, s), ke0 = m.matter().calcKineticEnergy(s);
  RobotIntegrator integ(m, p.sim);
  integ.initialize(s);
  double worst = 0.0;
  for (int k = 1; k <= 400; ++k) {  // 0.2 s of free fall and swinging
    integ.advance(s, k * p.sim.ts);
    worst = std::max(worst, std::fabs(energyOf(m, s) - e0));
  }
  INFO("energy " << e0 << " J, kinetic " << ke0 << " J, worst change " << worst << " J");
  // within 10x the integrator's relative accuracy of the energy that is exchanged
  CHECK(worst < 10 * p.sim.accuracy * (std::fabs(e0) + ke0));
}

TEST_CASE("standing still settles at the penetration that k and the weight predict") {
  Params p = defaultParams();
  p.torque.output_scale = 1e-9;  // references stay at zero: the robot stands
  Walker w(p);
  WalkOptions o(p);
  o.duration = 1.5;
  o.log_every = 0.5;
  const WalkRecord r = w.run(o);
  REQUIRE(r.outcome == Outcome::kCompleted);
  const double weight = w.model().calcTotalMass() * p.sim.gravity;
  // after 1.5 s the feet carry the weight (the trunk is at rest; 0.5 % for residual motion) ...
  const auto& last = r.samples.back();
  CHECK(last.fn[0] + last.fn[1] == Approx(weight).epsilon(0.005));
  // ... and the soles sink by W / (8 k): eight corners, each a spring of k (heel and toe
  // points of the log lie on the soles' centre lines, so their mean depth is the corners')
  const DataTable log = DataTable::parse(r.log.str(), "standing log");
  double depth = 0.0;
  for (const char* n : {"p_l_heel_z", "p_l_toe_z", "p_r_heel_z", "p_r_toe_z"})
    depth -= log.col(n).back() / 4;
  const double predicted = weight / (8 * p.ground.stiffness);  // 86 um
  INFO("mean sole depth " << depth << " m, predicted " << predicted << " m");
  CHECK(depth == Approx(predicted).epsilon(0.02));  // 2 %: the feet are not exactly level
}

TEST_CASE("the ground law of Sec. IV against hand-computed values") {
  GroundParams g = defaultParams().ground;  // k = 40000 N/m, c = 100 N s/m, v_slip = 0.01 m/s
  g.friction = FrictionModel::kRegularised;
  g.mu = 0.8;
  auto c = calcGroundContact(g, SimTK::Vec3(0, 0, -0.001), SimTK::Vec3(0, 0, -0.1));
  CHECK(c.force[2] == Approx(40000 * 0.001 + 100 * 0.1));  // 50 N
  c = calcGroundContact(g, SimTK::Vec3(0, 0, -0.001), SimTK::Vec3(0, 0, 1.0));
  CHECK(c.force[2] == 0.0);  // the damper never pulls: max(0, 40 - 100)
  c = calcGroundContact(g, SimTK::Vec3(0, 0, 0.001), SimTK::Vec3(0, 0, -1.0));
  CHECK(c.force.norm() == 0.0);  // above the ground
  c = calcGroundContact(g, SimTK::Vec3(0, 0, -0.001), SimTK::Vec3(0.5, 0, 0));
  CHECK(c.force[0] == Approx(-0.8 * 40));  // sliding: mu f_n
  c = calcGroundContact(g, SimTK::Vec3(0, 0, -0.001), SimTK::Vec3(0.005, 0, 0));
  CHECK(c.force[0] == Approx(-0.8 * 40 * 0.5));  // half the slip velocity: half of mu f_n
}

TEST_CASE("spring friction (A12): a loaded point sticks to its anchor until mu f_n, then slides") {
  GroundParams g = defaultParams().ground;
  g.friction = FrictionModel::kSpring;
  g.mu = 0.8;
  g.tangential_stiffness = 40000.0;
  g.tangential_damping = 100.0;
  const SimTK::Vec3 anchor(0, 0, 0);
  // 0.5 mm from its anchor, at rest, 40 N normal: the spring pulls back 20 N < mu f_n = 32 N
  auto c = calcGroundContact(g, SimTK::Vec3(0.0005, 0, -0.001), SimTK::Vec3(0), &anchor);
  CHECK(c.force[2] == Approx(40.0));
  CHECK(c.force[0] == Approx(-20.0));
  CHECK(calcAnchorUpdate(g, SimTK::Vec3(0.0005, 0, -0.001), anchor, 40.0) == anchor);  // sticks
  // 2 mm away: 80 N would exceed the cone; the force is capped at mu f_n and the anchor is
  // dragged to where the spring pulls exactly mu f_n (0.8 mm behind the point)
  c = calcGroundContact(g, SimTK::Vec3(0.002, 0, -0.001), SimTK::Vec3(0), &anchor);
  CHECK(c.force[0] == Approx(-32.0));
  const SimTK::Vec3 a = calcAnchorUpdate(g, SimTK::Vec3(0.002, 0, -0.001), anchor, 40.0);
  CHECK(a[0] == Approx(0.002 - 32.0 / 40000.0));
  // a point that touches down now has its anchor where it is: only the damper acts
  c = calcGroundContact(g, SimTK::Vec3(0.3, 0, -0.001), SimTK::Vec3(0.1, 0, 0), nullptr);
  CHECK(c.force[0] == Approx(-100 * 0.1));
}

TEST_CASE("the joint limits hold when the CPG asks for more") {
  Params p = defaultParams();
  p.torque.output_scale = 1.0;  // the literal reference: about +-2.3 rad
  Walker w(p);
  WalkOptions o(p);
  o.duration = 0.6;
  o.log_every = p.sim.ts;
  const WalkRecord r = w.run(o);
  const DataTable log = DataTable::parse(r.log.str(), "limits log");
  auto maxAbs = [&](const char* c) {
    double m = 0.0;
    for (double v : log.col(c)) m = std::max(m, std::fabs(v));
    return m;
  };
  const double hip_max = std::max(maxAbs("q_l_hip_pitch"), maxAbs("q_r_hip_pitch"));
  double knee_min = 0.0, knee_max = 0.0;
  for (const char* j : {"q_l_knee", "q_r_knee"})
    for (double v : log.col(j)) {
      knee_min = std::min(knee_min, v);
      knee_max = std::max(knee_max, v);
    }
  const double one_deg = M_PI / 180;  // overshoot allowed into the stiff stop
  CHECK(hip_max < p.limits.hip + one_deg);
  CHECK(knee_max < p.limits.knee + one_deg);
  CHECK(knee_min > -one_deg);
}

TEST_CASE("RobotModel::calcQDot gives Simbody's N(q) u bit for bit") {
  const RobotModel m(defaultParams());
  SimTK::State s = m.makeInitialState();
  const int nq = s.getNQ(), nu = s.getNU();
  REQUIRE(nq > nu);  // an unused q slot is part of what is compared
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.4, 1.4), rate(-20.0, 20.0);
  for (int trial = 0; trial < 200; ++trial) {
    SimTK::Vector& y = s.updY();
    for (int i = 0; i < nq; ++i) y[i] = angle(rng);  // the trunk's pitch within +-80 deg
    m.system().realize(s, SimTK::Stage::Position);
    SimTK::Vector u(nu), expected, got(nq);
    for (int i = 0; i < nu; ++i) u[i] = rate(rng);
    m.matter().multiplyByN(s, false, u, expected);
    m.calcQDot(s, &u[0], &got[0]);
    REQUIRE(expected.size() == nq);
    for (int i = 0; i < nq; ++i) {
      INFO("trial " << trial << ", q " << i);
      // the same bits (not close values, and -0 is not +0)
      REQUIRE(std::memcmp(&got[i], &expected[i], sizeof(double)) == 0);
    }
  }
}

TEST_CASE("the feet's kinematics follow the state: the same bits as the feet's own transforms") {
  const RobotModel m(defaultParams());
  SimTK::State s = m.makeInitialState();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-0.5, 0.5), rate(-3.0, 3.0);
  for (int trial = 0; trial < 20; ++trial) {
    // a new q and u each time: the cached kinematics of the state before must not be returned
    for (int i = 0; i < s.getNQ(); ++i) s.updQ()[i] = angle(rng);
    for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = rate(rng);
    m.system().realize(s, SimTK::Stage::Velocity);
    const FeetKinematics& feet = m.forces().getFeetKinematics(s);
    // the anchors' update (a Dynamics-stage variable) keeps them valid: the same object
    m.forces().updateAnchors(s);
    CHECK(&m.forces().getFeetKinematics(s) == &feet);
    for (int side : {kLeft, kRight}) {
      const SimTK::Transform& X = m.foot(side).getBodyTransform(s);
      const SimTK::SpatialVec& V = m.foot(side).getBodyVelocity(s);
      for (int i = 0; i < 4; ++i) {
        const SimTK::Vec3 p = X * m.soleCorners()[i];
        const SimTK::Vec3 v = m.foot(side).findStationVelocityInGround(s, m.soleCorners()[i]);
        INFO("trial " << trial << ", side " << side << ", corner " << i);
        CHECK(std::memcmp(&feet[side].p[i], &p, sizeof p) == 0);  // what the sole height reads
        CHECK((feet[side].v[i] - v).norm() < 1e-12);
        CHECK((feet[side].V[1] - V[1]).norm() == 0.0);
      }
    }
  }
}
