// Footfall measures on synthetic traces (the planted-walk criteria): exact touchdowns, stance
// counts, hops, scuffs, slide and clearance; and the walking criteria rejecting a skate, a shuffle,
// a hop.

#include <catch2/catch.hpp>

#include "gait/criteria.hpp"
#include "gait/footfall.hpp"
#include "gait/gait.hpp"
#include "made_up_gait.hpp"
#include "params/params.hpp"

using namespace cpgwalk;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kDt = 0.0005;  // the loop's sample time [s]

// One foot (the left) over time: loaded with 20 N where `loaded(t)`, its lowest sole corner at
// `height(t)` when not loaded, sliding at `slip(t)`; the right foot stays in the air.
template <class L, class H, class S>
std::vector<GaitSample> makeTrace(double duration, L loaded, H height, S slip) {
  std::vector<GaitSample> out;
  double slide = 0.0;
  for (long k = 0; k * kDt <= duration + 1e-12; ++k) {
    const double t = k * kDt;
    GaitSample s{};
    s.t = t;
    s.x = 0.2 * t;
    s.fn = {loaded(t) ? 20.0 : 0.0, 0.0};
    s.slip = {loaded(t) ? slip(t) : 0.0, 0.0};
    s.sole_z = {loaded(t) ? -1e-4 : height(t), 0.05};
    s.foot_x = {0.1 * std::floor(t / 0.6), 0.0};  // one stride of 0.1 m per 0.6 s
    if (k > 0) slide += s.slip[0] * kDt;          // the walker's running integral
    s.slide = {slide, 0.0};
    out.push_back(s);
  }
  return out;
}

// a stance from 0.1 to 0.4 s in every 0.6 s period; swing apex 20 mm
bool cleanLoaded(double t) {
  const double ph = std::fmod(t, 0.6);
  return ph >= 0.1 && ph < 0.4;
}
double swingHeight(double t) {
  const double ph = std::fmod(t, 0.6);  // swing from 0.4 to 0.7 (= 0.1 of the next period)
  const double u = ph >= 0.4 ? (ph - 0.4) / 0.3 : (ph + 0.2) / 0.3;
  return 0.02 * std::sin(M_PI * u);
}
double noSlip(double) {
  return 0.0;
}

// the parameter file's thresholds (contact 1 N, bounce 80 ms, scuff 50 ms, hop 10 ms)
FootfallOptions options() {
  return calcGaitOptions(defaultParams()).footfall;
}

}  // namespace

TEST_CASE("a clean stance: one contact, exact touchdown, no slide, clearance of the apex") {
  const auto tr = makeTrace(3.0, cleanLoaded, swingHeight, noSlip);
  const FootGait g = calcFootGait(tr, 0, options());
  REQUIRE(g.stances.size() == 5);  // 0.1, 0.7, 1.3, 1.9, 2.5
  CHECK_THAT(g.stances[1].t_on, WithinAbs(0.7, 1e-9));
  CHECK_THAT(g.stances[1].t_off, WithinAbs(1.0 - kDt, 1e-9));
  for (const auto& st : g.stances) {
    CHECK(st.contacts == 1);
    CHECK(st.hops == 0);
    CHECK(st.slide == 0.0);
    CHECK_FALSE(st.scuff);
  }
  REQUIRE(g.swings.size() == 4);
  CHECK_THAT(g.swings[0].clearance, WithinAbs(0.02, 1e-6));
  CHECK_THAT(g.swings[0].t_on - g.swings[0].t_off, WithinAbs(0.3 + kDt, 1e-9));
}

TEST_CASE("a 40 ms bounce inside a stance is counted as a hop, not hidden") {
  auto bounce = [](double t) {
    const double ph = std::fmod(t, 0.6);
    return cleanLoaded(t) && !(ph >= 0.2 && ph < 0.24);
  };
  const FootGait g = calcFootGait(makeTrace(3.0, bounce, swingHeight, noSlip), 0, options());
  REQUIRE(g.stances.size() == 5);  // the bounce does not split the stance
  for (const auto& st : g.stances) {
    CHECK(st.contacts == 2);
    CHECK(st.hops == 1);
    CHECK_THAT(st.longest_gap, WithinAbs(0.04, kDt));
  }
  std::array<FootGait, 2> feet{g, {}};
  const FootfallSummary s = calcFootfallSummary(feet, 0.0);
  CHECK(s.hops == 5);
  CHECK(s.max_contacts == 2);
}

TEST_CASE("a 30 ms scuff in the swing is a scuff, not a step, and the swing is still one") {
  auto scuff = [](double t) {
    const double ph = std::fmod(t, 0.6);
    return cleanLoaded(t) || (ph >= 0.5 && ph < 0.53);
  };
  const FootGait g = calcFootGait(makeTrace(3.0, scuff, swingHeight, noSlip), 0, options());
  int steps = 0, scuffs = 0;
  for (const auto& st : g.stances) (st.scuff ? scuffs : steps) += 1;
  CHECK(steps == 5);
  CHECK(scuffs == 5);
  REQUIRE(g.swings.size() == 4);
  CHECK(g.swings[0].scuffs == 1);
  std::array<FootGait, 2> feet{g, {}};
  CHECK(calcFootfallSummary(feet, 0.0).scuffs == 5);
}

