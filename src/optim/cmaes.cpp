#include "optim/cmaes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "util/random.hpp"

namespace cpgwalk {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxCondition = 1e14;  // cond(C) beyond which the run stops

[[noreturn]] void throwBadOption(const char* field, double value, const char* range) {
  std::ostringstream s;
  s.precision(17);
  s << "CmaesOptions." << field << " = " << value << " is out of range: " << range;
  throw std::invalid_argument(s.str());
}

[[noreturn]] void throwBadPoint(const char* what, int i, double value, const char* range) {
  std::ostringstream s;
  s.precision(17);
  s << "Cmaes: " << what << "[" << i << "] = " << value << " is invalid: " << range;
  throw std::invalid_argument(s.str());
}

int calcDefaultLambda(int n) {
  return 4 + int(std::floor(3.0 * std::log(double(n))));
}

}  // namespace

void CmaesOptions::validate() const {
  if (lambda != 0 && (lambda < 2 || lambda > 1000000))
    throwBadOption("lambda", lambda, "0 (default) or an integer in [2, 1e6]");
  if (!(std::isfinite(sigma0) && sigma0 > 0.0)) throwBadOption("sigma0", sigma0, "finite and > 0");
  if (max_evaluations < 1) throwBadOption("max_evaluations", max_evaluations, ">= 1");
  if (!(std::isfinite(tol_fun) && tol_fun >= 0.0))
    throwBadOption("tol_fun", tol_fun, "finite and >= 0");
  if (!(std::isfinite(tol_x) && tol_x >= 0.0)) throwBadOption("tol_x", tol_x, "finite and >= 0");
}

Cmaes::Cmaes(Eigen::VectorXd x0, Eigen::VectorXd lo, Eigen::VectorXd hi, CmaesOptions o)
    : n_(int(x0.size())), lo_(std::move(lo)), hi_(std::move(hi)), opt_(o), gen_(o.seed) {
  opt_.validate();
  if (n_ < 1) throw std::invalid_argument("Cmaes: x0 is empty (the dimension must be >= 1)");
  if (lo_.size() != n_ || hi_.size() != n_) {
    std::ostringstream s;
    s << "Cmaes: sizes differ: x0 has " << n_ << ", lo " << lo_.size() << ", hi " << hi_.size()
      << " (all must be equal)";
    throw std::invalid_argument(s.str());
  }
  for (int i = 0; i < n_; ++i) {
    if (!std::isfinite(lo_[i])) throwBadPoint("lo", i, lo_[i], "must be finite");
    if (!std::isfinite(hi_[i])) throwBadPoint("hi", i, hi_[i], "must be finite");
    if (!(lo_[i] < hi_[i])) throwBadPoint("hi", i, hi_[i], "must be > lo[i]");
    if (!(x0[i] >= lo_[i] && x0[i] <= hi_[i])) throwBadPoint("x0", i, x0[i], "must be in [lo, hi]");
  }
  const double n = n_;
  lambda_ = opt_.lambda == 0 ? calcDefaultLambda(n_) : opt_.lambda;
  mu_ = lambda_ / 2;

  // weights (Table 1 of the tutorial)
  Eigen::VectorXd wp(lambda_);
  for (int i = 0; i < lambda_; ++i) wp[i] = std::log((lambda_ + 1) / 2.0) - std::log(i + 1.0);
  double sum_pos = 0.0, sum_pos2 = 0.0, sum_neg = 0.0, sum_neg2 = 0.0;
  for (int i = 0; i < lambda_; ++i) {
    if (i < mu_) {
      sum_pos += wp[i];
      sum_pos2 += wp[i] * wp[i];
    } else {
      sum_neg += std::abs(wp[i]);
      sum_neg2 += wp[i] * wp[i];
    }
  }
  mu_eff_ = sum_pos * sum_pos / sum_pos2;
  const double mu_eff_neg = sum_neg2 > 0.0 ? sum_neg * sum_neg / sum_neg2 : 0.0;

  c_s_ = (mu_eff_ + 2.0) / (n + mu_eff_ + 5.0);
  d_s_ = 1.0 + 2.0 * std::max(0.0, std::sqrt((mu_eff_ - 1.0) / (n + 1.0)) - 1.0) + c_s_;
  c_c_ = (4.0 + mu_eff_ / n) / (n + 4.0 + 2.0 * mu_eff_ / n);
  const double alpha_cov = 2.0;
  c1_ = alpha_cov / ((n + 1.3) * (n + 1.3) + mu_eff_);
  c_mu_ = std::min(1.0 - c1_, alpha_cov * (mu_eff_ - 2.0 + 1.0 / mu_eff_) /
                                  ((n + 2.0) * (n + 2.0) + alpha_cov * mu_eff_ / 2.0));
  c_mu_ = std::max(0.0, c_mu_);  // mu_eff - 2 + 1/mu_eff >= 0; guards rounding at mu_eff = 1
  chi_n_ = std::sqrt(n) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));

  w_.resize(lambda_);
  double neg_scale = 0.0;  // with c_mu = 0 the negative weights have no effect: leave them 0
  if (c_mu_ > 0.0 && sum_neg > 0.0) {
    const double alpha_mu = 1.0 + c1_ / c_mu_;
    const double alpha_mu_eff = 1.0 + 2.0 * mu_eff_neg / (mu_eff_ + 2.0);
    const double alpha_posdef = (1.0 - c1_ - c_mu_) / (n * c_mu_);
    neg_scale = std::min({alpha_mu, alpha_mu_eff, alpha_posdef}) / sum_neg;
  }
  for (int i = 0; i < lambda_; ++i) w_[i] = i < mu_ ? wp[i] / sum_pos : wp[i] * neg_scale;

  eigen_interval_ = lambda_ / ((c1_ + c_mu_) * n * 10.0);
  history_length_ = 10 + int(std::ceil(30.0 * n / lambda_));

  mean_ = std::move(x0);
  sigma_ = opt_.sigma0;
  C_ = Eigen::MatrixXd::Identity(n_, n_);
  B_ = Eigen::MatrixXd::Identity(n_, n_);
  D_ = Eigen::VectorXd::Ones(n_);
  inv_sqrt_C_ = Eigen::MatrixXd::Identity(n_, n_);
  p_s_ = Eigen::VectorXd::Zero(n_);
  p_c_ = Eigen::VectorXd::Zero(n_);
  best_x_ = mean_;
  best_f_ = kInf;
  if (opt_.max_evaluations < lambda_) stop_reason_ = "max_evaluations";
}

