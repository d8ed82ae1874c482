// The CPG on its own: Matsuoka's conditions, the network's phase relations, numerics.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <thread>

#include "cpg/analysis.hpp"
#include "cpg/network.hpp"
#include "files/output.hpp"

using namespace cpgwalk;

namespace {

CpgParams oscillatorAt(double ratio, double w_ef) {
  CpgParams p = isolateOscillators(defaultParams().cpg);
  p.tau_adapt = ratio * p.tau;
  p.w_ef = w_ef;
  return p;
}

double amplitudeOf(const CpgParams& p) {
  return measureOscillation(p, kLeftHip, 30.0, 20.0, 1e-3).amplitude;
}

}  // namespace

TEST_CASE("an isolated NO oscillates inside Matsuoka's region and comes to rest outside") {
  // points kept at least 0.3 in w_ef from the analytic boundary, where the decay is fast
  // (inside, the amplitude at u0 = 5 is about 1-3; outside, it decays below 1e-3 in 20 s)
  struct Point {
    double ratio, w_ef;
    bool inside;
  };
  const Point points[] = {{1.5, 2.0, true},  {3.0, 3.0, true},  {2.0, 2.5, true}, {0.5, 2.0, false},
                          {2.0, 1.2, false}, {2.0, 4.5, false}, {0.8, 2.0, false}};
  for (const auto& pt : points) {
    const CpgParams p = oscillatorAt(pt.ratio, pt.w_ef);
    REQUIRE(calcMatsuokaRegion(p.w_ef, p.beta, p.tau, p.tau_adapt).inside == pt.inside);
    const double amp = amplitudeOf(p);
    INFO("tau'/tau = " << pt.ratio << ", w_ef = " << pt.w_ef << ", amplitude " << amp);
    if (pt.inside)
      CHECK(amp > 0.5);
    else
      CHECK(amp < 1e-3);
  }
}

TEST_CASE("Table II under reading A satisfies Matsuoka's condition, the literal order does not") {
  const CpgParams a = defaultParams().cpg;  // tau = 0.10, tau' = 0.15
  CHECK(calcMatsuokaRegion(a.w_ef, a.beta, a.tau, a.tau_adapt).inside);
  CHECK_FALSE(calcMatsuokaRegion(a.w_ef, a.beta, a.tau_adapt, a.tau).inside);
}

TEST_CASE("Matsuoka's 2011 frequency approximation is close to the simulated period") {
  const CpgParams p = isolateOscillators(defaultParams().cpg);
  const auto s = measureOscillation(p, kLeftHip, 20.0, 10.0, 5e-4);
  const double approx = 2 * M_PI / calcMatsuokaFrequency(p.w_ef, p.beta, p.tau, p.tau_adapt);
  REQUIRE(s.oscillating);
  // a describing-function approximation: Matsuoka reports errors of a few percent
  CHECK(std::fabs(approx / s.period - 1) < 0.03);
}

TEST_CASE("the amplitude is proportional to u0 and the period does not depend on it") {
  CpgParams p = isolateOscillators(defaultParams().cpg);
  const auto s5 = measureOscillation(p, kLeftHip, 20.0, 10.0, 5e-4);
  p.u0 = 2.5;
  const auto s25 = measureOscillation(p, kLeftHip, 20.0, 10.0, 5e-4);
  // exact homogeneity; 1e-3 covers the sampling of the maximum at 0.5 ms
  CHECK(s25.amplitude / s5.amplitude == Approx(0.5).epsilon(1e-3));
  CHECK(s25.period == Approx(s5.period).epsilon(1e-3));
}

TEST_CASE("the network's left and right hips are half a cycle apart") {
  const auto trace = simulateCpg(defaultParams().cpg, 12.0, 5e-4, 1e-3);
  const double lag =
      calcPhaseLag(trace.t, trace.thetaHat(kLeftHip), trace.thetaHat(kRightHip), 6.0);
  // the network is left-right symmetric: antiphase exactly; 0.01 cycle covers interpolation
  CHECK(lag == Approx(0.5).margin(0.01));
  const double knee_lag =
      calcPhaseLag(trace.t, trace.thetaHat(kLeftKnee), trace.thetaHat(kRightKnee), 6.0);
  CHECK(knee_lag == Approx(0.5).margin(0.01));
}

TEST_CASE("the period converges as the RK4 step is halved") {
  std::vector<double> periods;
  for (double dt : {4e-3, 2e-3, 1e-3, 5e-4}) {
    const auto trace = simulateCpg(defaultParams().cpg, 12.0, dt, 4e-3);
    periods.push_back(calcOscillationStats(trace.t, trace.thetaHat(kLeftHip), 6.0).period);
  }
  const double d1 = std::fabs(periods[0] - periods[1]), d2 = std::fabs(periods[1] - periods[2]),
               d3 = std::fabs(periods[2] - periods[3]);
  INFO("period differences " << d1 << " " << d2 << " " << d3);
  CHECK(d2 < d1);
  CHECK(d3 < d2);
  // at the default step the period is settled to well below the 0.5 ms sample time
  CHECK(d3 < 1e-4);
}

