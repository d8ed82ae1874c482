#include "analysis/stability.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "sim/walk_run.hpp"
#include "util/parallel.hpp"

namespace cpgwalk {

Eigen::MatrixXd calcCentralJacobian(const VectorMap& f, const Eigen::VectorXd& x,
                                    const Eigen::VectorXd& h, int threads) {
  const int n = int(x.size());
  std::vector<Eigen::VectorXd> y(2 * n);
  runParallel(2 * n, std::max(1, threads), [&](size_t i) {
    Eigen::VectorXd xi = x;
    xi[i / 2] += (i % 2 == 0 ? 1.0 : -1.0) * h[i / 2];
    y[i] = f(xi);
  });
  Eigen::MatrixXd j(y[0].size(), n);
  for (int c = 0; c < n; ++c) j.col(c) = (y[2 * c] - y[2 * c + 1]) / (2 * h[c]);
  return j;
}

Multipliers calcMultipliers(const Eigen::MatrixXd& j) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(j);
  if (es.info() != Eigen::Success) throw std::runtime_error("the eigenvalues did not converge");
  const Eigen::VectorXcd& v = es.eigenvalues();
  std::vector<int> order(v.size());
  for (int i = 0; i < int(v.size()); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (std::abs(v[a]) != std::abs(v[b])) return std::abs(v[a]) > std::abs(v[b]);
    return v[a].imag() > v[b].imag();
  });
  Multipliers m;
  m.values.resize(v.size());
  m.vectors.resize(j.rows(), v.size());
  for (int i = 0; i < int(v.size()); ++i) {
    m.values[i] = v[order[i]];
    Eigen::VectorXcd e = es.eigenvectors().col(order[i]);
    Eigen::Index big = 0;
    e.cwiseAbs().maxCoeff(&big);
    m.vectors.col(i) = e / e[big];  // largest component 1 (a real phase)
  }
  return m;
}

// ----- the stride map -----

namespace {

constexpr int kCpgSize = std::tuple_size<CpgNetwork::State>::value;

// the section function: theta_hat of one oscillator from a run-state vector
double calcSection(const std::vector<double>& full, int cpg_at, int osc) {
  CpgNetwork::State x;
  std::copy(full.begin() + cpg_at, full.begin() + cpg_at + kCpgSize, x.begin());
  return CpgNetwork::calcThetaHat(x)[osc];
}

}  // namespace

struct StrideMap::Impl {
  Params p;
  StrideOptions o;
  std::unique_ptr<RobotModel> model;
  int nq = 0, nu = 0, cpg_at = 0, anchor_at = 0, flag_at = 0;
  // the fixed point's full state: the held torques and the anchored flags are taken from it
  std::vector<double> full_template;
  std::vector<int> corners;  // anchored corners, 4 side + corner
  std::vector<std::string> names;
  double period_guess = 0.6;       // [s]
  double section_clearance = 0.0;  // from the section to the nearest contact change [s]
  mutable SimTK::State scratch;

  Impl(const Params& params, const StrideOptions& opts)
      : p(params), o(opts), model(std::make_unique<RobotModel>(params)) {
    scratch = model->makeInitialState();
    nq = scratch.getNQ();
    nu = scratch.getNU();
    cpg_at = nq + nu;
    anchor_at = cpg_at + kCpgSize + kNumJoints;
    flag_at = anchor_at + 2 * 4 * 3;
  }

  bool flagsMatch(const std::vector<double>& full) const {
    for (int i = 0; i < 8; ++i)
      if (full[flag_at + i] != full_template[flag_at + i]) return false;
    return true;
  }

