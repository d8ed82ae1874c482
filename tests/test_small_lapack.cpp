// linalg/small_lapack: the program's dgetrf/dgetri for small matrices against the real LAPACK,
// bit for bit, on matrices chosen to reach every branch (pivot ties, exact zeros, singular
// factors, pivots below DLAMCH('S'), huge and tiny scales, signed zeros, infinities, NaN), and
// Simbody's 6x6 inverse going through them.
#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "linalg/small_lapack.hpp"
#include "robot/model.hpp"

using namespace cpgwalk;

namespace {

using GetrfFn = void (*)(const int*, const int*, double*, const int*, int*, int*);
using GetriFn = void (*)(const int*, double*, const int*, const int*, double*, const int*, int*);

// Debian's liblapack3 itself, not the program's definitions
struct RealLapack {
  GetrfFn getrf = nullptr;
  GetriFn getri = nullptr;
  RealLapack() {
    void* h = dlopen("liblapack.so.3", RTLD_NOW | RTLD_LOCAL);
    REQUIRE(h != nullptr);
    getrf = reinterpret_cast<GetrfFn>(dlsym(h, "dgetrf_"));
    getri = reinterpret_cast<GetriFn>(dlsym(h, "dgetri_"));
    REQUIRE(getrf != nullptr);
    REQUIRE(getri != nullptr);
  }
};

// the same bits, or both NaN: which NaN an operation on two NaNs returns depends on the order
// of the operands in the machine code (x86 returns the first), which the Fortran compiler chose
bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0 && !(std::isnan(a[i]) && std::isnan(b[i])))
      return false;
  return true;
}

// a random matrix of one of the kinds, column-major n x n in an lda x n block (lda > n: padding
// rows that hold a marker)
std::vector<double> makeMatrix(std::mt19937_64& rng, int n, int lda, int kind) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> small(-2, 2), pick(0, n - 1), expo(-320, 300);
  std::vector<double> a(lda * n, 12345.0);
  auto A = [&](int i, int j) -> double& { return a[i + j * lda]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) A(i, j) = u(rng);
  switch (kind) {
    case 0:  // uniform
      break;
    case 1:  // small integers: exact ties of |pivot|, exact zeros, singular factors
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) A(i, j) = small(rng);
      break;
    case 2: {  // symmetric positive definite, like an articulated inertia
      std::vector<double> b(a);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          double s = i == j ? 1e-3 : 0.0;
          for (int k = 0; k < n; ++k) s += b[k + i * lda] * b[k + j * lda];
          A(i, j) = s;
        }
      break;
    }
    case 3:  // rows and columns scaled by powers of ten: tiny pivots (below DLAMCH('S')), huge
      for (int j = 0; j < n; ++j) {
        const double c = std::pow(10.0, expo(rng) / 4);
        for (int i = 0; i < n; ++i) A(i, j) *= c;
      }
      for (int i = 0; i < n; ++i) {
        const double r = std::pow(10.0, expo(rng));
        for (int j = 0; j < n; ++j) A(i, j) *= r;
      }
      break;
    default: {  // special values in random places
      const double special[] = {0.0,
                                -0.0,
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN(),
                                -std::numeric_limits<double>::quiet_NaN(),
                                DBL_MIN / 4,
                                -DBL_MIN,
                                DBL_MAX,
                                1.0};
      std::uniform_int_distribution<int> which(0, 9), count(1, n);
      for (int c = count(rng); c > 0; --c) A(pick(rng), pick(rng)) = special[which(rng)];
      break;
    }
  }
  return a;
}

}  // namespace

