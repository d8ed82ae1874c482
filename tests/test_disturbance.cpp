// The disturbances of the maps: a push on the trunk and an inclined ground.
#include <catch2/catch.hpp>
#include <cmath>

#include "contact/ground.hpp"
#include "robot/forces.hpp"
#include "robot/model.hpp"
#include "sim/integrator.hpp"
#include "sim/walker.hpp"

using namespace cpgwalk;

namespace {

// the robot's linear momentum [N s]
SimTK::Vec3 calcMomentum(const RobotModel& m, const SimTK::State& s) {
  return m.calcTotalMass() * m.matter().calcSystemMassCenterVelocityInGround(s);
}

}  // namespace

TEST_CASE("a push changes the airborne robot's momentum by its impulse") {
  Params p = defaultParams();
  p.sim.integrator = Integrator::kRkMerson;
  p.sim.accuracy = 1e-7;
  const RobotModel m(p);
  SimTK::State s = m.makeInitialState();
  m.forces().setSwitches(s, {true, false, false, false});  // gravity only: in the air
  m.matter().getMobilizedBody(m.joint(kLHipPitch).body).setOneU(s, 1, 2.0);  // legs swinging
  m.system().realize(s, SimTK::Stage::Velocity);
  const SimTK::Vec3 p0 = calcMomentum(m, s), force(80.0, -30.0, 0.0);
  RobotIntegrator integ(m, p.sim);
  integ.initialize(s);
  const int push = std::lround(0.05 / p.sim.ts);  // 50 ms
  for (int k = 1; k <= 2 * push; ++k) {
    m.forces().setTrunkForce(s, k <= push ? force : SimTK::Vec3(0.0));
    integ.advance(s, k * p.sim.ts);
  }
  const SimTK::Vec3 dp = calcMomentum(m, s) - p0, impulse = 0.05 * force;
  INFO("momentum change " << dp << " N s, impulse " << impulse << " N s");
  // 0.1 %: rkmerson's error at accuracy 1e-7 over the 0.1 s, far below it; a push one sample
  // too long or too short would be off by 1 %
  CHECK(dp[0] == Approx(impulse[0]).epsilon(1e-3));
  CHECK(dp[1] == Approx(impulse[1]).epsilon(1e-3));
  // vertically only gravity: -M g t
  CHECK(dp[2] == Approx(-m.calcTotalMass() * p.sim.gravity * 0.1).epsilon(1e-3));
}

TEST_CASE("on a 5 deg slope the standing robot's ground force leans by 5 deg") {
  Params p = defaultParams();
  p.ground.slope = 5.0 * M_PI / 180;
  // straight legs, ankles plantarflexed by the slope: flat on it, the body is upright in the
  // world and its weight stays over the soles
  p.init.hip_pitch = p.init.knee = 0.0;
  p.init.ankle_pitch = p.ground.slope;
  const RobotModel m(p);
  SimTK::State s = m.makeInitialState();
  for (int j = 0; j < kNumJoints; ++j)  // a rigid robot: it stands without control
    m.matter().getMobilizedBody(m.joint(j).body).lock(s, SimTK::Motion::Velocity);
  m.system().realize(s, SimTK::Stage::Velocity);
  RobotIntegrator integ(m, p.sim);
  integ.initialize(s);
  REQUIRE_FALSE(m.forces().getAnchors(s).on[kLeft][0]);     // no anchor before the first touchdown
  for (int k = 1; k <= std::lround(8.0 / p.sim.ts); ++k) {  // 8 s: it rocks on heels and toes first
    integ.advance(s, k * p.sim.ts);
    m.forces().updateAnchors(s);
  }
  SimTK::Vec3 f(0.0);
  for (int side : {kLeft, kRight}) f += m.forces().calcFootContact(s, side).force;
  const double weight = m.calcTotalMass() * p.sim.gravity;
  INFO("ground force " << f << " N, weight " << weight << " N");
  // the tangential force holds the robot up the slope: f_x / f_n = tan(5 deg); 1 % for the
  // rocking left after 8 s (a 4 or 6 deg slope would be off by 20 %), 0.5 % on the weight
  CHECK(f[0] / f[2] == Approx(std::tan(p.ground.slope)).epsilon(0.01));
  CHECK(f.norm() == Approx(weight).epsilon(0.005));
  CHECK(std::fabs(f[1]) < 1e-3 * weight);  // no sideways force on a level, symmetric stance
}

TEST_CASE("the walk applies its push over the samples of its window, and only there") {
  const Params p = defaultParams();
  auto walk = [&](double force, double seconds = 0.05) {
    Walker w(p);
    WalkOptions o(p);
    o.duration = 1.0;
    o.log_every = p.sim.ts;
    o.push = {0.5, seconds, SimTK::Vec3(0.0, force, 0.0)};  // 50 ms sideways from 0.5 s
    return w.run(o).samples;
  };
  const auto quiet = walk(0.0), pushed = walk(40.0), longer = walk(40.0, 0.1);
  REQUIRE(quiet.size() == pushed.size());
  size_t first = quiet.size();  // the first sample that differs
  for (size_t k = 0; k < quiet.size() && first == quiet.size(); ++k)
    if (pushed[k].y != quiet[k].y || pushed[k].x != quiet[k].x) first = k;
  REQUIRE(first < quiet.size());  // the push moved the robot at all
  // the force acts from the sample at 0.5 s on, so the state differs from the next sample
  CHECK(quiet[first].t == Approx(0.5 + p.sim.ts).margin(1e-9));
  // 2 N s to the left gives the 2.8 kg robot 0.7 m/s; the feet hold it back, but after 0.45 s
  // it stands more than 1 cm further left
  CHECK(pushed.back().y - quiet.back().y > 0.01);
  // and it ends with its window: a 100 ms push is the 50 ms one until the sample at 0.55 s, and
  // another from the next sample on
  const size_t end = std::lround(0.55 / p.sim.ts);
  REQUIRE(longer.size() > end + 1);
  for (size_t k = 0; k <= end; ++k) REQUIRE(longer[k].y == pushed[k].y);
  CHECK(longer[end + 1].y != pushed[end + 1].y);
}