  void setTemplate(const std::vector<double>& full) {
    full_template = full;
    corners.clear();
    for (int i = 0; i < 8; ++i)
      if (full[flag_at + i] != 0.0) corners.push_back(i);
    names = {"trunk_pitch", "trunk_roll",  "trunk_z",      "trunk_w_fwd", "trunk_w_left",
             "trunk_w_up",  "trunk_v_fwd", "trunk_v_left", "trunk_v_up"};
    for (int j = 0; j < kNumJoints; ++j) names.push_back(std::string("q_") + kJointNames[j]);
    for (int j = 0; j < kNumJoints; ++j) names.push_back(std::string("u_") + kJointNames[j]);
    for (int i = 0; i < kCpgSize; ++i) names.push_back(CpgNetwork::getStateName(i));
    for (int c : corners)
      for (const char* a : {"fwd", "left", "up"})
        names.push_back(fmt::format("anchor_{}_{}", RobotModel::getCornerName(c / 4, c % 4), a));
  }

  void loadScratch(const std::vector<double>& full) const {
    SimTK::Vector& y = scratch.updY();
    for (int i = 0; i < nq + nu; ++i) y[i] = full[i];
    model->system().realize(scratch, SimTK::Stage::Velocity);
  }

  Eigen::VectorXd reduce(const std::vector<double>& full) const {
    loadScratch(full);
    const TrunkPose pose = calcTrunkPose(*model, scratch);
    const SimTK::Rotation heading(pose.yaw, SimTK::ZAxis);
    const SimTK::Vec3 w = ~heading * model->trunk().getBodyAngularVelocity(scratch),
                      v = ~heading * model->trunk().getBodyOriginVelocity(scratch);
    Eigen::VectorXd x(names.size());
    int at = 0;
    for (double c : {pose.pitch, pose.roll, pose.p[2], w[0], w[1], w[2], v[0], v[1], v[2]})
      x[at++] = c;
    for (int j = 0; j < kNumJoints; ++j) x[at++] = model->getJointAngle(scratch, j);
    for (int j = 0; j < kNumJoints; ++j) x[at++] = model->getJointRate(scratch, j);
    for (int i = 0; i < kCpgSize; ++i) x[at++] = full[cpg_at + i];
    for (int c : corners) {
      SimTK::Vec3 a;
      for (int k = 0; k < 3; ++k) a[k] = full[anchor_at + 3 * c + k];
      const SimTK::Vec3 r = ~heading * (a - SimTK::Vec3(pose.p[0], pose.p[1], 0.0));
      for (int k = 0; k < 3; ++k) x[at++] = r[k];
    }
    return x;
  }

  // the run state of reduced state x: at the origin, heading along x
  std::vector<double> expand(const Eigen::VectorXd& x) const {
    std::vector<double> full = full_template;
    loadScratch(full);
    int at = 9;
    for (int j = 0; j < kNumJoints; ++j) scratch.updQ()[model->getJointQIndex(j)] = x[at++];
    for (int j = 0; j < kNumJoints; ++j) scratch.updU()[model->getJointUIndex(j)] = x[at++];
    const auto& trunk = model->trunk();
    trunk.setQToFitRotation(scratch, SimTK::Rotation(SimTK::BodyRotationSequence, 0.0, SimTK::ZAxis,
                                                     x[0], SimTK::YAxis, x[1], SimTK::XAxis));
    trunk.setQToFitTranslation(scratch, SimTK::Vec3(0, 0, x[2]));
    model->system().realize(scratch, SimTK::Stage::Position);
    trunk.setUToFitAngularVelocity(scratch, SimTK::Vec3(x[3], x[4], x[5]));
    trunk.setUToFitLinearVelocity(scratch, SimTK::Vec3(x[6], x[7], x[8]));
    const SimTK::Vector& y = scratch.getY();
    for (int i = 0; i < nq + nu; ++i) full[i] = y[i];
    for (int i = 0; i < kCpgSize; ++i) full[cpg_at + i] = x[at++];
    for (int c : corners)
      for (int k = 0; k < 3; ++k) full[anchor_at + 3 * c + k] = x[at++];
    return full;
  }