TEST_CASE("a slide: the loaded slip speed integrated over the stance") {
  auto slip = [](double t) { return std::fmod(t, 0.6) < 0.2 ? 0.1 : 0.0; };  // 0.1 s at 0.1 m/s
  const FootGait g = calcFootGait(makeTrace(3.0, cleanLoaded, swingHeight, slip), 0, options());
  REQUIRE(g.stances.size() == 5);
  CHECK_THAT(g.stances[2].slide, WithinAbs(0.01, 2 * kDt * 0.1));
  CHECK_THAT(g.stances[2].peak_slip_speed, WithinAbs(0.1, 1e-12));
}

TEST_CASE("footfall summary: stride length, duty factor and percentiles") {
  const auto tr = makeTrace(6.0, cleanLoaded, swingHeight, noSlip);
  std::array<FootGait, 2> feet{calcFootGait(tr, 0, options()), {}};
  const FootfallSummary s = calcFootfallSummary(feet, 0.0);
  CHECK(s.stances == 10);
  CHECK_THAT(s.stride_length, WithinAbs(0.1, 1e-12));
  // stance 0.3 s less one sample, swing 0.3 s plus one: 0.5 within a sample's share
  CHECK_THAT(s.duty_factor, WithinAbs(0.3 / 0.6, 2 * kDt / 0.6));
  CHECK_THAT(s.clearance_p10, WithinAbs(0.02, 1e-6));
}

namespace {

// a gait summary that meets every criterion; the tests below break one thing at a time
GaitSummary goodGait() {
  return makePlantedGait();
}

}  // namespace

// the parameter file's criteria
const WalkCriteria kCrit = defaultParams().criteria;

TEST_CASE("the walking criteria reject a skate, a shuffle and a hop") {
  REQUIRE(calcWalkVerdict(goodGait(), true, kCrit).walks());
  GaitSummary skate = goodGait();  // moves by sliding its loaded feet
  skate.footfall.slide_p90 = 0.03;
  CHECK(calcWalkVerdict(skate, true, kCrit).failed() == "slide");
  GaitSummary shuffle = goodGait();  // never lifts its feet
  shuffle.footfall.clearance_p10 = 0.004;
  CHECK(calcWalkVerdict(shuffle, true, kCrit).failed() == "clearance");
  GaitSummary rock = goodGait();  // rocks heel-toe-heel, airborne inside each stance
  rock.footfall.hops = 60;
  CHECK(calcWalkVerdict(rock, true, kCrit).failed() == "planted");
  GaitSummary hop = goodGait();  // both feet off the ground
  hop.flight_fraction = 0.2;
  CHECK(calcWalkVerdict(hop, true, kCrit).failed() == "flight");
  CHECK(calcWalkVerdict(goodGait(), false, kCrit).failed() == "completed");
  GaitSummary standing = goodGait();
  standing.speed_mps = 0.0;
  standing.footfall = {};
  standing.footfall.stride_length = NAN;
  CHECK_FALSE(calcWalkVerdict(standing, true, kCrit).walks());
  CHECK_THAT(calcWalkVerdict(standing, true, kCrit).failed(), Catch::Contains("stances"));
}

TEST_CASE("the search score orders falls, completed misses and walks") {
  const double fell = calcWalkScore(goodGait(), false, 5.0, 20.0, kCrit);
  GaitSummary skate = goodGait();
  skate.footfall.slide_p90 = 0.03;
  const double miss = calcWalkScore(skate, true, 20.0, 20.0, kCrit);
  const double walk = calcWalkScore(goodGait(), true, 20.0, 20.0, kCrit);
  CHECK_THAT(fell, WithinAbs(0.25, 1e-12));
  CHECK(miss > 1.0);
  CHECK(miss < 2.0);
  CHECK(walk >= 2.0);
}

TEST_CASE(
    "a walk at the file's friction is judged by the criteria, at a robustness one by the "
    "robust ones") {
  const Params file = defaultParams();
  const WalkCriteria& c = file.criteria;
  REQUIRE(c.robust_slide_ratio != c.max_slide_ratio);  // else the check below tells nothing
  CHECK(calcJudgingCriteria(file).max_slide_ratio == c.max_slide_ratio);
  int robust = 0;
  for (double mu : c.robust_mu) {
    Params p = file;
    p.ground.mu = mu;
    const bool other = mu != file.ground.mu;
    CHECK(isRobustnessFriction(p) == other);
    CHECK(calcJudgingCriteria(p).max_slide_ratio ==
          (other ? c.robust_slide_ratio : c.max_slide_ratio));
    robust += other;
  }
  CHECK(robust == 3);
  // a friction that is not a robustness friction: the file's criteria
  Params far = file;
  far.ground.mu = 3.0;
  CHECK(calcJudgingCriteria(far).max_slide_ratio == c.max_slide_ratio);
  // the rule reads p's robustness frictions: moved off mu, it judges mu by the file's criteria
  Params moved = file;
  moved.ground.mu = c.robust_mu[0] == file.ground.mu ? c.robust_mu[1] : c.robust_mu[0];
  moved.criteria.robust_mu.fill(file.ground.mu);
  CHECK(calcJudgingCriteria(moved).max_slide_ratio == c.max_slide_ratio);
}