double Cmaes::calcUniform() {
  return drawUniform(gen_);
}

double Cmaes::calcNormal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  const auto [first, second] = drawNormalPair(gen_);
  spare_normal_ = second;
  has_spare_normal_ = true;
  return first;
}

Eigen::VectorXd Cmaes::calcRepaired(Eigen::VectorXd y) const {
  for (int i = 0; i < n_; ++i) {
    const double lo = lo_[i], hi = hi_[i];
    if (y[i] >= lo && y[i] <= hi) continue;
    if (!std::isfinite(y[i])) {  // cannot be folded: the nearest bound (NaN: the lower one)
      y[i] = y[i] > hi ? hi : lo;
      continue;
    }
    // mirroring at lo and hi repeatedly = folding with period 2 (hi - lo)
    const double width = hi - lo;
    double t = std::fmod(y[i] - lo, 2.0 * width);  // exact; in (-2 width, 2 width)
    if (t < 0.0) t += 2.0 * width;
    if (t > width) t = 2.0 * width - t;
    y[i] = std::min(hi, std::max(lo, lo + t));
  }
  return y;
}

const std::vector<Eigen::VectorXd>& Cmaes::ask() {
  if (pending_)
    throw std::logic_error("Cmaes::ask called twice without tell: tell the pending generation");
  if (isDone())
    throw std::logic_error("Cmaes::ask called after the run is done (stop reason: " + stop_reason_ +
                           ")");
  candidates_.resize(lambda_);
  normals_.resize(lambda_);
  for (int k = 0; k < lambda_; ++k) {
    Eigen::VectorXd& z = normals_[k];
    z.resize(n_);
    for (int i = 0; i < n_; ++i) z[i] = calcNormal();
    const Eigen::VectorXd y = B_ * D_.cwiseProduct(z);
    candidates_[k] = calcRepaired(mean_ + sigma_ * y);
  }
  pending_ = true;
  return candidates_;
}