  // runs from the run's current state to the next downward crossing of the section after
  // min_samples; calls each(full) at every sample before it; false with a reason on failure
  template <class Each>
  bool runToSection(WalkRun& run, long min_samples, long max_samples, std::vector<double>& before,
                    std::vector<double>& after, double& alpha, long& k, std::string& why,
                    Each&& each) const {
    std::vector<double> full = run.calcStateVector();
    for (k = 0; k < max_samples; ++k) {
      each(full);
      const WalkSample& ws = run.sample();
      if (ws.diverged) {
        why = fmt::format("diverged at {:.3f} s", ws.t);
        return false;
      }
      const std::string fall = run.calcFallReason();
      if (!fall.empty()) {
        why = fmt::format("fell at {:.3f} s ({})", ws.t, fall);
        return false;
      }
      run.advance();
      std::vector<double> next = run.calcStateVector();
      // the section as a downward crossing of g
      const double sign = o.section_rising ? -1.0 : 1.0;
      const double g0 = sign * calcSection(full, cpg_at, o.section_osc),
                   g1 = sign * calcSection(next, cpg_at, o.section_osc);
      if (k + 1 >= min_samples && g0 >= 0.0 && g1 < 0.0) {
        alpha = g0 / (g0 - g1);
        before = std::move(full);
        after = std::move(next);
        return true;
      }
      full = std::move(next);
    }
    why = "no section crossing";
    return false;
  }
};

StrideMap::StrideMap(const Params& p, const StrideOptions& o)
    : impl_(std::make_unique<Impl>(p, o)) {}
StrideMap::~StrideMap() = default;

std::unique_ptr<StrideMap> StrideMap::clone() const {
  auto c = std::make_unique<StrideMap>(impl_->p, impl_->o);
  c->impl_->setTemplate(impl_->full_template);
  c->impl_->period_guess = impl_->period_guess;
  return c;
}

Eigen::VectorXd StrideMap::calcReduced(const std::vector<double>& full) const {
  return impl_->reduce(full);
}

std::vector<double> StrideMap::calcRunState(const Eigen::VectorXd& x) const {
  return impl_->expand(x);
}

double StrideMap::getSectionClearance() const {
  return impl_->section_clearance;
}

const std::vector<std::string>& StrideMap::names() const {
  return impl_->names;
}

std::vector<Eigen::VectorXd> StrideMap::walkFromStanding(double duration, double* t_fell) {
  Impl& m = *impl_;
  WalkRun run(*m.model, {ForceSwitches{}, m.o.feedback, false, {}});
  const double ts = m.p.sim.ts;
  const long max_samples = std::lround(duration / ts);
  struct Crossing {
    std::vector<double> before, after;
    double alpha;
    long k;
  };
  std::vector<Crossing> xs;
  long done = 0, sample = 0;
  std::string why;
  // the contact set's changes: a corner touching down or lifting off [s]
  std::vector<double> changes;
  std::vector<double> flags;
  auto watch = [&](const std::vector<double>& full) {
    const std::vector<double> now(full.begin() + m.flag_at, full.begin() + m.flag_at + 8);
    if (sample > 0 && now != flags) changes.push_back(sample * ts);
    flags = now;
    ++sample;
  };
  while (done < max_samples) {
    Crossing c;
    long k = 0;
    // at least 0.2 s between crossings (a fifth of the CPG's own period of Table II)
    const bool ok = m.runToSection(run, std::lround(0.2 / ts), max_samples - done, c.before,
                                   c.after, c.alpha, k, why, watch);
    done += k + 1;
    if (!ok) break;
    c.k = done;
    xs.push_back(std::move(c));
  }
  // how far the section stays from them over the second half of the walk
  m.section_clearance = std::numeric_limits<double>::infinity();
  for (const Crossing& c : xs) {
    const double t = (c.k - 1 + c.alpha) * ts;
    if (t < duration / 2) continue;
    for (double e : changes) m.section_clearance = std::min(m.section_clearance, std::fabs(t - e));
  }
  if (t_fell) *t_fell = why.rfind("fell", 0) == 0 || why.rfind("div", 0) == 0 ? done * ts : -1.0;
  if (xs.size() < 2)
    throw std::runtime_error("the walk crossed the section less than twice: " + why);
  m.setTemplate(xs.back().before);
  m.period_guess = (xs.back().k - xs[xs.size() - 2].k) * ts;
  std::vector<Eigen::VectorXd> out;
  for (const Crossing& c : xs)
    if (m.flagsMatch(c.before) && m.flagsMatch(c.after))
      out.push_back(m.reduce(c.before) + c.alpha * (m.reduce(c.after) - m.reduce(c.before)));
  return out;
}

