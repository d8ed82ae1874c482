// CMA-ES (optim/cmaes): convergence on standard functions, the box, determinism, misuse.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "optim/cmaes.hpp"

using namespace cpgwalk;

namespace {

using Vec = Eigen::VectorXd;
using Objective = std::function<double(const Vec&)>;
using Goal = std::function<bool(const Vec& best_x, double best_f)>;

double sphere(const Vec& x) {
  return x.squaredNorm();
}

double rosenbrock(const Vec& x) {
  double s = 0.0;
  for (int i = 0; i + 1 < x.size(); ++i)
    s += 100.0 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1.0 - x[i], 2);
  return s;
}

// Runs ask/tell until goal(best x, best f) holds; returns the evaluations used then, or -1 if
// the run stopped first. Tolerances off, so only the budget ends a run that does not get there.
int evaluationsToGoal(const Objective& f, const Goal& goal, Vec x0, Vec lo, Vec hi, double sigma0,
                      uint64_t seed, int budget) {
  CmaesOptions o;
  o.sigma0 = sigma0;
  o.seed = seed;
  o.max_evaluations = budget;
  o.tol_fun = 0.0;
  o.tol_x = 0.0;
  Cmaes es(std::move(x0), std::move(lo), std::move(hi), o);
  std::vector<double> v;
  while (!es.isDone()) {
    const auto& xs = es.ask();
    v.resize(xs.size());
    for (size_t k = 0; k < xs.size(); ++k) v[k] = f(xs[k]);
    es.tell(v);
    if (goal(es.getBestX(), es.getBestF())) return es.getEvaluations();
  }
  return -1;
}

Goal fBelow(double level) {
  return [level](const Vec&, double f) { return f < level; };
}

Goal xNear(Vec target, double tol) {
  return
      [target, tol](const Vec& x, double) { return (x - target).lpNorm<Eigen::Infinity>() < tol; };
}

// a deterministic 64-bit mix of the bits of x (splitmix64 steps)
uint64_t hashOf(const Vec& x) {
  uint64_t h = 0x9e3779b97f4a7c15ull;
  for (int i = 0; i < x.size(); ++i) {
    uint64_t b;
    std::memcpy(&b, &x[i], sizeof b);
    h ^= b;
    h += 0x9e3779b97f4a7c15ull;
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
    h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
    h ^= h >> 31;
  }
  return h;
}

}  // namespace

TEST_CASE("CMA-ES: sphere in 10-D reaches f < 1e-10") {
  const int n = 10;
  // measured 1640-1870 evaluations over seeds 1-5 (1640-1970 over seeds 1-20; lambda = 10);
  // 3000 leaves a 1.5x margin over the worst
  const int budget = 3000;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const int used = evaluationsToGoal(sphere, fBelow(1e-10), 3.0 * Vec::Ones(n),
                                       -5.0 * Vec::Ones(n), 5.0 * Vec::Ones(n), 2.0, seed, budget);
    INFO("seed " << seed << ": " << used << " evaluations");
    CHECK(used > 0);
  }
}

TEST_CASE("CMA-ES: with the default tolerances a run on the sphere stops by a tolerance") {
  const int n = 10;
  CmaesOptions o;
  o.sigma0 = 2.0;
  o.max_evaluations = 20000;
  const auto r =
      minimizeCmaes(sphere, 3.0 * Vec::Ones(n), -5.0 * Vec::Ones(n), 5.0 * Vec::Ones(n), o);
  INFO(r.stop_reason << " after " << r.evaluations);
  CHECK((r.stop_reason == "tol_fun" || r.stop_reason == "tol_x"));
  CHECK(r.evaluations < 20000);
  // tol_fun = 1e-12 over the window: the best f is below it by then
  CHECK(r.f < 1e-12);
  CHECK(r.f == sphere(r.x));
}

TEST_CASE("CMA-ES: Rosenbrock in 2-D and 5-D reaches (1, ..., 1) to 1e-6") {
  struct Case {
    int n, budget;
  };
  // measured (seeds 1-5): 2-D 456-726, 5-D 1824-2576 evaluations (seeds 1-20: up to 918 and
  // 2576); budgets about 1.5x the worst of 20 seeds
  for (const Case c : {Case{2, 1500}, Case{5, 4000}}) {
    for (uint64_t seed = 1; seed <= 5; ++seed) {
      const int used =
          evaluationsToGoal(rosenbrock, xNear(Vec::Ones(c.n), 1e-6), -1.0 * Vec::Ones(c.n),
                            -5.0 * Vec::Ones(c.n), 5.0 * Vec::Ones(c.n), 1.0, seed, c.budget);
      INFO("n = " << c.n << ", seed " << seed << ": " << used << " evaluations");
      CHECK(used > 0);
    }
  }
}