void Cmaes::tell(const std::vector<double>& f_in) {
  if (!pending_) throw std::logic_error("Cmaes::tell called without a pending ask");
  if (int(f_in.size()) != lambda_) {
    std::ostringstream s;
    s << "Cmaes::tell got " << f_in.size() << " objective values, expected lambda = " << lambda_;
    throw std::logic_error(s.str());
  }
  pending_ = false;
  std::vector<double> f(f_in);
  for (double& v : f)
    if (std::isnan(v)) v = kInf;
  std::vector<int> order(lambda_);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return f[a] < f[b]; });

  ++generation_;
  evaluations_ += lambda_;
  const int best = order[0];
  if (!has_best_ || f[best] < best_f_) {
    best_f_ = f[best];
    best_x_ = candidates_[best];
    has_best_ = true;
  }
  best_history_.push_back(f[best]);
  if (int(best_history_.size()) > history_length_) best_history_.erase(best_history_.begin());

  // sampled steps y_i = B D z_i (before the repair), in the order of rank
  Eigen::MatrixXd Y(n_, lambda_);
  for (int i = 0; i < lambda_; ++i) Y.col(i) = B_ * D_.cwiseProduct(normals_[order[i]]);

  // mean: the weighted mean of the mu best repaired points (a convex combination: in the box)
  Eigen::VectorXd m_new = Eigen::VectorXd::Zero(n_);
  for (int i = 0; i < mu_; ++i) m_new += w_[i] * candidates_[order[i]];
  m_new = m_new.cwiseMax(lo_).cwiseMin(hi_);
  const Eigen::VectorXd y_w = (m_new - mean_) / sigma_;  // the mean's actual shift / sigma
  mean_ = m_new;

  // step-size path and Heaviside
  p_s_ = (1.0 - c_s_) * p_s_ + std::sqrt(c_s_ * (2.0 - c_s_) * mu_eff_) * (inv_sqrt_C_ * y_w);
  const double ps_norm = p_s_.norm();
  const double ps_bias = std::sqrt(1.0 - std::pow(1.0 - c_s_, 2.0 * generation_));
  const bool h_s = ps_norm / ps_bias < (1.4 + 2.0 / (n_ + 1.0)) * chi_n_;

  // covariance: rank-one from the mean's path, rank-mu from the sampled steps
  p_c_ = (1.0 - c_c_) * p_c_;
  if (h_s) p_c_ += std::sqrt(c_c_ * (2.0 - c_c_) * mu_eff_) * y_w;
  Eigen::VectorXd w_o(lambda_);
  for (int i = 0; i < lambda_; ++i) {
    if (w_[i] >= 0.0) {
      w_o[i] = w_[i];
    } else {  // |C^-1/2 y_i|^2 = |z_i|^2 for a sampled step
      const double q = normals_[order[i]].squaredNorm();
      w_o[i] = q > 0.0 ? w_[i] * n_ / q : 0.0;
    }
  }
  const double delta_h = h_s ? 0.0 : c_c_ * (2.0 - c_c_);
  const double decay = 1.0 + c1_ * delta_h - c1_ - c_mu_ * w_.sum();
  Eigen::MatrixXd C_new = decay * C_ + c1_ * p_c_ * p_c_.transpose();
  C_new.noalias() += c_mu_ * (Y * w_o.asDiagonal() * Y.transpose());
  C_ = 0.5 * (C_new + C_new.transpose());

  // step size
  sigma_ *= std::exp((c_s_ / d_s_) * (ps_norm / chi_n_ - 1.0));

  if (evaluations_ - eigen_evaluations_ >= eigen_interval_) calcDecomposition();
  calcStop();
}

void Cmaes::calcDecomposition() {
  eigen_evaluations_ = evaluations_;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(C_);
  if (es.info() != Eigen::Success) {
    stop_reason_ = "condition_number";
    return;
  }
  const Eigen::VectorXd& ev = es.eigenvalues();  // ascending
  if (!ev.allFinite() || !(ev[0] > 0.0) || ev[n_ - 1] > kMaxCondition * ev[0]) {
    stop_reason_ = "condition_number";
    return;
  }
  B_ = es.eigenvectors();
  for (int j = 0; j < n_; ++j) {  // sign: the entry of largest magnitude (first of ties) positive
    int k = 0;
    for (int i = 1; i < n_; ++i)
      if (std::abs(B_(i, j)) > std::abs(B_(k, j))) k = i;
    if (B_(k, j) < 0.0) B_.col(j) = -B_.col(j);
  }
  D_ = ev.cwiseSqrt();
  inv_sqrt_C_ = B_ * D_.cwiseInverse().asDiagonal() * B_.transpose();
  inv_sqrt_C_ = (0.5 * (inv_sqrt_C_ + inv_sqrt_C_.transpose())).eval();
}

void Cmaes::calcStop() {
  if (!stop_reason_.empty()) return;
  if (int(best_history_.size()) >= history_length_) {
    const auto mm = std::minmax_element(best_history_.begin(), best_history_.end());
    if (*mm.second - *mm.first < opt_.tol_fun) {  // false for inf - inf = NaN
      stop_reason_ = "tol_fun";
      return;
    }
  }
  if (sigma_ * std::sqrt(C_.diagonal().maxCoeff()) < opt_.tol_x) {
    stop_reason_ = "tol_x";
    return;
  }
  if (!std::isfinite(sigma_) || !C_.allFinite()) {
    stop_reason_ = "condition_number";
    return;
  }
  if (evaluations_ > opt_.max_evaluations - lambda_) stop_reason_ = "max_evaluations";
}

CmaesResult minimizeCmaes(const std::function<double(const Eigen::VectorXd&)>& f,
                          Eigen::VectorXd x0, Eigen::VectorXd lo, Eigen::VectorXd hi,
                          const CmaesOptions& o) {
  Cmaes es(std::move(x0), std::move(lo), std::move(hi), o);
  std::vector<double> values;
  while (!es.isDone()) {
    const auto& xs = es.ask();
    values.resize(xs.size());
    for (size_t k = 0; k < xs.size(); ++k) values[k] = f(xs[k]);
    es.tell(values);
  }
  return {es.getBestX(), es.getBestF(), es.getEvaluations(), es.getStopReason()};
}

}  // namespace cpgwalk