StrideResult StrideMap::calcStride(const Eigen::VectorXd& x) const {
  const Impl& m = *impl_;
  WalkRun run(*m.model, {ForceSwitches{}, m.o.feedback, false, {}});
  run.setStateVector(m.expand(x));
  const double ts = m.p.sim.ts;
  StrideResult r;
  std::vector<double> before, after;
  double alpha = 0.0;
  long k = 0;
  if (!m.runToSection(run, std::lround(m.o.min_stride_frac * m.period_guess / ts),
                      std::lround(m.o.max_stride_s / ts), before, after, alpha, k, r.reason,
                      [](const std::vector<double>&) {}))
    return r;
  if (!m.flagsMatch(before) || !m.flagsMatch(after)) {
    r.reason = "another contact set at the section";
    return r;
  }
  const Eigen::VectorXd a = m.reduce(before);
  r.x = a + alpha * (m.reduce(after) - a);
  r.period = (k + alpha) * ts;
  r.ok = true;
  return r;
}

std::vector<Eigen::VectorXd> StrideMap::calcStrideSamples(const Eigen::VectorXd& x) const {
  const Impl& m = *impl_;
  WalkRun run(*m.model, {ForceSwitches{}, m.o.feedback, false, {}});
  run.setStateVector(m.expand(x));
  std::vector<Eigen::VectorXd> out;
  std::vector<double> before, after;
  double alpha = 0.0;
  long k = 0;
  std::string why;
  const double ts = m.p.sim.ts;
  // every sample's reduced state, anchors of the template corners included
  m.runToSection(run, std::lround(m.o.min_stride_frac * m.period_guess / ts),
                 std::lround(m.o.max_stride_s / ts), before, after, alpha, k, why,
                 [&](const std::vector<double>& full) { out.push_back(m.reduce(full)); });
  return out;
}

Eigen::VectorXd StrideMap::calcScales(const std::vector<Eigen::VectorXd>& samples) const {
  const int n = int(impl_->names.size());
  Eigen::VectorXd lo = samples.front(), hi = samples.front();
  for (const auto& s : samples) {
    lo = lo.cwiseMin(s);
    hi = hi.cwiseMax(s);
  }
  Eigen::VectorXd scale(n);
  for (int i = 0; i < n; ++i) {
    const bool anchor = impl_->names[i].rfind("anchor_", 0) == 0;
    // anchors stand still in a stance: 1 mm, a fraction of a stride's slide
    scale[i] = anchor ? 1e-3 : std::max(hi[i] - lo[i], 1e-6);
  }
  return scale;
}

// ----- the analysis -----