TEST_CASE("CMA-ES: an optimum at the box corner is found and no candidate leaves the box") {
  const int n = 5;
  const Vec lo = -5.0 * Vec::Ones(n), hi = 5.0 * Vec::Ones(n);
  const Vec centre = 6.0 * Vec::Ones(n);  // outside: the constrained minimum is the corner hi
  const Objective f = [&](const Vec& x) { return (x - centre).squaredNorm(); };
  CmaesOptions o;
  o.sigma0 = 3.0;  // large against the box: many samples fall outside and are mirrored
  o.max_evaluations = 2500;
  o.tol_fun = 0.0;
  o.tol_x = 0.0;
  Cmaes es(Vec::Zero(n), lo, hi, o);
  std::vector<double> v;
  int outside = 0, reached = -1;
  while (!es.isDone() && reached < 0) {
    const auto& xs = es.ask();
    v.resize(xs.size());
    for (size_t k = 0; k < xs.size(); ++k) {
      if ((xs[k].array() < lo.array()).any() || (xs[k].array() > hi.array()).any()) ++outside;
      v[k] = f(xs[k]);
    }
    es.tell(v);
    const Vec& m = es.getMean();
    if ((m.array() < lo.array()).any() || (m.array() > hi.array()).any()) ++outside;
    if ((es.getBestX() - hi).lpNorm<Eigen::Infinity>() < 1e-6) reached = es.getEvaluations();
  }
  INFO("reached the corner to 1e-6 after " << reached << " evaluations");
  CHECK(outside == 0);
  // measured 1016 evaluations (seed 1; 944-1272 over seeds 1-20); the budget 2500 is a 2x margin
  CHECK(reached > 0);
}

TEST_CASE("CMA-ES: a sample far outside the box is folded back inside") {
  // sigma0 = 1000 on a box of width 1: samples land hundreds of widths away
  const int n = 3;
  CmaesOptions o;
  o.sigma0 = 1000.0;
  Cmaes es(0.5 * Vec::Ones(n), Vec::Zero(n), Vec::Ones(n), o);
  for (const Vec& x : es.ask()) {
    CHECK((x.array() >= 0.0).all());
    CHECK((x.array() <= 1.0).all());
  }
}

TEST_CASE("CMA-ES: the same seed gives the same run bit for bit, another seed another run") {
  const int n = 5;
  const Vec lo = -5.0 * Vec::Ones(n), hi = 5.0 * Vec::Ones(n), x0 = -1.0 * Vec::Ones(n);
  CmaesOptions o;
  o.sigma0 = 1.0;
  o.max_evaluations = 1000;  // short: determinism is exercised from the first generation on
  const auto a = minimizeCmaes(rosenbrock, x0, lo, hi, o);
  const auto b = minimizeCmaes(rosenbrock, x0, lo, hi, o);
  CHECK(a.x == b.x);
  CHECK(a.f == b.f);
  CHECK(a.evaluations == b.evaluations);
  o.seed = 2;
  const auto c = minimizeCmaes(rosenbrock, x0, lo, hi, o);
  CHECK(a.x != c.x);
  CHECK(a.f != c.f);

  // and the first generations differ candidate by candidate
  CmaesOptions o1, o2;
  o2.seed = 2;
  Cmaes e1(x0, lo, hi, o1), e2(x0, lo, hi, o2);
  const auto g1 = e1.ask();
  const auto g2 = e2.ask();
  REQUIRE(g1.size() == g2.size());
  for (size_t k = 0; k < g1.size(); ++k) CHECK(g1[k] != g2[k]);
}

TEST_CASE("CMA-ES: ask/tell misuse throws std::logic_error") {
  const int n = 3;
  CmaesOptions o;
  Cmaes es(Vec::Zero(n), -Vec::Ones(n), Vec::Ones(n), o);
  const int lambda = es.getLambda();
  CHECK(lambda == 4 + int(std::floor(3 * std::log(3.0))));
  CHECK_THROWS_AS(es.tell(std::vector<double>(lambda, 1.0)), std::logic_error);  // no ask yet
  es.ask();
  CHECK_THROWS_WITH(es.ask(), Catch::Contains("twice"));
  CHECK_THROWS_AS(es.ask(), std::logic_error);
  CHECK_THROWS_WITH(es.tell(std::vector<double>(lambda + 1, 1.0)), Catch::Contains("lambda"));
  CHECK_THROWS_AS(es.tell(std::vector<double>(lambda - 1, 1.0)), std::logic_error);
  CHECK_NOTHROW(es.tell(std::vector<double>(lambda, 1.0)));  // still pending after the errors
  CHECK(es.getEvaluations() == lambda);
  CHECK(es.getGeneration() == 1);

  // a budget below one generation: done at once, and ask refuses
  o.max_evaluations = lambda - 1;
  Cmaes done(Vec::Zero(n), -Vec::Ones(n), Vec::Ones(n), o);
  CHECK(done.isDone());
  CHECK(done.getStopReason() == "max_evaluations");
  CHECK_THROWS_AS(done.ask(), std::logic_error);
}

