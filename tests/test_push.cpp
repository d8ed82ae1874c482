// The push-recovery classifier (analysis/push.hpp) on made-up touchdowns, and the walk maps'
// rows (analysis/walk_maps.hpp) on a short walk.
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/push.hpp"
#include "analysis/walk_maps.hpp"

using namespace cpgwalk;

namespace {

// touchdowns of alternating feet every half stride from t0, stride periods from `period(k)`
template <class F>
std::vector<Touchdown> makeTouchdowns(double t0, int n, F period) {
  std::vector<Touchdown> td;
  double t = t0;
  for (int k = 0; k < n; ++k) {
    const double s = period(k);
    t += 0.5 * s;
    td.push_back({t, k % 2, s});
  }
  return td;
}

}  // namespace

TEST_CASE("a pushed walk back on its stride within the window recovers, when it came back") {
  const double ref = 0.88, t_push = 10.0;
  // four disturbed strides (5 % off), then on the reference: back at the fifth touchdown
  const auto td = makeTouchdowns(t_push, 30, [&](int k) { return k < 4 ? 1.05 * ref : ref; });
  const PushOutcome o = classifyPushedWalk(td, true, 40.0, t_push, ref);
  CHECK(o.code == kPushRecovers);
  CHECK(o.word == "recovers");
  CHECK(o.recovered_after_s == Approx(td[4].t - t_push));
  CHECK(std::isnan(o.fall_after_s));
}

TEST_CASE("a walk that settles too late, or on another stride, walks on") {
  const double ref = 0.88, t_push = 10.0;
  // back only at the 21st touchdown, 10.5 reference strides after the push: past the window
  const auto late = makeTouchdowns(t_push, 40, [&](int k) { return k < 20 ? 1.05 * ref : ref; });
  CHECK(late[20].t > t_push + kRecoverStrides * ref);
  CHECK(classifyPushedWalk(late, true, 50.0, t_push, ref).code == kPushWalksOn);
  // a new limit cycle 2 % off the reference: never within the 1 % tolerance
  const auto other = makeTouchdowns(t_push, 30, [&](int) { return 1.02 * ref; });
  const PushOutcome o = classifyPushedWalk(other, true, 40.0, t_push, ref);
  CHECK(o.code == kPushWalksOn);
  CHECK(o.word == "walks-on");
  CHECK(std::isnan(o.recovered_after_s));
  // back, then off again at the end: not recovered (every later stride must stay within)
  const auto relapse =
      makeTouchdowns(t_push, 30, [&](int k) { return k < 2 || k > 25 ? 1.05 * ref : ref; });
  CHECK(classifyPushedWalk(relapse, true, 40.0, t_push, ref).code == kPushWalksOn);
}

TEST_CASE("a pushed walk that fell falls, with the time from the push") {
  const auto td = makeTouchdowns(10.0, 3, [](int) { return 0.88; });
  const PushOutcome o = classifyPushedWalk(td, false, 11.25, 10.0, 0.88);
  CHECK(o.code == kPushFalls);
  CHECK(o.word == "falls");
  CHECK(o.fall_after_s == Approx(1.25));
  // the touchdowns before the push do not count
  const auto before = makeTouchdowns(0.0, 10, [](int) { return 0.88; });
  CHECK(classifyPushedWalk(before, true, 20.0, 10.0, 0.88).code == kPushWalksOn);
}

TEST_CASE("the push map's cells: three directions x phases x impulses") {
  PushMap pm;
  CHECK(pm.cellCount() == 3 * 12 * 10);
  CHECK(getPushDirections()[2].unit[1] == 1.0);  // sideways is to the left (+y)
  CHECK(getPushColumns().size() == 12);
}

TEST_CASE("a walk map's row is its axis values, indices and the judged walk's measures") {
  const Params p = defaultParams();
  const std::vector<WalkMap> maps = makeWalkMaps(p, true);
  const WalkMap* friction = nullptr;
  for (const auto& m : maps)
    if (m.name == "friction") friction = &m;
  REQUIRE(friction);
  REQUIRE(cellCount(*friction) == 2);  // quick: 0.3 and 3
  const auto cols = walkMapColumns(*friction);
  REQUIRE(cols.size() == 3 + getWalkMapMeasures().size());
  const auto row = calcWalkMapRow(*friction, p, 1.0, 1);
  REQUIRE(row.size() == cols.size());
  CHECK(row[0] == "3");  // mu = 3
  CHECK(row[1] == "1");  // ia
  // a 1 s walk completes but does not walk (too few stances): code 1
  CHECK(row[3] == "completes");
  CHECK(row[4] == "1");
  CHECK(row[5] == "1");  // t_end_s
}