TEST_CASE("two odeint steppers agree") {
  const CpgParams p = defaultParams().cpg;
  const auto rk = simulateCpg(p, 6.0, 5e-4, 1e-2, Stepper::kRk4);
  const auto dp = simulateCpg(p, 6.0, 5e-4, 1e-2, Stepper::kDopri5, 1e-10);
  REQUIRE(rk.t.size() == dp.t.size());
  double worst = 0.0;
  for (size_t k = 0; k < rk.t.size(); ++k)
    for (int i = 0; i < 4; ++i)
      worst = std::max(worst, std::fabs(CpgNetwork::calcThetaHat(rk.x[k])[i] -
                                        CpgNetwork::calcThetaHat(dp.x[k])[i]));
  // outputs are O(2); RK4 at 0.5 ms loses accuracy only at the kinks of max(0, u)
  CHECK(worst < 1e-4);
}

TEST_CASE("runs in two threads at once give one run's bytes: no state is shared") {
  auto run = [](double u0) {
    CpgParams cp = defaultParams().cpg;
    cp.u0 = u0;
    const auto trace = simulateCpg(cp, 3.0, 5e-4, 5e-3);
    CsvTable t({"t", "th_lh", "th_rk"});
    for (size_t k = 0; k < trace.t.size(); ++k) {
      const auto th = CpgNetwork::calcThetaHat(trace.x[k]);
      t.addRow({trace.t[k], th[kLeftHip], th[kRightKnee]});
    }
    return t.str();
  };
  const std::string alone = run(5.0), other_alone = run(3.0);
  REQUIRE(alone != other_alone);  // the two runs differ, so a leak between them would show
  std::string a, b;
  std::thread ta([&] { a = run(5.0); }), tb([&] { b = run(3.0); });
  ta.join();
  tb.join();
  CHECK(a == alone);
  CHECK(b == other_alone);
}

TEST_CASE("the stretch reflex of eqs. 4-5 against hand-computed values") {
  FeedbackParams fb = defaultParams().feedback;
  fb.k_h = 2.0;
  fb.k_k = 3.0;
  const Feed f = calcStretchReflex(fb, {0.3, -0.2, -0.1, 0.5}, {0.1, 0.0, 0.0, 0.0});
  CHECK(f.e[kLeftHip] == Approx(0.4));     // +2 (0.3 - 0.1)
  CHECK(f.f[kLeftHip] == Approx(-0.4));    // -2 (0.3 - 0.1)
  CHECK(f.e[kLeftKnee] == Approx(-0.6));   // +3 (-0.2)
  CHECK(f.f[kRightKnee] == Approx(-1.5));  // -3 (0.5)
  CHECK(f.e[kRightHip] == Approx(-0.2));   // +2 (-0.1)
}

TEST_CASE("a positive extensor feedback inhibits the extensor (eq. 1's -feed)") {
  const CpgNetwork net(defaultParams().cpg);
  auto x = net.initialState();
  CpgNetwork::State d0, d1;
  Feed none, fb;
  fb.e[kLeftHip] = 1.0;
  net.calcDerivative(x, none, d0);
  net.calcDerivative(x, fb, d1);
  CHECK(d1[kUe] - d0[kUe] == Approx(-1.0 / defaultParams().cpg.tau));
}

TEST_CASE("the weight matrix is Table II's") {
  const auto w = calcWeightMatrix(defaultParams().cpg);
  CHECK(w(kLeftHip, kRightHip) == 2.0);
  CHECK(w(kRightHip, kLeftHip) == 2.0);
  CHECK(w(kLeftHip, kLeftKnee) == 1.0);
  CHECK(w(kLeftKnee, kLeftHip) == 1.0);
  CHECK(w(kRightKnee, kRightHip) == 1.0);
  CHECK(w(kLeftKnee, kRightKnee) == 0.0);  // knees couple only to their own hip
  CHECK(w(kLeftHip, kRightKnee) == 0.0);
  CHECK(w.diagonal().isZero());
}

TEST_CASE("a sample interval that is no whole multiple of the RK4 step is rejected") {
  const CpgParams p = defaultParams().cpg;
  CHECK_THROWS_AS(simulateCpg(p, 1.0, 5e-4, 1.2e-3), ParamError);
  CHECK_THROWS_AS(simulateCpg(p, 1.0, 5e-4, 2e-4), ParamError);
  CHECK(simulateCpg(p, 1.0, 5e-4, 1.5e-3).t.size() == 668);
}
