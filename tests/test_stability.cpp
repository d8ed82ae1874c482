// The stability analysis: the Jacobian and multiplier code on maps whose multipliers are known,
// and the walk's stride map at its fixed point.
#include <Eigen/LU>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/stability.hpp"
#include "cpg/network.hpp"
#include "gait/walk_result.hpp"
#include "robot/model.hpp"
#include "sim/walk_run.hpp"

using namespace cpgwalk;

TEST_CASE("the multipliers of a linear map come out sorted and exact") {
  // a rotation by 0.7 rad scaled by 0.5 (multipliers 0.5 e^{+-0.7i}), 0.9 and -0.2
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(4, 4);
  a << 0.5 * std::cos(0.7), -0.5 * std::sin(0.7), 0, 0, 0.5 * std::sin(0.7), 0.5 * std::cos(0.7), 0,
      0, 0, 0, 0.9, 0, 0, 0, 0, -0.2;
  // in another basis, so that the eigenvectors are not the axes
  Eigen::MatrixXd t(4, 4);
  t << 1, 0.3, 0, 0.1, 0, 1, 0.2, 0, 0.4, 0, 1, 0, 0, 0.5, 0, 1;
  const Eigen::MatrixXd j = t * a * t.inverse();
  // the Jacobian of x -> J x + (x . x) e_0 at 0 is J (central differences: exactly)
  const VectorMap f = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd y = j * x;
    y[0] += x.squaredNorm();
    return y;
  };
  const Eigen::MatrixXd jn =
      calcCentralJacobian(f, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Constant(4, 1e-3), 2);
  CHECK((jn - j).cwiseAbs().maxCoeff() < 1e-12);  // rounding only: the quadratic term cancels
  // 1e-12 on the eigenvalues: rounding of a 4x4 eigensolver, the values are exact otherwise
  const Multipliers m = calcMultipliers(jn);
  REQUIRE(m.values.size() == 4);
  CHECK(m.values[0].real() == Approx(0.9).margin(1e-12));
  CHECK(std::abs(m.values[1]) == Approx(0.5).margin(1e-12));
  CHECK(m.values[1].imag() == Approx(0.5 * std::sin(0.7)).margin(1e-12));  // +i first
  CHECK(m.values[2] == std::conj(m.values[1]));
  CHECK(m.values[3].real() == Approx(-0.2).margin(1e-12));
  // each eigenvector: J v = lambda v, largest component 1
  for (int i = 0; i < 4; ++i) {
    const Eigen::VectorXcd v = m.vectors.col(i);
    CHECK((jn.cast<std::complex<double>>() * v - m.values[i] * v).norm() < 1e-10);
    CHECK(v.cwiseAbs().maxCoeff() == Approx(1.0));
  }
}

TEST_CASE("a damped oscillator's period map has the multipliers exp(-zeta omega T)") {
  // x'' + 2 zeta omega x' + omega^2 x = 0 over one damped period T, by RK4
  const double omega = 2.0 * M_PI, zeta = 0.05;
  const double omega_d = omega * std::sqrt(1 - zeta * zeta), period = 2 * M_PI / omega_d;
  const VectorMap stride = [&](const Eigen::VectorXd& x0) {
    Eigen::Vector2d x = x0;
    auto rate = [&](const Eigen::Vector2d& y) {
      return Eigen::Vector2d(y[1], -2 * zeta * omega * y[1] - omega * omega * y[0]);
    };
    const int n = 4000;
    const double h = period / n;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d k1 = rate(x), k2 = rate(x + h / 2 * k1), k3 = rate(x + h / 2 * k2),
                            k4 = rate(x + h * k3);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return Eigen::VectorXd(x);
  };
  const Eigen::VectorXd x0 = Eigen::Vector2d(0.3, -0.1);
  const Eigen::MatrixXd j1 = calcCentralJacobian(stride, x0, Eigen::Vector2d(1e-4, 1e-4), 1);
  const Eigen::MatrixXd j2 = calcCentralJacobian(stride, x0, Eigen::Vector2d(1e-4, 1e-4), 2);
  CHECK(j1 == j2);  // the thread count does not change a bit
  const Multipliers m = calcMultipliers(j1);
  const double expected = std::exp(-zeta * omega * period);  // 0.73
  for (int i = 0; i < 2; ++i) CHECK(std::abs(m.values[i]) == Approx(expected).epsilon(1e-6));
}

TEST_CASE("the walk's stride map returns to its section and contracts towards a fixed point") {
  const Params p = defaultParams();
  StrideMap map(p, StrideOptions{});
  const std::vector<Eigen::VectorXd> walk = map.walkFromStanding(8.0);
  REQUIRE(walk.size() > 5);
  const auto& names = map.names();
  const auto at = [&](const std::string& n) {
    return int(std::find(names.begin(), names.end(), n) - names.begin());
  };
  // the section: theta_hat_lh = 0 (linear interpolation of the CPG state between two samples)
  auto thetaHat = [&](const Eigen::VectorXd& x) {
    CpgNetwork::State c;
    for (int i = 0; i < 16; ++i) c[i] = x[at("cpg_lh_ue") + i];
    return CpgNetwork::calcThetaHat(c)[kLeftHip];
  };
  StrideResult r1 = map.calcStride(walk.back());
  REQUIRE(r1.ok);
  CHECK(std::fabs(thetaHat(r1.x)) < 1e-3);
  // the walk's stride period, measured another way: the median touchdown-to-touchdown time
  Walker walker(p);
  WalkOptions o(p);
  o.duration = 20.0;
  const WalkResult w = judgeWalk(walker.run(o), p);
  REQUIRE(w.gait.stride_period_s > 0);
  // 1 %: the median touchdown-to-touchdown time over the second half includes the strides'
  // spread (up to 0.5 %) and rounds each touchdown to a 0.5 ms sample
  CHECK(r1.period == Approx(w.gait.stride_period_s).epsilon(0.01));
  const StrideResult r2 = map.calcStride(r1.x);
  REQUIRE(r2.ok);
  const double d1 = (r1.x - walk.back()).norm(), d2 = (r2.x - r1.x).norm();
  INFO("stride changes " << d1 << ", " << d2);
  CHECK(d2 < d1);
  // the symmetries are gone: the section state has no forward or lateral position or heading
  CHECK(at("trunk_x") == int(names.size()));
  CHECK(names[0] == "trunk_pitch");
}

