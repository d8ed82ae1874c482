#pragma once
// CMA-ES, the covariance matrix adaptation evolution strategy, for minimisation in a box.
//
// The (mu/mu_w, lambda)-CMA-ES of Hansen, "The CMA Evolution Strategy: A Tutorial"
// (arXiv:1604.00772, 2016), with the default strategy parameters of its Table 1 (including the
// negative recombination weights of the "active" covariance update given there). Per generation
// g, with n the dimension, m the mean, sigma the step size, C = B D^2 B^T the covariance:
//
//   sample   z_k ~ N(0, I),  y_k = B D z_k,  x_k = repair(m + sigma y_k),  k = 1..lambda
//   rank     f(x_1:lambda) <= ... <= f(x_lambda:lambda)   (NaN = +inf; ties: lower index first)
//   mean     m' = sum_{i<=mu} w_i x_i:lambda  (repaired points: a convex combination, in the box)
//            y_w = (m' - m) / sigma  (the mean's actual shift)
//   CSA      p_s <- (1 - c_s) p_s + sqrt(c_s (2 - c_s) mu_eff) C^-1/2 y_w
//            sigma <- sigma exp((c_s / d_s) (|p_s| / E|N(0,I)| - 1))
//   path     p_c <- (1 - c_c) p_c + h_s sqrt(c_c (2 - c_c) mu_eff) y_w,
//            h_s = [|p_s| / sqrt(1 - (1 - c_s)^(2(g+1))) < (1.4 + 2/(n+1)) E|N(0,I)|]
//   C        C <- (1 + c_1 (1 - h_s) c_c (2 - c_c) - c_1 - c_mu sum_j w_j) C
//                 + c_1 p_c p_c^T + c_mu sum_{i<=lambda} w_i^o y_i:lambda y_i:lambda^T,
//            w_i^o = w_i if w_i >= 0, else w_i n / |C^-1/2 y_i:lambda|^2 = w_i n / |z_i:lambda|^2
//
// with w'_i = ln((lambda+1)/2) - ln i, mu = floor(lambda/2), w_i = w'_i / sum_{j<=mu} w'_j for
// i <= mu and the negative ones scaled to min(1 + c_1/c_mu, 1 + 2 mu_eff^-/(mu_eff + 2),
// (1 - c_1 - c_mu)/(n c_mu)) / sum_{j>mu} |w'_j|; mu_eff = 1 / sum_{i<=mu} w_i^2;
// c_s = (mu_eff + 2)/(n + mu_eff + 5), d_s = 1 + 2 max(0, sqrt((mu_eff - 1)/(n + 1)) - 1) + c_s,
// c_c = (4 + mu_eff/n)/(n + 4 + 2 mu_eff/n), c_1 = 2/((n + 1.3)^2 + mu_eff),
// c_mu = min(1 - c_1, 2 (mu_eff - 2 + 1/mu_eff)/((n + 2)^2 + mu_eff)), c_m = 1.
// C is symmetrised after each update; B, D (and C^-1/2) are recomputed lazily, once at least
// lambda / ((c_1 + c_mu) n 10) evaluations have passed since the last decomposition (the
// tutorial's rule; every generation for small n), with eigenpairs in ascending order of
// eigenvalue and each eigenvector's sign fixed (largest-magnitude entry positive).
//
// Box handling: a sampled point is mirrored at the bounds (repeatedly, i.e. folded with period
// 2 (hi - lo)) and then clamped; the repaired point is the candidate handed out and the point
// the mean moves to, so every candidate and the mean stay inside [lo, hi]. The paths p_s and
// p_c follow that actual mean shift, so when the bounds cut the steps short, |p_s| is short and
// sigma shrinks. The rank-mu term uses the sampled steps y_i = B D z_i (what N(0, C) drew,
// before the repair). Without a bound in the way all this is the tutorial's algorithm exactly.
// Why not the repaired steps in the rank-mu term too: they shrink C by the repair itself, and
// once the spread reaches the box size sigma and C drift apart without limit (sigma up, C down,
// the spread stuck at the box size: seen with an optimum at a box corner).
// An optimum on a bound is a kink of the mirrored objective: C shrinks fast along that axis,
// so with many coordinates on bounds and the rest weak (ill-conditioned), a run can end early
// ("condition_number", or a weak coordinate left short of its optimum); restart from getBestX.
//
// Randomness: one std::mt19937_64 seeded with CmaesOptions::seed; uniforms
// double(gen() >> 11) * 2^-53, normals by Box-Muller (both values of a pair used). No
// std::*_distribution, so a run is bit-reproducible for the same compiler, flags and libm.
//
// Use (ask/tell, so that a generation is evaluated in parallel by the caller):
//   Cmaes es(x0, lo, hi, options);
//   while (!es.isDone()) { const auto& xs = es.ask(); ...f[k] = f(xs[k])...; es.tell(f); }
// Inputs: x0, lo, hi (one value per coordinate, lo < hi, x0 in [lo, hi]), the options.
// State: m, sigma, C (B, D), the paths p_s, p_c, the generation and evaluation counters, the
// best point so far. Outputs: the best point ever evaluated and its f, the final mean and sigma,
// the stop reason.
// Limits: full covariance, O(n^2) memory and O(n^3) per decomposition, so meant for n up to a
// few hundred; a local optimiser (no restarts, no population growth); f is assumed
// deterministic (noise is not handled); a whole generation is always evaluated, so the run
// stops when the next generation would exceed max_evaluations (up to lambda - 1 evaluations of
// the budget stay unused).

