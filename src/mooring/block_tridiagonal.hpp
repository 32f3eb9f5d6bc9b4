// A symmetric positive-definite block-tridiagonal matrix and its Cholesky factorisation: the
// step matrix of a mooring line, whose nodes (6 coordinates each) couple only to their
// neighbours. Stored as the diagonal blocks D_i = A(i, i) and the blocks below them
// E_i = A(i+1, i) (6 × 6; D symmetric, both triangles); factored as the block Thomas algorithm with
// Eigen's fixed-size Cholesky per node:
//   L_i L_iᵀ = D_i − F_{i−1} F_{i−1}ᵀ,   F_i = E_i L_i⁻ᵀ,
// then L y = b and Lᵀ x = y block by block. About 1,000 flops per node, all inline: the whole
// step of 8 lines × 20 elements took 175 µs with LAPACK's banded dpbtrf/dpbtrs (whose cost at
// half bandwidth 11 is the calls of its level-2 BLAS) and 135 µs with this (2026-12-24).
// L_i⁻¹ is kept instead of L_i (formed once per factorisation, 6 triangular solves, which also
// give F_i = E_i L_i⁻ᵀ as one product), so each of the solves' 2 × nb block steps is two 6 × 6
// matrix-vector products instead of a product and a triangular solve (2026-12-25, the reference
// job: docs/performance.md).
// Storage is sized once; assembly, factorisation and solves allocate nothing.
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace abreast::mooring {

class BlockTridiagonalSpd {
 public:
  using Block = Eigen::Matrix<double, 6, 6>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  /// n × n (a multiple of 6) with the block-tridiagonal pattern.
  void resize(int n);
  int size() const { return n_; }
  void set_zero();
  /// A ← s A.
  void scale(double s);
  /// Entry (i, j) with j ≤ i in the pattern (the lower triangle). Writing through it to a
  /// diagonal block off its diagonal breaks the symmetric storage multiply() relies on: only
  /// diagonal entries are written this way (clump masses).
  double& at(int i, int j) { return i / 6 == j / 6 ? D_[static_cast<std::size_t>(i / 6)](i % 6, j % 6) : E_[static_cast<std::size_t>(j / 6)](i % 6, j % 6); }
  double at(int i, int j) const { return i / 6 == j / 6 ? D_[static_cast<std::size_t>(i / 6)](i % 6, j % 6) : E_[static_cast<std::size_t>(j / 6)](i % 6, j % 6); }
  /// Adds the lower triangle of the 12 × 12 block K over nodes o/6 and o/6 + 1 (o a multiple of
  /// 6; the upper triangle of K is not read).
  void add_lower_block(int o, const Eigen::Matrix<double, 12, 12>& K);
  /// y = A x (before factorisation).
  void multiply(const double* x, double* y) const;
  /// Makes coordinate i prescribed: row and column i become the unit vector, and the known
  /// value x_i is moved to the right-hand side rhs (length n): rhs_j −= A_ji x_i for j ≠ i,
  /// rhs_i = x_i.
  void prescribe(int i, double x_i, double* rhs);
  /// Column i of A (before factorisation) into col (length n; zero outside the pattern).
  void column(int i, double* col) const;
  /// Cholesky in place; false when the matrix is not positive definite.
  bool factorize();
  /// Solves A X = B in place for nrhs columns (B n × nrhs, column-major) after factorize().
  void solve(double* b, int nrhs = 1) const;
  /// x = A⁻¹ b for b zero except in its last block, b_last (x: length n), after factorize():
  /// the forward sweep is one block, the backward sweep as solve().
  void solve_last(const Vec6& b_last, double* x) const;
  /// The last diagonal block of A⁻¹, after factorize().
  Block inverse_last_block() const;

 private:
  int n_ = 0, nb_ = 0;
  void backward(double* x) const;  // Lᵀ x = y in place
  std::vector<Block> D_, E_;  // D_: then X_i = L_i⁻ᵀ (upper, exact zeros below); E_: then F_i
};

}  // namespace abreast::mooring
