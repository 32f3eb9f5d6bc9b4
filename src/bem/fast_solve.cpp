// See fast_solve.hpp (equations, stopping rules, sources).
#include "bem/fast_solve.hpp"
#include "core/stopwatch.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/QR>

namespace abreast::bem {

namespace {

using cd = std::complex<double>;
using cf = std::complex<float>;
using abreast::Clock;
using abreast::seconds_since;

// mixed stops at a true relative residual of tolerance × this, reuse at tolerance ×
// kReuseResidualPerTolerance (fast_solve.hpp: the measured error of A, B, F per residual).
constexpr double kResidualPerTolerance = 0.1;
constexpr double kReuseResidualPerTolerance = 0.3;
// The refactoring rule's price of one single-precision LU, in block-GMRES iterations on m
// columns: N/(kLuPerIteration m) (fast_solve.hpp: the flop counts of cgetrf against zgemm +
// cgetrs on m columns; the measured prices, 27-42 iterations at N = 7,977, give the same sweep cost).
constexpr double kLuPerIteration = 9.0;
double lu_cost_in_iterations(Eigen::Index n, Eigen::Index m) { return double(n) / (kLuPerIteration * double(m)); }
// Refinement fails when a step shrinks the residual by less than this factor.
constexpr double kMaxContraction = 0.5;

bool finite_positive(double w) { return w > 0 && std::isfinite(w); }

void factor_single(const CMatrix<double>& a, double omega, FastBlockState& s, FastSolveReport& r) {
  const auto t0 = Clock::now();
  s.lu = a.cast<cf>();
  lu_factor<float>(s.lu, s.pivots);
  s.omega = omega;
  s.refactor_next = false;
  s.cycle_cost = 0.0;  // the LU's share is added at the first solve (it needs m)
  s.cycle_frequencies = 0;
  ++r.factorisations;
  r.lu_seconds += seconds_since(t0);
}

// x = M⁻¹ y with the single-precision factors (y, x double).
CMatrix<double> apply_preconditioner(const FastBlockState& s, const CMatrix<double>& y) {
  CMatrix<float> t = y.cast<cf>();
  lu_solve<float>(s.lu, s.pivots, t);
  return t.cast<cd>();
}

// Relative residuals ‖b_j − A x_j‖₂/‖b_j‖₂ (0 for a zero column of b).
Eigen::VectorXd relative_residuals(const CMatrix<double>& a, const CMatrix<double>& x, const CMatrix<double>& b) {
  CMatrix<double> ax;
  matmul<double>(a, x, ax);
  Eigen::VectorXd rel(b.cols());
  for (Eigen::Index j = 0; j < b.cols(); ++j) {
    const double nb = b.col(j).norm();
    rel(j) = nb > 0 ? (b.col(j) - ax.col(j)).norm() / nb : 0.0;
  }
  return rel;
}

// Double LU in place of a, then x = a⁻¹ b in b.
void dense_fallback(CMatrix<double>& a, CMatrix<double>& b, FastSolveReport& r) {
  const auto t0 = Clock::now();
  std::vector<int> piv;
  lu_factor<double>(a, piv);
  ++r.factorisations;
  r.lu_seconds += seconds_since(t0);
  lu_solve<double>(a, piv, b);
  ++r.fallbacks;
}

// Mixed-precision iterative refinement; true when converged (x then in `x`): every column's
// true relative residual ≤ rtol (computed with the double A before each correction).
bool refine(const LinearSolverOptions& o, double rtol, const CMatrix<double>& a, const FastBlockState& s,
            const CMatrix<double>& b, CMatrix<double>& x, FastSolveReport& r) {
  x = apply_preconditioner(s, b);
  const Eigen::Index m = b.cols();
  Eigen::VectorXd bn(m);
  for (Eigen::Index j = 0; j < m; ++j) bn(j) = b.col(j).norm();
  double previous = std::numeric_limits<double>::infinity();
  for (int k = 0;; ++k) {
    CMatrix<double> res;
    matmul<double>(a, x, res);
    res = b - res;
    double worst = 0;
    for (Eigen::Index j = 0; j < m; ++j) worst = std::max(worst, bn(j) > 0 ? res.col(j).norm() / bn(j) : 0.0);
    if (worst <= rtol) {
      r.residual = std::max(r.residual, worst);
      return true;
    }
    // Too many steps, or a step that did not halve the residual (κ(A) u₃₂ too large).
    if (k == o.max_iterations || worst > kMaxContraction * previous) return false;
    previous = worst;
    x += apply_preconditioner(s, res);
    ++r.iterations;
  }
}

// Flexible right-preconditioned GMRES (Saad 1993, FGMRES), one basis per column, x₀ = 0, at
// most `kmax` iterations. The preconditioned vectors z_k = M⁻¹ v_k are kept (in double) and
// x = Z y: M⁻¹ in single precision is then only a preconditioner, the Arnoldi relation
// A Z = V H holds to double round-off (plain right preconditioning, x = M⁻¹(V y) applied in
// single precision, stalled at a true residual ~1e-6 on the two-box test).
// Returns true when every column's true relative residual is ≤ rtol; x holds the iterate.
void gmres(const CMatrix<double>& a, const FastBlockState& s, const CMatrix<double>& b, const Eigen::VectorXd& target,
           int kmax, CMatrix<double>& x, FastSolveReport& r) {
  const Eigen::Index n = b.rows(), m = b.cols();
  x.setZero(n, m);
  struct Column {
    CMatrix<double> v;  // n × (kmax + 1) orthonormal basis
    CMatrix<double> z;  // n × kmax, z_k = M⁻¹ v_k
    CMatrix<double> h;  // (kmax + 1) × kmax Hessenberg, rotated to triangular
    std::vector<double> c;
    std::vector<cd> sn;
    Eigen::VectorXcd g;
    double beta = 0;
    int k = 0;  // basis vectors used (iterations done)
    bool done = false;
  };
  std::vector<Column> col(static_cast<std::size_t>(m));
  for (Eigen::Index j = 0; j < m; ++j) {
    Column& q = col[std::size_t(j)];
    q.beta = b.col(j).norm();
    if (q.beta == 0) {
      q.done = true;
      continue;
    }
    q.v.resize(n, kmax + 1);
    q.z.resize(n, kmax);
    q.h.setZero(kmax + 1, kmax);
    q.c.assign(std::size_t(kmax), 0.0);
    q.sn.assign(std::size_t(kmax), 0.0);
    q.g.setZero(kmax + 1);
    q.g(0) = q.beta;
    q.v.col(0) = b.col(j) / q.beta;
  }
  int iterations = 0;
  for (int k = 0; k < kmax; ++k) {
    std::vector<Eigen::Index> active;
    for (Eigen::Index j = 0; j < m; ++j)
      if (!col[std::size_t(j)].done) active.push_back(j);
    if (active.empty()) break;
    ++iterations;
    CMatrix<double> vk(n, Eigen::Index(active.size()));
    for (std::size_t i = 0; i < active.size(); ++i) vk.col(Eigen::Index(i)) = col[std::size_t(active[i])].v.col(k);
    const CMatrix<double> z = apply_preconditioner(s, vk);
    CMatrix<double> w;
    matmul<double>(a, z, w);
#pragma omp parallel for schedule(dynamic, 1)
    for (std::size_t i = 0; i < active.size(); ++i) {
      Column& q = col[std::size_t(active[i])];
      q.z.col(k) = z.col(Eigen::Index(i));
      Eigen::VectorXcd wi = w.col(Eigen::Index(i));
      // Modified Gram-Schmidt, twice (the second pass restores orthogonality lost to round-off).
      for (int pass = 0; pass < 2; ++pass) {
        for (int l = 0; l <= k; ++l) {
          const cd hl = q.v.col(l).dot(wi);  // vₗᴴ w
          q.h(l, k) += hl;
          wi -= hl * q.v.col(l);
        }
      }
      const double hn = wi.norm();
      q.h(k + 1, k) = hn;
      if (hn > 0) q.v.col(k + 1) = wi / hn;
      // Earlier rotations, then the one that zeroes h(k+1, k).
      for (int l = 0; l < k; ++l) {
        const cd t = q.c[std::size_t(l)] * q.h(l, k) + q.sn[std::size_t(l)] * q.h(l + 1, k);
        q.h(l + 1, k) = -std::conj(q.sn[std::size_t(l)]) * q.h(l, k) + q.c[std::size_t(l)] * q.h(l + 1, k);
        q.h(l, k) = t;
      }
      const cd hk = q.h(k, k);
      const double nu = std::hypot(std::abs(hk), hn);
      if (std::abs(hk) == 0) {
        q.c[std::size_t(k)] = 0;
        q.sn[std::size_t(k)] = 1;
      } else {
        q.c[std::size_t(k)] = std::abs(hk) / nu;
        q.sn[std::size_t(k)] = (hk / std::abs(hk)) * hn / nu;
      }
      q.h(k, k) = q.c[std::size_t(k)] * hk + q.sn[std::size_t(k)] * hn;
      q.h(k + 1, k) = 0;
      q.g(k + 1) = -std::conj(q.sn[std::size_t(k)]) * q.g(k);
      q.g(k) = q.c[std::size_t(k)] * q.g(k);
      q.k = k + 1;
      if (std::abs(q.g(k + 1)) <= target(Eigen::Index(active[i])) || hn == 0) q.done = true;
    }
  }
  r.iterations += iterations;
  // x = Z y, y from the triangular H y = g.
  for (Eigen::Index j = 0; j < m; ++j) {
    const Column& q = col[std::size_t(j)];
    if (q.k == 0) continue;
    const Eigen::VectorXcd y =
        q.h.topLeftCorner(q.k, q.k).triangularView<Eigen::Upper>().solve(q.g.head(q.k));
    x.col(j) = q.z.leftCols(q.k) * y;
  }
}

// Orthonormal basis of the columns of w in place (CholQR2: Cholesky QR twice, Yamamoto,
// Nakatsukasa, Yanagisawa & Fukaya 2015; stable for κ(w) ≲ u^{-1/2}, the products as zgemm),
// w = Q R. False when a column's Gram-Schmidt norm |R_jj| is ≤ min_pivot × its own norm
// (numerically dependent on the columns before it); w is then left scaled, not orthonormal.
bool orthonormalise(CMatrix<double>& w, CMatrix<double>& rfac, double min_pivot) {
  const Eigen::Index p = w.cols();
  rfac = CMatrix<double>::Identity(p, p);
  CMatrix<double> gram(p, p);
  for (int pass = 0; pass < 2; ++pass) {
    gemm(1.0, w, true, w, 0.0, gram);
    const Eigen::VectorXd scale = gram.diagonal().real().cwiseSqrt();
    Eigen::LLT<CMatrix<double>> chol(gram);
    if (chol.info() != Eigen::Success) return false;
    const CMatrix<double> l = chol.matrixL();
    for (Eigen::Index j = 0; j < p; ++j)
      if (!(std::abs(l(j, j)) > min_pivot * scale(j))) return false;
    // w ← w R⁻¹, R = Lᴴ (R⁻¹ explicitly: p × p, triangular; the second pass corrects its round-off).
    const CMatrix<double> rinv = l.adjoint().triangularView<Eigen::Upper>().solve(CMatrix<double>::Identity(p, p));
    CMatrix<double> q(w.rows(), p);
    gemm(1.0, w, false, rinv, 0.0, q);
    w = std::move(q);
    rfac = (l.adjoint() * rfac).eval();
  }
  return true;
}

// Orthonormal basis of a Krylov block w (N × p) in place by Householder QR, w = Q R; false
// when R's smallest diagonal is ≤ kDependentColumn × its largest (a column depends on the others).
constexpr double kDependentColumn = 1e-12;
bool orthonormalise_block(CMatrix<double>& w, CMatrix<double>& rfac) {
  const Eigen::Index n = w.rows(), p = w.cols();
  Eigen::HouseholderQR<CMatrix<double>> qr(w);
  rfac = qr.matrixQR().topRows(p).triangularView<Eigen::Upper>();
  const double scale = rfac.diagonal().cwiseAbs().maxCoeff();
  if (!(rfac.diagonal().cwiseAbs().minCoeff() > kDependentColumn * scale)) return false;
  w = qr.householderQ() * CMatrix<double>::Identity(n, p);
  return true;
}

// The recycled space drops its oldest solution while a column of A U has a Gram-Schmidt norm
// below this fraction of its own (x = U R⁻¹ a then loses at most u₆₄/1e-6 ≈ 1e-10 relative).
constexpr double kDependentRecycled = 1e-6;

// Flexible block GMRES with a recycled space (block FGMRES: O'Leary 1980; Simoncini &
// Gallopoulos 1996; Saad 2003 §6.12 with the flexible variant of §9.4.1; the recycled space
// as in GCRO, de Sturler 1999, and GCRO-DR, Parks, de Sturler, Mackey, Johnson & Maiti 2006
// §2): given C (N × u orthonormal, C = A U for a space U, possibly empty) and r0 ⊥ C, the
// Arnoldi process on (I − C Cᴴ) A M⁻¹: V_1 S_0 = r0 (QR), Z_j = M⁻¹V_j, A Z_j = C B_j +
// Σ_i V_i H_ij + V_{j+1} H_{j+1,j} (block classical Gram-Schmidt against [C V], twice,
// then QR), Y = argmin ‖E_1 S_0 − H̄ Y‖ (dense QR of the small H̄). The correction is
// x = Z Y − U (B Y) (the caller applies U): its residual r0 − V H̄ Y is the least over
// span(U) + span(Z). Out: zy = Z Y, azy = (A Z) Y from the products as computed (the
// residual without a further product with A), by = B Y. Each iteration costs one product with A and
// one single solve on the p columns and adds p directions to a shared space.
// Returns false on a rank-deficient first block (a column dependent on the others: the
// caller then uses the column-wise gmres; `breakdown`) or no convergence.
bool block_gmres(const CMatrix<double>& a, const FastBlockState& s, const CMatrix<double>& c, const CMatrix<double>& r0,
                 const Eigen::VectorXd& target, int kmax, CMatrix<double>& zy, CMatrix<double>& azy, CMatrix<double>& by,
                 FastSolveReport& r, bool& breakdown) {
  const Eigen::Index n = r0.rows(), p = r0.cols(), u = c.cols();
  breakdown = false;
  zy.setZero(n, p);
  azy.setZero(n, p);
  by.setZero(u, p);
  if (r0.colwise().norm().minCoeff() == 0) {
    breakdown = true;  // a zero right-hand side: the column-wise solver handles it
    return false;
  }
  // Basis [C V_1 V_2 …], Z and A Z grown as the iterations need them (most solves stop far below kmax).
  const int initial = std::min(kmax, 8);
  CMatrix<double> basis(n, u + (initial + 1) * p), z(n, initial * p), az(n, initial * p);
  CMatrix<double> h = CMatrix<double>::Zero(u + (kmax + 1) * p, kmax * p);
  basis.leftCols(u) = c;
  CMatrix<double> w = r0, s0;
  if (!orthonormalise_block(w, s0)) {
    breakdown = true;
    return false;
  }
  basis.middleCols(u, p) = w;
  int k = 0;
  CMatrix<double> y;
  bool converged = false;
  for (; k < kmax;) {
    if (z.cols() < (k + 1) * p) {
      const Eigen::Index more = std::min<Eigen::Index>(2 * k, kmax) * p;
      z.conservativeResize(Eigen::NoChange, more);
      az.conservativeResize(Eigen::NoChange, more);
      basis.conservativeResize(Eigen::NoChange, u + more + p);
    }
    const CMatrix<double> zk = apply_preconditioner(s, basis.middleCols(u + k * p, p));
    z.middleCols(k * p, p) = zk;
    matmul<double>(a, zk, w);
    az.middleCols(k * p, p) = w;
    const Eigen::Index used = u + (k + 1) * p;
    CMatrix<double> coef(used, p);
    for (int pass = 0; pass < 2; ++pass) {
      gemm(1.0, basis.leftCols(used), true, w, 0.0, coef);
      gemm(-1.0, basis.leftCols(used), false, coef, 1.0, w);
      h.block(0, k * p, used, p) += coef;
    }
    CMatrix<double> hk;
    const bool full_rank = orthonormalise_block(w, hk);
    ++k;
    ++r.iterations;
    // Least squares on the (k+1)p × kp block Hessenberg matrix (the V rows of h).
    const Eigen::Index rows = (k + 1) * p, cols = k * p;
    if (full_rank) {
      basis.middleCols(u + k * p, p) = w;
      h.block(u + k * p, (k - 1) * p, p, p) = hk;
    } else {
      h.block(u + k * p, (k - 1) * p, p, p).setZero();  // (near-)invariant space: the solution is in it
    }
    Eigen::HouseholderQR<CMatrix<double>> ls(h.block(u, 0, rows, cols));
    CMatrix<double> g = CMatrix<double>::Zero(rows, p);
    g.topRows(p) = s0;
    const CMatrix<double> qg = ls.householderQ().adjoint() * g;
    converged = true;
    for (Eigen::Index j = 0; j < p; ++j)
      if (qg.col(j).tail(p).norm() > target(j)) converged = false;
    if (converged || !full_rank || k == kmax) {
      y = ls.matrixQR().topLeftCorner(cols, cols).triangularView<Eigen::Upper>().solve(qg.topRows(cols));
      if (converged || !full_rank) break;
    }
  }
  gemm(1.0, z.leftCols(k * p), false, y, 0.0, zy);
  gemm(1.0, az.leftCols(k * p), false, y, 0.0, azy);
  if (u > 0) gemm(1.0, h.topLeftCorner(u, k * p), false, y, 0.0, by);
  return converged;
}

// The recycled space of reuse at ω: U = span of the last solutions (newest first), C = A U
// orthonormal (the products A U as one zgemm; U's columns scaled so that A U's have unit norm,
// then C = (A U) R⁻¹ by CholQR2 and U ← U R⁻¹ implicitly: the caller gets the scaled U and R).
// The oldest solutions are dropped until no column of A U depends on the others
// (kDependentRecycled). Empty (u = 0) without previous solutions of b's shape.
// Zero columns of the solutions (zero right-hand sides) are left out.
void recycled_space(const CMatrix<double>& a, const FastBlockState& s, const CMatrix<double>& b, CMatrix<double>& u,
                    CMatrix<double>& c, CMatrix<double>& rfac) {
  const Eigen::Index n = b.rows(), m = b.cols();
  std::size_t q = 0;
  while (q < s.previous.size() && s.previous[q].rows() == n && s.previous[q].cols() == m) ++q;
  u.resize(n, 0);
  c.resize(n, 0);
  rfac.resize(0, 0);
  if (q == 0) return;
  CMatrix<double> all(n, Eigen::Index(q) * m);
  for (std::size_t i = 0; i < q; ++i) all.middleCols(Eigen::Index(i) * m, m) = s.previous[i];
  CMatrix<double> w;
  matmul<double>(a, all, w);
  // Zero columns (a zero right-hand side's solution) left out; kept[i]: columns kept of the
  // newest i solutions.
  std::vector<Eigen::Index> kept(q + 1, 0);
  Eigen::Index used = 0;
  for (Eigen::Index j = 0; j < w.cols(); ++j) {
    const double nw = w.col(j).norm();
    if (nw > 0 && std::isfinite(nw)) {
      w.col(used) = w.col(j) / nw;
      all.col(used) = all.col(j) / nw;
      ++used;
    }
    if ((j + 1) % m == 0) kept[std::size_t((j + 1) / m)] = used;
  }
  for (; q > 0; --q) {
    if (kept[q] == 0) break;
    CMatrix<double> cq = w.leftCols(kept[q]);
    if (orthonormalise(cq, rfac, kDependentRecycled)) {
      c = std::move(cq);
      u = all.leftCols(kept[q]);
      return;
    }
  }
  rfac.resize(0, 0);
}

// A x = b by block GMRES in the recycled space of the previous solutions (the column-wise
// GMRES on the residual when the block is rank deficient); true when every column's true
// residual ‖b − A x‖₂ ≤ rtol ‖b‖₂.
bool krylov(const CMatrix<double>& a, const FastBlockState& s, const CMatrix<double>& b, double rtol, int kmax,
            CMatrix<double>& x, FastSolveReport& r) {
  const Eigen::VectorXd target = rtol * b.colwise().norm().transpose();
  CMatrix<double> u, c, rfac;
  recycled_space(a, s, b, u, c, rfac);
  // The least-squares solution in span(U): x = U R⁻¹ Cᴴ b, residual r0 = b − C Cᴴ b (twice).
  CMatrix<double> cb = CMatrix<double>::Zero(c.cols(), b.cols()), r0 = b;
  if (c.cols() > 0) {
    CMatrix<double> d(c.cols(), b.cols());
    for (int pass = 0; pass < 2; ++pass) {
      gemm(1.0, c, true, r0, 0.0, d);
      gemm(-1.0, c, false, d, 1.0, r0);
      cb += d;
    }
  }
  bool breakdown = false;
  CMatrix<double> zy, azy, by;
  block_gmres(a, s, c, r0, target, kmax, zy, azy, by, r, breakdown);
  x = std::move(zy);
  Eigen::VectorXd rel(b.cols());
  if (breakdown) {
    // The column-wise GMRES on r0 (from the least-squares solution in span(U)).
    CMatrix<double> e;
    gmres(a, s, r0, target, kmax, e, r);
    x = std::move(e);
    if (c.cols() > 0) {
      const CMatrix<double> coef = rfac.triangularView<Eigen::Upper>().solve(cb);
      gemm(1.0, u, false, coef, 1.0, x);
    }
    rel = relative_residuals(a, x, b);
  } else {
    // x = U R⁻¹ (Cᴴb − B Y) + Z Y; A x = C (Cᴴb − B Y) + (A Z) Y (A U = C R): the true residual
    // from the products A U and A Z already computed, in double.
    CMatrix<double> ax = std::move(azy);
    if (c.cols() > 0) {
      const CMatrix<double> cby = cb - by;
      const CMatrix<double> coef = rfac.triangularView<Eigen::Upper>().solve(cby);
      gemm(1.0, u, false, coef, 1.0, x);
      gemm(1.0, c, false, cby, 1.0, ax);
    }
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      const double nb = b.col(j).norm();
      rel(j) = nb > 0 ? (b.col(j) - ax.col(j)).norm() / nb : 0.0;
    }
  }
  const double worst = rel.maxCoeff();
  r.residual = std::max(r.residual, worst);
  return worst <= rtol;
}


void remember_solution(FastBlockState& s, double omega, const CMatrix<double>& x) {
  if (!finite_positive(omega)) return;
  if (!s.previous.empty() && (s.previous.front().rows() != x.rows() || s.previous.front().cols() != x.cols())) {
    s.previous.clear();
    s.previous_omega.clear();
  }
  if (!s.previous.empty() && s.previous_omega.front() == omega) {
    s.previous.front() = x;  // the same ω again: its newest solution only
    return;
  }
  s.previous.insert(s.previous.begin(), x);
  s.previous_omega.insert(s.previous_omega.begin(), omega);
  if (s.previous.size() > kRecycledSolutions) {
    s.previous.pop_back();
    s.previous_omega.pop_back();
  }
}

}  // namespace

