#include "linalg/small_lapack.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <type_traits>
#include <utility>

namespace cpgwalk {

namespace {

std::atomic<long> small_calls{0};
std::atomic<bool> small_enabled{true};  // setSmallLapackEnabled

// BLAS's alpha = -1, read at run time: the compiler must multiply by it (as the Fortran does
// with its argument), not negate (which would flip the sign of a NaN differently)
volatile double minus_one = -1.0;

// The routines below take their sizes as template arguments (the leading dimension is the
// matrix's order, as Simbody's calls have it), so that the compiler unrolls the loops; the
// loops and their tests are the reference code's, in its order.

// column-major element (i, j), 0-based, of a matrix with leading dimension LDA
template <int LDA>
inline double& at(double* a, int i, int j) {
  return a[i + j * LDA];
}

// IDAMAX(n, x, 1): the first index (1-based) of the largest |x_i|
template <int N>
int idamax(const double* x) {
  int imax = 1;
  double dmax = std::fabs(x[0]);
  for (int i = 1; i < N; ++i)
    if (std::fabs(x[i]) > dmax) {
      imax = i + 1;
      dmax = std::fabs(x[i]);
    }
  return imax;
}

// DSCAL(n, da, x, 1)
template <int N>
void dscal(double da, double* x) {
  if (N <= 0 || da == 1.0) return;
  for (int i = 0; i < N; ++i) x[i] = da * x[i];
}

// DLASWP(n, A, lda, k1, k2, ipiv, 1): row interchanges k1..k2 (1-based) on n columns
template <int N, int K1, int K2, int LDA>
void dlaswp(double* a, const int* ipiv) {
  for (int j = 0; j < N; ++j)
    for (int i = K1; i <= K2; ++i) {
      const int ip = ipiv[i - 1];
      if (ip != i) std::swap(at<LDA>(a, i - 1, j), at<LDA>(a, ip - 1, j));
    }
}

// DTRSM('L', 'L', 'N', 'U', m, n, 1, A, lda, B, lda): B := inv(L) B, L unit lower
template <int M, int N, int LDA>
void dtrsmLowerUnit(const double* a, double* b) {
  for (int j = 0; j < N; ++j)
    for (int k = 0; k < M; ++k) {
      const double bkj = b[k + j * LDA];
      if (bkj != 0.0)
        for (int i = k + 1; i < M; ++i) b[i + j * LDA] = b[i + j * LDA] - bkj * a[i + k * LDA];
    }
}

// DGEMM('N', 'N', m, n, k, -1, A, lda, B, lda, 1, C, lda): C := C - A B
template <int M, int N, int K, int LDA>
void dgemmMinus(const double* a, const double* b, double* c) {
  if (M == 0 || N == 0 || K == 0) return;
  const double alpha = minus_one;
  for (int j = 0; j < N; ++j)
    for (int l = 0; l < K; ++l) {
      const double temp = alpha * b[l + j * LDA];
      for (int i = 0; i < M; ++i) c[i + j * LDA] = c[i + j * LDA] + temp * a[i + l * LDA];
    }
}

// DGETRF2(m, n, A, lda, ipiv, info): the recursive LU with partial pivoting
template <int M, int N, int LDA>
int dgetrf2(double* a, int* ipiv) {
  if constexpr (M == 0 || N == 0) {
    return 0;
  } else if constexpr (M == 1) {
    ipiv[0] = 1;
    return a[0] == 0.0 ? 1 : 0;
  } else if constexpr (N == 1) {
    const double sfmin = DBL_MIN;  // DLAMCH('S')
    const int i = idamax<M>(a);
    ipiv[0] = i;
    if (a[i - 1] == 0.0) return 1;
    if (i != 1) std::swap(a[0], a[i - 1]);
    if (std::fabs(a[0]) >= sfmin)
      dscal<M - 1>(1.0 / a[0], a + 1);
    else
      for (int r = 1; r < M; ++r) a[r] = a[r] / a[0];
    return 0;
  } else {
    constexpr int kMin = M < N ? M : N, N1 = kMin / 2, N2 = N - N1;
    int info = 0;
    int iinfo = dgetrf2<M, N1, LDA>(a, ipiv);
    if (info == 0 && iinfo > 0) info = iinfo;
    dlaswp<N2, 1, N1, LDA>(&at<LDA>(a, 0, N1), ipiv);
    dtrsmLowerUnit<N1, N2, LDA>(a, &at<LDA>(a, 0, N1));
    dgemmMinus<M - N1, N2, N1, LDA>(&at<LDA>(a, N1, 0), &at<LDA>(a, 0, N1), &at<LDA>(a, N1, N1));
    iinfo = dgetrf2<M - N1, N2, LDA>(&at<LDA>(a, N1, N1), ipiv + N1);
    if (info == 0 && iinfo > 0) info = iinfo + N1;
    for (int i = N1; i < kMin; ++i) ipiv[i] += N1;
    dlaswp<N1, N1 + 1, kMin, LDA>(a, ipiv);
    return info;
  }
}

// DTRMV('U', 'N', 'N', n, A, lda, x, 1): x := U x
template <int N, int LDA>
void dtrmvUpper(const double* a, double* x) {
  for (int j = 0; j < N; ++j)
    if (x[j] != 0.0) {
      const double temp = x[j];
      for (int i = 0; i < j; ++i) x[i] = x[i] + temp * a[i + j * LDA];
      x[j] = x[j] * a[j + j * LDA];
    }
}

// DTRTI2's loop from column J on: inv(U) column by column
template <int N, int J>
void dtrti2Columns(double* a) {
  if constexpr (J < N) {
    at<N>(a, J, J) = 1.0 / at<N>(a, J, J);
    const double ajj = -at<N>(a, J, J);
    dtrmvUpper<J, N>(a, &at<N>(a, 0, J));
    dscal<J>(ajj, &at<N>(a, 0, J));
    dtrti2Columns<N, J + 1>(a);
  }
}

// DTRTRI('U', 'N', n, A, lda, info) for n < 64: the zero-pivot test, then DTRTI2
template <int N>
int dtrtriUpper(double* a) {
  for (int i = 0; i < N; ++i)
    if (at<N>(a, i, i) == 0.0) return i + 1;
  dtrti2Columns<N, 0>(a);
  return 0;
}

// DGEMV('N', m, n, -1, A, lda, x, 1, 1, y, 1): y := y - A x
template <int M, int N, int LDA>
void dgemvMinus(const double* a, const double* x, double* y) {
  if (M == 0 || N == 0) return;
  const double alpha = minus_one;
  for (int j = 0; j < N; ++j) {
    const double temp = alpha * x[j];
    for (int i = 0; i < M; ++i) y[i] = y[i] + temp * a[i + j * LDA];
  }
}

// DGETRI's unblocked loop from column J down to 0: solve inv(A) L = inv(U) column by column
template <int N, int J>
void dgetriColumns(double* a, double* work) {
  if constexpr (J >= 0) {
    for (int i = J + 1; i < N; ++i) {
      work[i] = at<N>(a, i, J);
      at<N>(a, i, J) = 0.0;
    }
    if constexpr (J < N - 1)
      dgemvMinus<N, N - 1 - J, N>(&at<N>(a, 0, J + 1), work + J + 1, &at<N>(a, 0, J));
    dgetriColumns<N, J - 1>(a, work);
  }
}

// DGETRI (n < 64 or lwork < n * 64: its unblocked code): inv(U), then inv(A) from it and L
template <int N>
int dgetri(double* a, const int* ipiv, double* work) {
  work[0] = 64.0 * N;  // WORK(1) = LWKOPT = N*NB on entry, as DGETRI sets it
  if (const int info = dtrtriUpper<N>(a); info > 0) return info;
  dgetriColumns<N, N - 1>(a, work);
  for (int j = N - 2; j >= 0; --j) {
    const int jp = ipiv[j];
    if (jp != j + 1)
      for (int i = 0; i < N; ++i) std::swap(at<N>(a, i, j), at<N>(a, i, jp - 1));
  }
  work[0] = N;  // WORK(1) = IWS
  return 0;
}

using GetrfFn = void (*)(const int*, const int*, double*, const int*, int*, int*);
using GetriFn = void (*)(const int*, double*, const int*, const int*, double*, const int*, int*);

// the next definition of a symbol: the real LAPACK's
template <class Fn>
Fn findLapack(const char* name) {
  void* f = dlsym(RTLD_NEXT, name);
  if (!f) {
    std::fprintf(stderr, "cpgwalk: LAPACK's %s not found (%s)\n", name, dlerror());
    std::abort();
  }
  return reinterpret_cast<Fn>(f);
}

// f(std::integral_constant<int, n>) for the run-time order n in 1..kMaxSmallLapackN
template <class F>
void withOrder(int n, F&& f) {
  switch (n) {
#define CPGWALK_CASE(N)                  \
  case N:                                \
    f(std::integral_constant<int, N>{}); \
    return;
    // clang-format off
    CPGWALK_CASE(1) CPGWALK_CASE(2) CPGWALK_CASE(3) CPGWALK_CASE(4)
    CPGWALK_CASE(5) CPGWALK_CASE(6) CPGWALK_CASE(7) CPGWALK_CASE(8)
    // clang-format on
#undef CPGWALK_CASE
  }
  std::abort();  // n outside 1..kMaxSmallLapackN: the callers forward those to LAPACK
}
static_assert(kMaxSmallLapackN == 8, "withOrder lists the cases 1..kMaxSmallLapackN");

}  // namespace

void calcSmallGetrf(int n, double* a, int* ipiv, int* info) {
  small_calls.fetch_add(1, std::memory_order_relaxed);
  withOrder(n, [&](auto order) {
    constexpr int kN = decltype(order)::value;
    *info = dgetrf2<kN, kN, kN>(a, ipiv);
  });
}

void calcSmallGetri(int n, double* a, const int* ipiv, double* work, int* info) {
  small_calls.fetch_add(1, std::memory_order_relaxed);
  withOrder(n, [&](auto order) { *info = dgetri<decltype(order)::value>(a, ipiv, work); });
}

void setSmallLapackEnabled(bool enabled) {
  small_enabled.store(enabled, std::memory_order_relaxed);
}

long getSmallLapackCalls() {
  return small_calls.load(std::memory_order_relaxed);
}

}  // namespace cpgwalk

// The Fortran entry points (see the header): the small cases here, the rest to LAPACK.
extern "C" {

void dgetrf_(const int* m, const int* n, double* a, const int* lda, int* ipiv, int* info) {
  if (*m == *n && *n >= 1 && *n <= cpgwalk::kMaxSmallLapackN && *lda == *n &&
      cpgwalk::small_enabled.load(std::memory_order_relaxed)) {
    cpgwalk::calcSmallGetrf(*n, a, ipiv, info);
    return;
  }
  static const auto real = cpgwalk::findLapack<cpgwalk::GetrfFn>("dgetrf_");
  real(m, n, a, lda, ipiv, info);
}

void dgetri_(const int* n, double* a, const int* lda, const int* ipiv, double* work,
             const int* lwork, int* info) {
  if (*n >= 1 && *n <= cpgwalk::kMaxSmallLapackN && *lda == *n && *lwork >= *n &&
      cpgwalk::small_enabled.load(std::memory_order_relaxed)) {
    cpgwalk::calcSmallGetri(*n, a, ipiv, work, info);
    return;
  }
  static const auto real = cpgwalk::findLapack<cpgwalk::GetriFn>("dgetri_");
  real(n, a, lda, ipiv, work, lwork, info);
}

}  // extern "C"
