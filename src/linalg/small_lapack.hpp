#pragma once
// LAPACK's LU factorisation (dgetrf) and inverse from it (dgetri) for small square matrices,
// operation for operation as the reference LAPACK 3.11 and BLAS that Debian ships (liblapack3,
// libblas3), so that every result is the same to the last bit, without their per-call costs.
//
// Why: Simbody inverts the 6x6 articulated inertia of the trunk's Free mobilizer once per
// realize with Lapack::getrf + getri (SimTK::lapackInverse). For a 6x6 matrix the reference
// code spends most of its time around the arithmetic: ILAENV's string tests choosing a block
// size, LSAME on every character argument, a dozen BLAS calls with their argument checks. This
// file defines the two Fortran symbols `dgetrf_` and `dgetri_` in the program; the dynamic
// linker resolves Simbody's calls to the program's definitions first (symbol interposition),
// with Debian's Simbody as with the source build. For n <= kMaxSmallLapackN with the usual
// arguments (m = n, lda = n, lwork >= n) the code below runs; anything else goes to the real
// LAPACK (the next definition, dlsym(RTLD_NEXT)), so its behaviour is LAPACK's.
//
// What "the same" rests on: for n <= 64 reference dgetrf calls the recursive dgetrf2 directly
// (ILAENV's block size 64 >= n) and dgetri/dtrtri their unblocked loops; below are those loops
// with the BLAS calls they make (idamax, dscal, dlaswp, dtrsm L/L/N/U, dgemm N/N, dtrmv U/N/N,
// dgemv N, dswap) written out in the same order of operations, with the same tests (a column
// of dtrsm skipped where B(k,j) = 0, dscal skipped for a factor of one, ...), alpha = -1
// multiplied as a number as BLAS does, not negated. Floating-point contraction is off for
// this file (an FMA would round differently). tests/test_small_lapack.cpp compares both
// routines bit for bit with the real LAPACK on random, rank-deficient, tied-pivot, tiny,
// huge, signed-zero and non-finite matrices of every size up to kMaxSmallLapackN. One thing is
// not reproduced: which NaN comes out where LAPACK makes one from an infinity or a NaN already
// in the matrix (x86 returns the first operand's NaN, and the operand order is the Fortran
// compiler's); such a matrix comes only from a state that is no longer finite, which the walk
// reports as diverged before it logs it.

namespace cpgwalk {

constexpr int kMaxSmallLapackN = 8;  // the largest n the exact code handles itself

// the exact code for 1 <= n <= kMaxSmallLapackN: column-major A, n x n, leading dimension n;
// ipiv and info as LAPACK (1-based pivots; info > 0: U(info, info) is exactly zero); work: at
// least n doubles
void calcSmallGetrf(int n, double* a, int* ipiv, int* info);
void calcSmallGetri(int n, double* a, const int* ipiv, double* work, int* info);

// whether dgetrf_/dgetri_ serve the small cases themselves (the default) or pass every call to
// LAPACK: `make bench` times the walk both ways in one run (bench_walk: the gain it must show)
void setSmallLapackEnabled(bool enabled);

// how many calls the exact code has served in this process (the rest went to LAPACK)
long getSmallLapackCalls();

}  // namespace cpgwalk