#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "util/random.hpp"

namespace cpgwalk {

struct CmaesOptions {
  int lambda = 0;              // population size, >= 2 (0 = the default 4 + floor(3 ln n)) [-]
  double sigma0 = 0.3;         // initial step size, in the units of x (the caller normalises to
                               // [0,1]^n), finite and > 0
  uint64_t seed = 1;           // the only source of randomness
  int max_evaluations = 1000;  // budget of objective evaluations, >= 1 [-]
  double tol_fun = 1e-12;      // stop when the best f of each of the last 10 + ceil(30 n / lambda)
                               // generations spans less than this [unit of f], >= 0 (0 = off)
  double tol_x = 1e-12;        // stop when sigma * max(sqrt(diag C)) < tol_x [unit of x], >= 0
  // throws std::invalid_argument naming the bad field, its value and the allowed range
  void validate() const;
};

class Cmaes {
 public:
  // x0 in [lo, hi] componentwise, lo < hi, all finite, same size n >= 1; the options valid.
  // Throws std::invalid_argument otherwise. If max_evaluations < lambda the run is done at once.
  Cmaes(Eigen::VectorXd x0, Eigen::VectorXd lo, Eigen::VectorXd hi, CmaesOptions o);

  // The next generation's lambda candidates, each inside [lo, hi]; valid until the next call.
  // Throws std::logic_error if called twice without tell() or when isDone().
  const std::vector<Eigen::VectorXd>& ask();
  // Their objective values (to be minimised), in the order of ask(); NaN counts as +inf (worst).
  // Throws std::logic_error without a pending ask() or if f.size() != lambda.
  void tell(const std::vector<double>& f);

  bool isDone() const { return !stop_reason_.empty(); }  // budget used or a tolerance met
  // "" while running, else "max_evaluations", "tol_fun", "tol_x" or "condition_number"
  // (cond(C) > 1e14 or a non-positive eigenvalue of C: the numerics have run out)
  std::string getStopReason() const { return stop_reason_; }
  int getEvaluations() const { return evaluations_; }          // objective values told so far
  int getGeneration() const { return generation_; }            // completed ask/tell rounds
  int getLambda() const { return lambda_; }                    // population size in use
  double getSigma() const { return sigma_; }                   // current step size [unit of x]
  const Eigen::VectorXd& getBestX() const { return best_x_; }  // best ever evaluated (x0 before)
  double getBestF() const { return best_f_; }  // its f (+inf before the first tell or if all NaN)
  const Eigen::VectorXd& getMean() const { return mean_; }     // current mean m
  const Eigen::MatrixXd& getCovariance() const { return C_; }  // current C (sigma^2 C: spread)

