// C2's entrainment measures on made-up signals: the NO's crossings interpolated between
// samples, the period and the touchdown phase each settling at the step where they should, a
// phase near 0 and 1 taken modulo 1, and a CPG that runs at its own period not locked.
#include <catch2/catch.hpp>
#include <cmath>

#include "gait/entrainment.hpp"

using namespace cpgwalk;

namespace {

// touchdowns every half period T/2 from t0, alternating feet, `late` s late for the first `n`
GaitSummary madeUpGait(double T, double t0, double t_end, int n = 0, double late = 0.0) {
  GaitSummary g;
  for (int k = 0; t0 + k * T / 2 < t_end; ++k)
    g.touchdowns.push_back({t0 + k * T / 2 + (k < n ? late : 0.0), k % 2, k >= 2 ? T : 0.0});
  g.stride_period_s = T;
  g.entrainment_step = 3;
  return g;
}

std::vector<double> crossings(double T, double t0, double t_end) {
  std::vector<double> c;
  for (double t = t0; t < t_end; t += T) c.push_back(t);
  return c;
}

const EntrainmentOptions kTol{0.02, 0.02};

}  // namespace

TEST_CASE("upward zero crossings are interpolated between samples") {
  std::vector<double> t, x;
  for (int k = 0; k <= 2000; ++k) {  // 5 ms samples of a 0.637 s sine, phase-shifted
    t.push_back(0.005 * k);
    x.push_back(std::sin(2 * M_PI * (t.back() - 0.1) / 0.637));
  }
  const std::vector<double> up = calcUpCrossings(t, x);
  REQUIRE(up.size() >= 14);
  for (size_t i = 0; i < up.size(); ++i) CHECK(up[i] == Approx(0.1 + 0.637 * i).margin(1e-4));
}

TEST_CASE("a CPG locked from the start is entrained from step 1 or 2") {
  const GaitSummary g = madeUpGait(0.6, 0.3, 20.0);
  const Entrainment e = calcEntrainment(crossings(0.6, 0.15, 20.0), g, 20.0, kTol);
  CHECK(e.locked);
  CHECK(e.no_period == Approx(0.6));
  CHECK(e.no_step == 1);
  CHECK(e.phase_step == 1);
  CHECK(e.phase[0] == Approx(0.25));
  CHECK(e.phase[1] == Approx(0.75));
  CHECK(e.phase_scatter == Approx(0.0).margin(1e-9));
}

TEST_CASE("late touchdowns settle the phase at the first step within the tolerance") {
  // 0.05 s = 0.083 cycle late for the first 6 touchdowns: settled from step 7
  const Entrainment e =
      calcEntrainment(crossings(0.6, 0.15, 20.0), madeUpGait(0.6, 0.3, 20.0, 6, 0.05), 20.0, kTol);
  CHECK(e.phase_step == 7);
  // 0.01 s = 0.017 cycle late: within 0.02, not within 0.015
  const GaitSummary slight = madeUpGait(0.6, 0.3, 20.0, 6, 0.01);
  CHECK(calcEntrainment(crossings(0.6, 0.15, 20.0), slight, 20.0, kTol).phase_step == 1);
  CHECK(calcEntrainment(crossings(0.6, 0.15, 20.0), slight, 20.0, {0.02, 0.015}).phase_step == 7);
}

TEST_CASE("a touchdown phase near 0 and 1 is compared modulo 1") {
  // the left foot touches down just before the NO's crossings, alternately 0.995 and 0.005
  GaitSummary g = madeUpGait(0.6, 0.6 - 0.003, 20.0);
  for (size_t k = 0; k < g.touchdowns.size(); k += 4) g.touchdowns[k].t += 0.006;
  const Entrainment e = calcEntrainment(crossings(0.6, 0.0, 20.0), g, 20.0, kTol);
  CHECK((e.phase[0] < 0.01 || e.phase[0] > 0.99));
  CHECK(e.phase_scatter < 0.011);
  CHECK(e.phase_step == 1);
}

TEST_CASE("a NO whose first cycles are long settles later - one at its own period is not locked") {
  std::vector<double> c = crossings(0.6, 0.2, 20.0);
  for (size_t i = 0; i < c.size(); ++i) c[i] += 0.03 * std::min<double>(double(i), 5.0);
  const GaitSummary g = madeUpGait(0.6, 0.3, 20.0);
  const Entrainment e = calcEntrainment(c, g, 20.0, kTol);
  CHECK(e.no_cycle == 5);      // cycles 0-4 are 5 % long
  CHECK(e.no_step == 1 + 11);  // touchdowns every 0.3 s from 0.3 s before c_5 = 3.35 s
  const Entrainment own = calcEntrainment(crossings(0.878, 0.15, 20.0), g, 20.0, kTol);
  CHECK_FALSE(own.locked);
  CHECK(own.no_period == Approx(0.878));
}

TEST_CASE("too short a walk has no entrainment") {
  const Entrainment e =
      calcEntrainment(crossings(0.6, 0.15, 1.0), madeUpGait(0.6, 0.3, 1.0), 1.0, kTol);
  CHECK(e.no_step == -1);
  CHECK(e.phase_step == -1);
  CHECK_FALSE(e.locked);
}