TEST_CASE("the small dgetrf and dgetri give LAPACK's bits for every size up to 8", "[lapack]") {
  const RealLapack real;
  std::mt19937_64 rng(20261217);
  long compared = 0, singular = 0, nonfinite = 0;
  for (int n = 1; n <= kMaxSmallLapackN; ++n)
    for (int kind = 0; kind < 5; ++kind)
      for (int rep = 0; rep < 1500; ++rep) {
        const int lda = n;
        const std::vector<double> a0 = makeMatrix(rng, n, lda, kind);
        // the factorisation
        std::vector<double> a_real = a0, a_small = a0;
        std::vector<int> piv_real(n, -7), piv_small(n, -7);
        int info_real = -99, info_small = -99;
        real.getrf(&n, &n, a_real.data(), &lda, piv_real.data(), &info_real);
        calcSmallGetrf(n, a_small.data(), piv_small.data(), &info_small);
        INFO("n = " << n << ", kind " << kind << ", case " << rep);
        REQUIRE(info_small == info_real);
        REQUIRE(piv_small == piv_real);
        REQUIRE(sameBits(a_small, a_real));
        // the inverse from LAPACK's factors (also when a factor is singular: info > 0)
        std::vector<double> w_real(n, -5.0), w_small(n, -5.0);
        const int lwork = n;
        info_real = info_small = -99;
        real.getri(&n, a_real.data(), &lda, piv_real.data(), w_real.data(), &lwork, &info_real);
        calcSmallGetri(n, a_small.data(), piv_real.data(), w_small.data(), &info_small);
        REQUIRE(info_small == info_real);
        if (!sameBits(a_small, a_real))
          for (size_t k = 0; k < a0.size(); ++k)
            UNSCOPED_INFO(k << ": " << a0[k] << " -> " << a_real[k] << " / " << a_small[k]);
        REQUIRE(sameBits(a_small, a_real));
        REQUIRE(sameBits(w_small, w_real));
        ++compared;
        singular += info_real > 0;
        for (double x : a_real) nonfinite += !std::isfinite(x);
      }
  // the cases reached what they are for
  CHECK(compared == 8 * 5 * 1500);
  CHECK(singular > 1000);
  CHECK(nonfinite > 1000);
}

TEST_CASE("Simbody's 6x6 inverse goes through the small code and is LAPACK's", "[lapack]") {
  // a 6x6 through SimTK::lapackInverse, as the Free mobilizer's articulated inertia is
  SimTK::Mat66 m;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) m(i, j) = u(rng) + (i == j ? 3.0 : 0.0);
  const long before = getSmallLapackCalls();
  const SimTK::Mat66 inv = SimTK::lapackInverse(m);
  CHECK(getSmallLapackCalls() == before + 2);  // the program's dgetrf_ and dgetri_ served it
  // the same bits as the real LAPACK
  const RealLapack real;
  std::vector<double> a(36);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) a[i + 6 * j] = m(i, j);
  int n = 6, info = 0;
  std::vector<int> piv(6);
  std::vector<double> w(6);
  real.getrf(&n, &n, a.data(), &n, piv.data(), &info);
  real.getri(&n, a.data(), &n, piv.data(), w.data(), &n, &info);
  REQUIRE(info == 0);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) CHECK(std::memcmp(&inv(i, j), &a[i + 6 * j], sizeof(double)) == 0);
  // and a walk's realize uses it once per stage Acceleration (the trunk's Free mobilizer)
  const Params p = defaultParams();
  RobotModel model(p);
  SimTK::State s = model.makeInitialState();
  s.updQ()[0] += 0.0;  // invalidates Stage::Position
  const long walk_before = getSmallLapackCalls();
  model.system().realize(s, SimTK::Stage::Acceleration);
  CHECK(getSmallLapackCalls() == walk_before + 2);
}

// the program's dgetrf_ and dgetri_ as SimTKlapack.h declares them
TEST_CASE("calls the small code does not serve go to LAPACK", "[lapack]") {
  const RealLapack real;
  std::mt19937_64 rng(3);
  // n = 12, a 6x6 with lda = 8, a 5x6 (m != n), and getri with the minimum work of n = 12
  for (auto [m, n, lda] : {std::array<int, 3>{12, 12, 12}, {6, 6, 8}, {5, 6, 5}}) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> a0(lda * n);  // m x n in lda x n (lda >= m)
    for (double& x : a0) x = u(rng);
    std::vector<double> a_real = a0, a_prog = a0;
    std::vector<int> piv_real(std::min(m, n)), piv_prog(std::min(m, n));
    int info_real = -1, info_prog = -1;
    const long before = getSmallLapackCalls();
    real.getrf(&m, &n, a_real.data(), &lda, piv_real.data(), &info_real);
    dgetrf_(m, n, a_prog.data(), lda, piv_prog.data(), info_prog);
    INFO("m = " << m << ", n = " << n << ", lda = " << lda);
    CHECK(getSmallLapackCalls() == before);
    CHECK(info_prog == info_real);
    CHECK(piv_prog == piv_real);
    CHECK(std::memcmp(a_prog.data(), a_real.data(), a0.size() * sizeof(double)) == 0);
    if (m != n) continue;
    std::vector<double> w_real(n), w_prog(n);
    real.getri(&n, a_real.data(), &lda, piv_real.data(), w_real.data(), &n, &info_real);
    dgetri_(n, a_prog.data(), lda, piv_prog.data(), w_prog.data(), n, info_prog);
    CHECK(getSmallLapackCalls() == before);
    CHECK(info_prog == info_real);
    CHECK(std::memcmp(a_prog.data(), a_real.data(), a0.size() * sizeof(double)) == 0);
  }
}
