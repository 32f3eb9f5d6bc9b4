// Dense complex linear algebra of the BEM: LU factorisation and multiple-right-hand-side
// solves (LAPACK zgetrf/zgetrs, or cgetrf/cgetrs in single precision, from OpenBLAS via
// LAPACKE) and the matrix product (BLAS zgemm/cgemm). Column-major Eigen matrices.
// Depends on: Eigen, LAPACKE, BLAS (OpenBLAS).
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

namespace abreast::bem {

template <class T>
using CMatrix = Eigen::Matrix<std::complex<T>, Eigen::Dynamic, Eigen::Dynamic>;

/// In-place LU with partial pivoting of the square matrix `a` (zgetrf / cgetrf).
/// Throws std::runtime_error naming the zero pivot if the matrix is singular.
template <class T>
void lu_factor(CMatrix<T>& a, std::vector<int>& pivots);

/// Solves a x = b in place (b: n × m, all columns at once) from lu_factor's output.
template <class T>
void lu_solve(const CMatrix<T>& lu, const std::vector<int>& pivots, CMatrix<T>& b);

/// Least-squares solution of the overdetermined a x ≈ b (a: m × n, m ≥ n, full column
/// rank; zgels / cgels, Householder QR): on return the first n rows of b hold x (b is
/// resized to n × nrhs); a is overwritten by its QR factors.
template <class T>
void least_squares(CMatrix<T>& a, CMatrix<T>& b);

/// c = a b (zgemm / cgemm).
template <class T>
void matmul(const CMatrix<T>& a, const CMatrix<T>& b, CMatrix<T>& c);

/// c = α op(a) b + β c (zgemm), op(a) = a, or aᴴ when `adjoint`; a, b, c may be blocks of
/// column-major matrices (unit inner stride); c keeps its shape (it must fit op(a) b).
void gemm(std::complex<double> alpha, const Eigen::Ref<const CMatrix<double>>& a, bool adjoint,
          const Eigen::Ref<const CMatrix<double>>& b, std::complex<double> beta, Eigen::Ref<CMatrix<double>> c);

/// Number of OpenBLAS threads (for benchmarks; the assembly uses OpenMP separately).
void set_blas_threads(int n);
int blas_threads();
/// How the OpenBLAS loaded at run time is threaded: "openmp" (the build CMakeLists.txt
/// selects), "pthreads" (Debian's default alternative) or "sequential".
const char* blas_threading();

}  // namespace abreast::bem