TEST_CASE("CMA-ES: the budget is never exceeded") {
  // 95 is not a multiple of lambda = 10: the run stops when the next generation would exceed it
  CmaesOptions o;
  o.max_evaluations = 95;
  const auto r = minimizeCmaes(sphere, Vec::Ones(10), -5.0 * Vec::Ones(10), 5.0 * Vec::Ones(10), o);
  CHECK(r.stop_reason == "max_evaluations");
  CHECK(r.evaluations == 90);
}

TEST_CASE("CMA-ES: invalid options and inputs throw std::invalid_argument naming the field") {
  const Vec x0 = Vec::Zero(2), lo = -Vec::Ones(2), hi = Vec::Ones(2);
  auto bad = [&](CmaesOptions o, const char* field) {
    INFO(field);
    CHECK_THROWS_AS(o.validate(), std::invalid_argument);
    CHECK_THROWS_WITH(o.validate(), Catch::Contains(std::string("CmaesOptions.") + field));
    CHECK_THROWS_WITH(Cmaes(x0, lo, hi, o), Catch::Contains(field));
  };
  CmaesOptions o;
  CHECK_NOTHROW(o.validate());
  o.lambda = 1;
  bad(o, "lambda");
  o = {};
  o.lambda = -3;
  bad(o, "lambda");
  o = {};
  o.sigma0 = 0.0;
  bad(o, "sigma0");
  o = {};
  o.sigma0 = std::numeric_limits<double>::quiet_NaN();
  bad(o, "sigma0");
  o = {};
  o.max_evaluations = 0;
  bad(o, "max_evaluations");
  o = {};
  o.tol_fun = -1.0;
  bad(o, "tol_fun");
  o = {};
  o.tol_x = std::numeric_limits<double>::infinity();
  bad(o, "tol_x");

  o = {};
  o.lambda = -3;
  CHECK_THROWS_WITH(o.validate(), Catch::Contains("-3"));
  o = {};
  o.sigma0 = -2.5;
  CHECK_THROWS_WITH(o.validate(), Catch::Contains("-2.5") && Catch::Contains("> 0"));

  o = {};
  CHECK_THROWS_AS(Cmaes(Vec::Zero(3), lo, hi, o), std::invalid_argument);  // sizes
  CHECK_THROWS_AS(Cmaes(Vec(), Vec(), Vec(), o), std::invalid_argument);   // empty
  CHECK_THROWS_WITH(Cmaes(Vec::Constant(2, 1.5), lo, hi, o), Catch::Contains("x0[0]"));
  CHECK_THROWS_WITH(Cmaes(x0, lo, lo, o), Catch::Contains("hi[0]"));
  Vec lo_inf = lo;
  lo_inf[1] = -std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(Cmaes(x0, lo_inf, hi, o), Catch::Contains("lo[1]"));
}

TEST_CASE("CMA-ES: NaN objective values count as worst and the run still converges") {
  const int n = 10;
  int nans = 0, calls = 0;
  // a quarter of all points, chosen by a hash of their bits, has no value
  const Objective f = [&](const Vec& x) {
    ++calls;
    if (hashOf(x) % 4 == 0) {
      ++nans;
      return std::numeric_limits<double>::quiet_NaN();
    }
    return sphere(x);
  };
  // measured 2660 evaluations (seed 1; 2140-2660 over seeds 1-20) against 1860 without NaNs;
  // 4000 is a 1.5x margin
  const int used = evaluationsToGoal(f, fBelow(1e-10), 3.0 * Vec::Ones(n), -5.0 * Vec::Ones(n),
                                     5.0 * Vec::Ones(n), 2.0, 1, 4000);
  INFO(used << " evaluations, " << nans << " of " << calls << " NaN");
  CHECK(used > 0);
  CHECK(nans > calls / 8);

  // a generation of NaN only: no crash, the best stays +inf, the run goes on
  CmaesOptions o;
  Cmaes es(Vec::Zero(n), -Vec::Ones(n), Vec::Ones(n), o);
  es.ask();
  es.tell(std::vector<double>(es.getLambda(), std::numeric_limits<double>::quiet_NaN()));
  CHECK(es.getBestF() == std::numeric_limits<double>::infinity());
  CHECK(!es.isDone());
  CHECK(es.getMean().allFinite());
}