 private:
  double calcUniform();                                   // in [0, 1)
  double calcNormal();                                    // N(0, 1), Box-Muller
  Eigen::VectorXd calcRepaired(Eigen::VectorXd y) const;  // mirrored into [lo, hi]
  void calcDecomposition();                               // B, D, C^-1/2 from C; may set the stop
  void calcStop();                                        // sets stop_reason_ after a generation

  // problem
  int n_;                    // dimension
  Eigen::VectorXd lo_, hi_;  // box bounds [unit of x]
  CmaesOptions opt_;         // options as given (lambda resolved into lambda_)
  // strategy parameters (fixed)
  int lambda_, mu_;         // population size, number of parents
  Eigen::VectorXd w_;       // lambda recombination weights, sum of the first mu = 1, rest <= 0
  double mu_eff_;           // variance-effective selection mass of the positive weights
  double c_s_, d_s_;        // CSA learning rate and damping
  double c_c_, c1_, c_mu_;  // rank-one path learning rate, rank-one and rank-mu learning rates
  double chi_n_;            // E|N(0, I)| ~ sqrt(n) (1 - 1/(4n) + 1/(21 n^2))
  double eigen_interval_;   // evaluations between decompositions
  // state
  Eigen::VectorXd mean_;           // m [unit of x]
  double sigma_;                   // step size [unit of x]
  Eigen::MatrixXd C_;              // covariance (dimensionless shape; sigma^2 C is the spread)
  Eigen::MatrixXd B_;              // eigenvectors of C (columns)
  Eigen::VectorXd D_;              // square roots of the eigenvalues of C
  Eigen::MatrixXd inv_sqrt_C_;     // B D^-1 B^T
  int eigen_evaluations_ = 0;      // evaluations at the last decomposition
  Eigen::VectorXd p_s_, p_c_;      // evolution paths of CSA and of the rank-one update
  RandomEngine gen_;               // the random number generator (util/random.hpp)
  bool has_spare_normal_ = false;  // spare_normal_ not yet used
  double spare_normal_ = 0.0;      // second value of the last Box-Muller pair
  std::vector<Eigen::VectorXd> candidates_;  // the pending generation (repaired points)
  std::vector<Eigen::VectorXd> normals_;     // their sampled z (before the repair)
  bool pending_ = false;                     // ask() called, tell() not yet
  std::vector<double> best_history_;         // best f of each generation, the last tol_fun window
  int history_length_;                       // 10 + ceil(30 n / lambda)
  int generation_ = 0;                       // completed tell() calls
  int evaluations_ = 0;                      // objective values told
  Eigen::VectorXd best_x_;                   // best point evaluated [unit of x] (x0 before)
  double best_f_;                            // its f (NaN stored as +inf)
  bool has_best_ = false;                    // best_x_ is an evaluated point
  std::string stop_reason_;                  // "" while running
};

// One full run on a function (serial evaluation): convenience for tests and small problems.
struct CmaesResult {
  Eigen::VectorXd x;        // best point evaluated
  double f;                 // its objective value
  int evaluations;          // objective evaluations used
  std::string stop_reason;  // Cmaes::getStopReason at the end
};
CmaesResult minimizeCmaes(const std::function<double(const Eigen::VectorXd&)>& f,
                          Eigen::VectorXd x0, Eigen::VectorXd lo, Eigen::VectorXd hi,
                          const CmaesOptions& o);

}  // namespace cpgwalk