void fast_prepare(const LinearSolverOptions& o, double omega, const CMatrix<double>& a, FastBlockState& s,
                  FastSolveReport& r) {
  if (o.method == SolveMethod::mixed) {
    factor_single(a, omega, s, r);
    return;
  }
  const bool have = s.lu.rows() == a.rows() && !std::isnan(s.omega);
  const bool same_kind = have && finite_positive(s.omega) == finite_positive(omega) &&
                         (finite_positive(omega) || s.omega == omega);
  if (!have || !same_kind || s.refactor_next) {
    factor_single(a, omega, s, r);
  } else {
    r.reused = s.omega != omega;
  }
}

void fast_solve(const LinearSolverOptions& o, double omega, CMatrix<double>& a, FastBlockState& s, CMatrix<double>& b,
                FastSolveReport& r) {
  if (b.cols() == 0 || a.rows() == 0) return;
  CMatrix<double> x;
  if (o.method == SolveMethod::mixed) {
    if (refine(o, kResidualPerTolerance * o.tolerance, a, s, b, x, r)) {
      b = std::move(x);
    } else {
      dense_fallback(a, b, r);
    }
    return;
  }
  const double rtol = kReuseResidualPerTolerance * o.tolerance;
  const int before = r.iterations;
  if (s.cycle_frequencies == 0) s.cycle_cost = lu_cost_in_iterations(a.rows(), b.cols());
  if (krylov(a, s, b, rtol, o.max_iterations, x, r)) {
    const int k = r.iterations - before;
    s.cycle_cost += k;
    ++s.cycle_frequencies;
    s.refactor_next = o.refactor_iterations > 0 ? k > o.refactor_iterations
                                                : k > s.cycle_cost / s.cycle_frequencies;
    remember_solution(s, omega, x);
    b = std::move(x);
    return;
  }
  if (s.omega != omega) {
    // The earlier frequency's factors were too far off: a fresh single LU at ω.
    factor_single(a, omega, s, r);
    r.reused = false;
    const int again = r.iterations;
    if (krylov(a, s, b, rtol, o.max_iterations, x, r)) {
      s.cycle_cost = lu_cost_in_iterations(a.rows(), b.cols()) + (r.iterations - again);
      s.cycle_frequencies = 1;
      remember_solution(s, omega, x);
      b = std::move(x);
      return;
    }
  }
  dense_fallback(a, b, r);
  remember_solution(s, omega, b);
}

}  // namespace abreast::bem