TEST_CASE("the reduced state is the same for a walk turned and moved on the ground", "[slow]") {
  // rk4 with 4 substeps: the parameter file's symplectic Euler on the trunk's Euler angles has
  // a discretization error that depends on the heading (turned by 0.6 rad, 3e-4 apart after
  // 0.3 s), so the symmetry holds there only to that; the stride map starts at heading 0
  Params p = defaultParams();
  p.sim.integrator = Integrator::kRk4;
  p.sim.substeps = 4;
  StrideMap map(p, StrideOptions{});
  const Eigen::VectorXd x = map.walkFromStanding(6.0).back();
  const std::vector<double> full = map.calcRunState(x);
  // 1e-12: reducing is a rearrangement (and an angle's rotation back), rounding only
  CHECK((map.calcReduced(full) - x).cwiseAbs().maxCoeff() < 1e-12);

  // the same run state turned by 0.6 rad about the vertical and moved by (1.5, -0.4) m
  const RobotModel m(p);
  WalkRun a(m, {}), b(m, {});
  a.setStateVector(full);
  b.setStateVector(full);
  const SimTK::Rotation turn(0.6, SimTK::ZAxis);
  const SimTK::Vec3 shift(1.5, -0.4, 0.0);
  {
    SimTK::State s = a.state();
    s.invalidateAll(SimTK::Stage::Position);  // a copied State's cache is not to be trusted
    m.system().realize(s, SimTK::Stage::Velocity);
    const auto& trunk = m.trunk();
    const SimTK::Vec3 w = turn * trunk.getBodyAngularVelocity(s),
                      v = turn * trunk.getBodyOriginVelocity(s),
                      at = turn * trunk.getBodyOriginLocation(s) + shift;
    const SimTK::Rotation r = turn * trunk.getBodyRotation(s);
    trunk.setQToFitRotation(s, r);
    trunk.setQToFitTranslation(s, at);
    m.system().realize(s, SimTK::Stage::Position);
    trunk.setUToFitAngularVelocity(s, w);
    trunk.setUToFitLinearVelocity(s, v);
    std::vector<double> moved = full;
    for (int i = 0; i < s.getNY(); ++i) moved[i] = s.getY()[i];
    const std::vector<std::string> names = a.getStateNames();
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i].rfind("anchor_", 0) == 0 && names[i].back() == 'x') {
        const SimTK::Vec3 r = turn * SimTK::Vec3(full[i], full[i + 1], full[i + 2]) + shift;
        for (int c = 0; c < 3; ++c) moved[i + c] = r[c];
      }
    b.setStateVector(moved);
    CHECK((map.calcReduced(moved) - x).cwiseAbs().maxCoeff() < 1e-12);  // as above
  }
  // and it walks on the same: 0.3 s later the reduced states agree (flat ground, vertical
  // gravity: position and heading are symmetries of the dynamics)
  for (int k = 0; k < 600; ++k) {
    REQUIRE(a.step());
    REQUIRE(b.step());
  }
  const Eigen::VectorXd ra = map.calcReduced(a.calcStateVector()),
                        rb = map.calcReduced(b.calcStateVector());
  INFO("largest difference " << (ra - rb).cwiseAbs().maxCoeff());
  // 1e-8: rk4's rounding grown over 600 steps of a contact-rich walk; a broken symmetry (an
  // anchor or a heading left unturned) differs by 1e-3 or more, like the moved state below
  CHECK((ra - rb).cwiseAbs().maxCoeff() < 1e-8);
  CHECK((ra - x).cwiseAbs().maxCoeff() > 1e-3);  // and the state did move
}

TEST_CASE("the parameter file's walk is a stable limit cycle, whatever the perturbation size",
          "[slow]") {
  StabilityOptions o;  // eps 1e-4, 1e-5, 1e-6
  const StabilityResult r = calcStability(defaultParams(), o, [](const std::string&) {});
  REQUIRE(r.walks);
  CHECK(r.residual < 1e-8);  // a fixed point: Newton's residual, against strides of ~1e-2
  std::vector<double> largest;
  for (const Multipliers& m : r.multipliers) largest.push_back(std::abs(m.values[0]));
  INFO("largest |multiplier| " << largest[0] << ", " << largest[1] << ", " << largest[2]);
  for (double l : largest) {
    CHECK(l < 1.0);                                // stable
    CHECK(l == Approx(largest[1]).epsilon(0.01));  // sizes a decade apart agree within 1 %
  }
  // a perturbation along the dominant eigenvector decays as its multiplier says
  INFO("decay " << r.measured_ratio << " per stride, predicted " << r.predicted_ratio);
  // 2 %: the simulation is nonlinear, the prediction linear; over 8 strides of a small
  // perturbation the second-order terms stay below that (measured: agreement to 5 digits)
  CHECK(r.measured_ratio == Approx(r.predicted_ratio).epsilon(0.02));
  CHECK(r.norm_simulated == Approx(r.norm_linear).epsilon(0.02));
}