StabilityResult calcStability(const Params& p, const StabilityOptions& o,
                              const std::function<void(const std::string&)>& say) {
  StabilityResult res;
  res.eps = o.eps;
  StrideOptions so;
  StrideMap map(p, so);
  std::vector<Eigen::VectorXd> walk;
  try {
    walk = map.walkFromStanding(o.settle_s, &res.t_fell);
  } catch (const std::runtime_error& e) {
    res.reason = fmt::format("no limit cycle: {}", e.what());
    return res;
  }
  if (res.t_fell >= 0) {
    res.reason = fmt::format("no limit cycle: the walk from standing fell at {:.2f} s", res.t_fell);
    return res;
  }
  if (walk.empty()) {
    res.reason = "no limit cycle: no section crossing with the final contact set";
    return res;
  }
  res.names = map.names();
  res.section_clearance = map.getSectionClearance();
  // scales from the last stride of the walk, then the fixed point by iterating the map
  res.scales = map.calcScales(map.calcStrideSamples(walk.back()));
  const Eigen::ArrayXd scale = res.scales.array();
  Eigen::VectorXd x = walk.back();
  StrideResult r;
  for (int i = 0; i < o.iterate; ++i) {
    r = map.calcStride(x);
    if (!r.ok) {
      res.reason = "no limit cycle: the stride map failed (" + r.reason + ")";
      return res;
    }
    const double change = ((r.x - x).array() / scale).abs().maxCoeff();
    x = r.x;
    if (change < o.tol) break;
  }
  r = map.calcStride(x);
  res.fixed_point = x;
  res.residual = ((r.x - x).array() / scale).abs().maxCoeff();
  res.period = r.period;
  say(fmt::format("fixed point: stride {:.4f} s, residual {:.2e} (scaled)", res.period,
                  res.residual));

  // the map in scaled coordinates, evaluated on a pool of maps (one model per thread)
  const int threads = std::max(1, o.threads);
  std::vector<std::unique_ptr<StrideMap>> pool;
  for (int t = 0; t < threads; ++t) pool.push_back(map.clone());
  std::vector<int> free_maps;
  for (int t = 0; t < threads; ++t) free_maps.push_back(t);
  std::mutex mutex;
  const VectorMap scaled = [&](const Eigen::VectorXd& z) -> Eigen::VectorXd {
    int slot;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      slot = free_maps.back();
      free_maps.pop_back();
    }
    const StrideResult s = pool[slot]->calcStride((z.array() * scale).matrix());
    {
      const std::lock_guard<std::mutex> lock(mutex);
      free_maps.push_back(slot);
    }
    if (!s.ok) throw std::runtime_error("a perturbed stride failed: " + s.reason);
    return (s.x.array() / scale).matrix();
  };
  const Eigen::VectorXd z = (x.array() / scale).matrix();
  Eigen::MatrixXd j_mid;
  for (size_t e = 0; e < o.eps.size(); ++e) {
    const Eigen::MatrixXd j =
        calcCentralJacobian(scaled, z, Eigen::VectorXd::Constant(z.size(), o.eps[e]), threads);
    res.multipliers.push_back(calcMultipliers(j));
    say(fmt::format("eps {:.0e}: largest |multiplier| {:.4f}", o.eps[e],
                    std::abs(res.multipliers.back().values[0])));
    if (e == o.eps.size() / 2) j_mid = j;
  }

  // the decay along the dominant eigenvector: its component, through the left eigenvector w
  // (w^T J = lambda w^T), shrinks by |lambda| per stride in the linear map
  const Multipliers& mid = res.multipliers[o.eps.size() / 2];
  const std::complex<double> lead = mid.values[0];
  const Eigen::EigenSolver<Eigen::MatrixXd> left(j_mid.transpose());
  Eigen::Index pick = 0;
  (left.eigenvalues().array() - lead).abs().minCoeff(&pick);
  const Eigen::VectorXcd w = left.eigenvectors().col(pick);
  auto modal = [&](const Eigen::VectorXd& d) {
    return std::abs(w.dot(d.cast<std::complex<double>>().conjugate()));
  };
  Eigen::VectorXd v = mid.vectors.col(0).real();
  v /= v.norm();
  const Eigen::VectorXd d0 = o.decay_size * v;
  Eigen::VectorXd ref = z, pert = z + d0, lin = d0;
  for (int n = 0; n < o.decay_strides; ++n) {
    ref = scaled(ref);
    pert = scaled(pert);
    lin = j_mid * lin;
  }
  const double per = 1.0 / o.decay_strides;
  res.decay_strides = o.decay_strides;
  res.predicted_ratio = std::abs(lead);
  res.measured_ratio = std::pow(modal(pert - ref) / modal(d0), per);
  res.norm_linear = std::pow(lin.norm() / d0.norm(), per);
  res.norm_simulated = std::pow((pert - ref).norm() / d0.norm(), per);
  res.walks = true;
  return res;
}

}  // namespace cpgwalk
