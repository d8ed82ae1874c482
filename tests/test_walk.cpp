// The closed loop: the robot walks with the parameter file, deterministically, and its gait
// does not depend on the sample time or the integrator's step.
#include <catch2/catch.hpp>
#include <cmath>

#include "gait/criteria.hpp"
#include "sim/walker.hpp"

using namespace cpgwalk;

namespace {

WalkResult walk(const Params& p, double duration, double log_every = 0.005) {
  Walker w(p);
  WalkOptions o;
  o.duration = duration;
  o.log_every = log_every;
  return w.run(o);
}

}  // namespace

TEST_CASE("with the parameter file the robot walks for 60 s") {
  const WalkResult r = walk(Params{}, 60.0, 1.0);
  const auto& g = r.gait;
  INFO(r.summaryJson());
  const WalkVerdict v = calcWalkVerdict(g, r.outcome == Outcome::kCompleted);
  CHECK(v.completed);
  for (const auto& c : v.checks) {  // every criterion of gait/criteria.hpp
    INFO(c.text);
    CHECK(c.pass);
  }
  CHECK(g.steps > 20);   // a walk, not a lean: the CPG's rhythm gives about 3 steps per second
}

TEST_CASE("two walks give identical bytes") {
  const Params p;
  CHECK(walk(p, 2.0).log.str() == walk(p, 2.0).log.str());
}

TEST_CASE("halving Ts or a 10x finer integrator step changes speed and stride by < 1 %") {
  const double duration = 24.0;
  const WalkResult base = walk(Params{}, duration, 1.0);
  REQUIRE(base.outcome == Outcome::kCompleted);
  Params half;
  half.sim.ts = half.sim.cpg_dt = 0.00025;
  Params fine;
  fine.sim.substeps = 10;
  for (const Params* p : {&half, &fine}) {
    const WalkResult r = walk(*p, duration, 1.0);
    INFO("ts " << p->sim.ts << " s, substeps " << p->sim.substeps << ": speed " << r.gait.speed_mps
               << " vs " << base.gait.speed_mps << " m/s, stride " << r.gait.stride_period_s
               << " vs " << base.gait.stride_period_s << " s");
    REQUIRE(r.outcome == Outcome::kCompleted);
    CHECK(r.gait.speed_mps == Approx(base.gait.speed_mps).epsilon(0.01));
    CHECK(r.gait.stride_period_s == Approx(base.gait.stride_period_s).epsilon(0.01));
  }
}

TEST_CASE("the literal output scale falls, and the fall is a result with a complete log") {
  Params p;
  p.torque.output_scale = 1.0;  // eqs. 8-9 as printed
  const WalkResult r = walk(p, 10.0, p.sim.ts);
  CHECK(r.outcome == Outcome::kFell);
  CHECK(r.t_end < 10.0);
  CHECK_FALSE(r.reason.empty());
  // the log runs up to the fall, one row per sample
  CHECK(r.log.rows() == size_t(std::lround(r.t_end / p.sim.ts)) + 1);
}

TEST_CASE("the parameter file's walk meets the criteria at every friction of the robustness check") {
  const WalkCriteria c;
  WalkCriteria robust = c;
  robust.max_slide_ratio = c.robust_slide_ratio;  // <= 10 % of the stride away from mu = 1
  for (double mu : c.robust_mu) {
    Params p;
    p.ground.mu = mu;
    const WalkResult r = walk(p, c.robust_duration_s, 1.0);
    const WalkVerdict v = calcWalkVerdict(r.gait, r.outcome == Outcome::kCompleted, robust);
    INFO("mu = " << mu << ": " << outcomeName(r.outcome) << " at " << r.t_end << " s");
    CHECK(v.completed);
    for (const auto& k : v.checks) {
      INFO(k.text);
      CHECK(k.pass);
    }
  }
}
