#include "cpg/network.hpp"

#include <fmt/format.h>

#include <boost/numeric/odeint.hpp>
#include <cmath>

namespace cpgwalk {

namespace odeint = boost::numeric::odeint;

Feed calcStretchReflex(const FeedbackParams& p, const std::array<double, 4>& theta,
                       const std::array<double, 4>& theta0) {
  Feed feed;
  for (int i = 0; i < 4; ++i) {
    const bool hip = i == kLeftHip || i == kRightHip;
    const double k = hip ? p.k_h : p.k_k;  // eq. 4 (hip) or eq. 5 (knee)
    const double d = theta[i] - theta0[i];
    feed.e[i] = +k * d;
    feed.f[i] = -k * d;
  }
  return feed;
}

Eigen::Matrix4d calcWeightMatrix(const CpgParams& p) {
  Eigen::Matrix4d w = Eigen::Matrix4d::Zero();
  w(kLeftHip, kLeftKnee) = p.w_hk;
  w(kRightHip, kRightKnee) = p.w_hk;
  w(kLeftKnee, kLeftHip) = p.w_kh;
  w(kRightKnee, kRightHip) = p.w_kh;
  w(kLeftHip, kRightHip) = p.w_lr;
  w(kRightHip, kLeftHip) = p.w_rl;
  return w;
}

CpgNetwork::CpgNetwork(const CpgParams& p) : p_(p), w_(calcWeightMatrix(p)) {}

CpgNetwork::State CpgNetwork::initialState() const {
  State x{};
  for (int i = 0; i < 4; ++i) {
    x[kVarsPerOsc * i + kUe] = p_.init_ue[i];
    x[kVarsPerOsc * i + kUf] = p_.init_uf[i];
  }
  return x;
}

void CpgNetwork::calcDerivative(const State& x, const Feed& feed, State& dxdt) const {
  std::array<double, 4> ye, yf;
  for (int j = 0; j < 4; ++j) {
    ye[j] = neuronOutput(x[kVarsPerOsc * j + kUe]);
    yf[j] = neuronOutput(x[kVarsPerOsc * j + kUf]);
  }
  for (int i = 0; i < 4; ++i) {
    double inhib_e = 0.0, inhib_f = 0.0;  // eq. 1: sum_j w_ij y_{e,f}j
    for (int j = 0; j < 4; ++j) {
      inhib_e += w_(i, j) * ye[j];
      inhib_f += w_(i, j) * yf[j];
    }
    calcOscillatorDerivative(p_, &x[kVarsPerOsc * i], inhib_e, inhib_f, feed.e[i], feed.f[i],
                             &dxdt[kVarsPerOsc * i]);
  }
}

void CpgNetwork::step(State& x, const Feed& feed, double dt) const {
  odeint::runge_kutta4<State> rk4;  // no state between calls: cheap to make
  auto sys = [&](const State& s, State& ds, double) { calcDerivative(s, feed, ds); };
  rk4.do_step(sys, x, 0.0, dt);
}

std::string CpgNetwork::getStateName(int i) {
  static const char* const var[] = {"ue", "uf", "ve", "vf"};
  return std::string("cpg_") + kOscNames[i / kVarsPerOsc] + "_" + var[i % kVarsPerOsc];
}

std::array<double, 4> CpgNetwork::calcThetaHat(const State& x) {
  std::array<double, 4> th;
  for (int i = 0; i < 4; ++i)
    th[i] = neuronOutput(x[kVarsPerOsc * i + kUe]) - neuronOutput(x[kVarsPerOsc * i + kUf]);
  return th;
}

std::vector<double> CpgTrace::thetaHat(int osc) const {
  std::vector<double> out;
  out.reserve(x.size());
  for (const auto& s : x) out.push_back(CpgNetwork::calcThetaHat(s)[osc]);
  return out;
}

namespace {

bool isFiniteState(const CpgNetwork::State& x) {
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

CpgTrace simulateCpg(const CpgParams& p, double duration, double dt, double sample_every,
                     Stepper stepper, double tol) {
  const CpgNetwork net(p);
  const Feed zero;
  CpgTrace trace;
  auto x = net.initialState();
  const long n_samples = std::lround(duration / sample_every);
  trace.t.reserve(n_samples + 1);
  trace.x.reserve(n_samples + 1);
  if (stepper == Stepper::kRk4) {
    // the fixed step is dt: a sample interval that is no whole multiple of it is bad input
    const long per_sample = std::lround(sample_every / dt);
    if (per_sample < 1 || std::fabs(sample_every / dt - per_sample) > 1e-9 * per_sample)
      throw ParamError(fmt::format(
          "log interval {} s: must be a whole multiple of the RK4 step sim.cpg_dt = {} s",
          sample_every, dt));
    const double h = sample_every / per_sample;
    for (long k = 0; k <= n_samples; ++k) {
      if (!isFiniteState(x)) {
        trace.diverged_at = k * sample_every;
        break;
      }
      trace.t.push_back(k * sample_every);
      trace.x.push_back(x);
      if (k == n_samples) break;
      for (long m = 0; m < per_sample; ++m) net.step(x, zero, h);
    }
  } else {
    std::vector<double> times(n_samples + 1);
    for (long k = 0; k <= n_samples; ++k) times[k] = k * sample_every;
    auto sys = [&](const CpgNetwork::State& s, CpgNetwork::State& ds, double) {
      net.calcDerivative(s, zero, ds);
    };
    struct Diverged {
      double t;
    };
    auto obs = [&](const CpgNetwork::State& s, double t) {
      if (!isFiniteState(s)) throw Diverged{t};  // odeint would go on with NaN
      trace.t.push_back(t);
      trace.x.push_back(s);
    };
    auto dense =
        odeint::make_dense_output(tol, tol, odeint::runge_kutta_dopri5<CpgNetwork::State>());
    try {
      odeint::integrate_times(dense, sys, x, times.begin(), times.end(), dt, obs);
    } catch (const Diverged& d) {
      trace.diverged_at = d.t;
    }
  }
  return trace;
}

CpgParams isolateOscillators(const CpgParams& p) {
  CpgParams q = p;
  q.w_hk = q.w_kh = q.w_lr = q.w_rl = 0.0;
  return q;
}

OscillationStats measureOscillation(const CpgParams& p, int osc, double duration, double t_from,
                                    double dt) {
  const auto trace = simulateCpg(p, duration, dt, dt);
  return calcOscillationStats(trace.t, trace.thetaHat(osc), t_from);
}

}  // namespace cpgwalk
