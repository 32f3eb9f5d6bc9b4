// See linalg.hpp.
#include <complex>
#include <lapacke.h>
#include <cblas.h>

#include <stdexcept>
#include <string>

#include "bem/linalg.hpp"

extern "C" {
// OpenBLAS extensions (declared in its cblas.h on most builds; repeated for safety).
void openblas_set_num_threads(int num_threads);
int openblas_get_parallel(void);
int openblas_get_num_threads(void);
}

namespace abreast::bem {

static_assert(sizeof(lapack_int) == sizeof(int), "LAPACKE built with 64-bit integers");

namespace {
// std::complex<T> and LAPACK's complex types share their layout (C++ [complex.numbers]).
lapack_complex_double* lp(std::complex<double>* p) { return reinterpret_cast<lapack_complex_double*>(p); }
const lapack_complex_double* lp(const std::complex<double>* p) {
  return reinterpret_cast<const lapack_complex_double*>(p);
}
lapack_complex_float* lp(std::complex<float>* p) { return reinterpret_cast<lapack_complex_float*>(p); }
const lapack_complex_float* lp(const std::complex<float>* p) { return reinterpret_cast<const lapack_complex_float*>(p); }

void check_info(lapack_int info, const char* routine) {
  if (info > 0) {
    throw std::runtime_error(std::string("bem: ") + routine + ": the influence matrix is singular (zero pivot " +
                             std::to_string(info) + ")");
  }
  if (info < 0) {
    throw std::runtime_error(std::string("bem: ") + routine + ": bad argument " + std::to_string(-info));
  }
}
}  // namespace

template <>
void lu_factor<double>(CMatrix<double>& a, std::vector<int>& pivots) {
  const auto n = static_cast<lapack_int>(a.rows());
  pivots.resize(static_cast<std::size_t>(n));
  if (n == 0) return;
  check_info(LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, lp(a.data()), n, pivots.data()), "zgetrf");
}

template <>
void lu_factor<float>(CMatrix<float>& a, std::vector<int>& pivots) {
  const auto n = static_cast<lapack_int>(a.rows());
  pivots.resize(static_cast<std::size_t>(n));
  if (n == 0) return;
  check_info(LAPACKE_cgetrf(LAPACK_COL_MAJOR, n, n, lp(a.data()), n, pivots.data()), "cgetrf");
}

// The solves call the _work variants: LAPACKE_?getrs would first scan the whole factored
// matrix for NaN (one more pass over N² entries, ≈ 20 % of the solve phase at 1000 panels);
// the factors come from lu_factor, whose LAPACKE_?getrf already checked the assembled matrix.
template <>
void lu_solve<double>(const CMatrix<double>& lu, const std::vector<int>& pivots, CMatrix<double>& b) {
  const auto n = static_cast<lapack_int>(lu.rows());
  if (n == 0 || b.cols() == 0) return;
  check_info(LAPACKE_zgetrs_work(LAPACK_COL_MAJOR, 'N', n, static_cast<lapack_int>(b.cols()), lp(lu.data()), n,
                            pivots.data(), lp(b.data()), n),
             "zgetrs");
}

template <>
void lu_solve<float>(const CMatrix<float>& lu, const std::vector<int>& pivots, CMatrix<float>& b) {
  const auto n = static_cast<lapack_int>(lu.rows());
  if (n == 0 || b.cols() == 0) return;
  check_info(LAPACKE_cgetrs_work(LAPACK_COL_MAJOR, 'N', n, static_cast<lapack_int>(b.cols()), lp(lu.data()), n,
                            pivots.data(), lp(b.data()), n),
             "cgetrs");
}

template <>
void least_squares<double>(CMatrix<double>& a, CMatrix<double>& b) {
  const auto m = static_cast<lapack_int>(a.rows()), n = static_cast<lapack_int>(a.cols());
  if (n == 0 || b.cols() == 0) return;
  check_info(LAPACKE_zgels(LAPACK_COL_MAJOR, 'N', m, n, static_cast<lapack_int>(b.cols()), lp(a.data()), m,
                           lp(b.data()), static_cast<lapack_int>(b.rows())),
             "zgels");
  b.conservativeResize(n, b.cols());
}

template <>
void least_squares<float>(CMatrix<float>& a, CMatrix<float>& b) {
  const auto m = static_cast<lapack_int>(a.rows()), n = static_cast<lapack_int>(a.cols());
  if (n == 0 || b.cols() == 0) return;
  check_info(LAPACKE_cgels(LAPACK_COL_MAJOR, 'N', m, n, static_cast<lapack_int>(b.cols()), lp(a.data()), m,
                           lp(b.data()), static_cast<lapack_int>(b.rows())),
             "cgels");
  b.conservativeResize(n, b.cols());
}

template <>
void matmul<double>(const CMatrix<double>& a, const CMatrix<double>& b, CMatrix<double>& c) {
  c.resize(a.rows(), b.cols());
  if (c.size() == 0) return;
  const std::complex<double> one(1.0, 0.0), zero(0.0, 0.0);
  cblas_zgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, static_cast<int>(a.rows()), static_cast<int>(b.cols()),
              static_cast<int>(a.cols()), &one, a.data(), static_cast<int>(a.rows()), b.data(),
              static_cast<int>(b.rows()), &zero, c.data(), static_cast<int>(c.rows()));
}

template <>
void matmul<float>(const CMatrix<float>& a, const CMatrix<float>& b, CMatrix<float>& c) {
  c.resize(a.rows(), b.cols());
  if (c.size() == 0) return;
  const std::complex<float> one(1.0f, 0.0f), zero(0.0f, 0.0f);
  cblas_cgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, static_cast<int>(a.rows()), static_cast<int>(b.cols()),
              static_cast<int>(a.cols()), &one, a.data(), static_cast<int>(a.rows()), b.data(),
              static_cast<int>(b.rows()), &zero, c.data(), static_cast<int>(c.rows()));
}

void gemm(std::complex<double> alpha, const Eigen::Ref<const CMatrix<double>>& a, bool adjoint,
          const Eigen::Ref<const CMatrix<double>>& b, std::complex<double> beta, Eigen::Ref<CMatrix<double>> c) {
  const auto rows = adjoint ? a.cols() : a.rows(), inner = adjoint ? a.rows() : a.cols();
  if (c.rows() != rows || c.cols() != b.cols() || b.rows() != inner) {
    throw std::invalid_argument("bem::gemm: shapes " + std::to_string(c.rows()) + "x" + std::to_string(c.cols()) +
                                " != op(a) b (expected matching shapes)");
  }
  if (c.size() == 0) return;
  if (inner == 0) {
    if (beta == std::complex<double>(0.0, 0.0)) {
      c.setZero();
    } else {
      c *= beta;
    }
    return;
  }
  cblas_zgemm(CblasColMajor, adjoint ? CblasConjTrans : CblasNoTrans, CblasNoTrans, static_cast<int>(rows),
              static_cast<int>(c.cols()), static_cast<int>(inner), &alpha, a.data(), static_cast<int>(a.outerStride()),
              b.data(), static_cast<int>(b.outerStride()), &beta, c.data(), static_cast<int>(c.outerStride()));
}

void set_blas_threads(int n) { openblas_set_num_threads(n); }
int blas_threads() { return openblas_get_num_threads(); }
const char* blas_threading() {
  switch (openblas_get_parallel()) {
    case 0: return "sequential";
    case 1: return "pthreads";
    case 2: return "openmp";
    default: return "unknown";
  }
}

}  // namespace abreast::bem
