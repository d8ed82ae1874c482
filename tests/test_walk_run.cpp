// The walk's step API: one sample per step, the run state as one vector, and resuming from it.
#include <catch2/catch.hpp>

#include "sim/walk_run.hpp"
#include "sim/walker.hpp"

using namespace cpgwalk;

namespace {

// the run's state after n steps from standing
std::vector<double> stateAfter(WalkRun& run, long n) {
  for (long k = 0; k < n; ++k) REQUIRE(run.step());
  return run.calcStateVector();
}

}  // namespace

TEST_CASE("stepping a WalkRun is the Walker's walk, sample for sample") {
  const Params p = defaultParams();
  Walker w(p);
  WalkOptions o(p);
  o.duration = 1.0;
  const WalkRecord r = w.run(o);
  REQUIRE(r.outcome == Outcome::kCompleted);
  WalkRun run(w.model(), {});
  for (const GaitSample& g : r.samples) {
    const WalkSample& ws = run.sample();
    REQUIRE(ws.t == g.t);
    REQUIRE(ws.pose.p[0] == g.x);  // bit for bit
    REQUIRE(ws.robot.fn == g.fn);
    run.advance();
  }
}

TEST_CASE("setStateVector(calcStateVector()) resumes a walk bit-identically") {
  const Params p = defaultParams();
  const RobotModel m(p);
  const long half = std::lround(0.7 / p.sim.ts);  // in the first steps: feet on the ground
  WalkRun straight(m, {});
  const std::vector<double> mid = stateAfter(straight, half);
  const std::vector<double> end = stateAfter(straight, half);

  // the state at mid carries the friction anchors and the CPG, not only q and u
  const std::vector<std::string> names = straight.getStateNames();
  REQUIRE(names.size() == mid.size());
  int anchored = 0;
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i].rfind("anchored_", 0) == 0) anchored += mid[i] != 0.0;
  CHECK(anchored > 0);

  WalkRun resumed(m, {});
  resumed.setSampleIndex(half);
  resumed.setStateVector(mid);
  CHECK(resumed.calcStateVector() == mid);
  CHECK(stateAfter(resumed, half) == end);

  // and the test can fail: moving the anchors or the CPG by a hair changes where the walk goes
  for (const std::string prefix : {"anchor_", "cpg_lh_ue"}) {
    std::vector<double> moved = mid;
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i].rfind(prefix, 0) == 0 && names[i].rfind("anchored_", 0) != 0) moved[i] += 1e-6;
    WalkRun other(m, {});
    other.setSampleIndex(half);
    other.setStateVector(moved);
    INFO(prefix);
    CHECK(stateAfter(other, half) != end);
  }
}

TEST_CASE("a wrong-sized run state is refused") {
  const RobotModel m(defaultParams());
  WalkRun run(m, {});
  std::vector<double> x = run.calcStateVector();
  x.pop_back();
  CHECK_THROWS_AS(run.setStateVector(x), std::invalid_argument);
}

TEST_CASE("calcSample reads the run without changing it - the control updates once a sample") {
  const Params p = defaultParams();
  const RobotModel m(p);
  WalkRun run(m, {});
  REQUIRE(stateAfter(run, 400).size() > 0);  // 0.2 s in: moving, feet loaded
  const std::vector<double> before = run.calcStateVector();
  const WalkSample a = run.calcSample(), b = run.calcSample();
  CHECK(run.calcStateVector() == before);  // two reads changed nothing
  CHECK(a.robot.q == b.robot.q);
  CHECK(a.robot.fn == b.robot.fn);
  CHECK(a.out.tau == Controller::Output{}.tau);  // no control decided by a read
  // sample() controls once: a second call returns the first result, the CPG advanced once
  const WalkSample& s1 = run.sample();
  const std::vector<double> after_one = run.calcStateVector();
  CHECK(after_one != before);  // the CPG and the held torques moved
  const HeldTorques tau = s1.out.tau;
  CHECK(run.sample().out.tau == tau);
  CHECK(run.calcStateVector() == after_one);
  WalkSample again = run.calcSample();
  CHECK_THROWS_WITH(run.updateControl(again), Catch::Contains("twice"));
  // after advance() the next sample is controlled again
  run.advance();
  WalkSample next = run.calcSample();
  run.updateControl(next);
  CHECK(run.calcStateVector() != after_one);
}

TEST_CASE("one model, many runs: a run leaves nothing in the model, its timer is its own") {
  const Params p = defaultParams();
  const RobotModel m(p);
  const long n = 1000;  // 0.5 s
  std::vector<double> first;
  {
    WalkRun run(m, {ForceSwitches{}, true, true, {}});  // timed: the force timer is the run's
    first = stateAfter(run, n);
    CHECK(run.getForceSeconds() > 0);
  }
  // a second run on the same model after the first, and one interleaved with a third
  WalkRun a(m, {}), b(m, {});
  for (long k = 0; k < n; ++k) {
    REQUIRE(a.step());
    REQUIRE(b.step());
  }
  CHECK(a.calcStateVector() == first);
  CHECK(b.calcStateVector() == first);
  CHECK(a.getForceSeconds() == 0);  // untimed runs time nothing
  // Simbody 3.7 does not realize two States of one System at once safely: two such runs on two
  // threads end elsewhere than one run alone (measured), so parallel jobs build a model each
}
