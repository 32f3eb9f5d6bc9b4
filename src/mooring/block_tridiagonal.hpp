// A symmetric positive-definite block-tridiagonal matrix and its Cholesky factorisation: the
// step matrix of a mooring line, whose nodes (6 coordinates each) couple only to their
// neighbours. Stored as the diagonal blocks D_i = A(i, i) and the blocks below them
// E_i = A(i+1, i) (6 × 6; D symmetric, both triangles); factored as the block Thomas algorithm:
//   L_i L_iᵀ = D_i − F_{i−1} F_{i−1}ᵀ,   F_i = E_i L_i⁻ᵀ,
// then L y = b and Lᵀ x = y block by block. Per block: the 6 × 6 Cholesky (left-looking) and
// F_i by forward substitution on E_i's columns, in fixed-size loops; then X_i = L_i⁻ᵀ is kept in
// place of L_i (6 more substitutions), so each of the solves' block steps is two 6 × 6
// matrix-vector products (y_i = X_iᵀ (b_i − F_{i−1} y_{i−1}), x_i = X_i (y_i − F_iᵀ x_{i+1})).
// A right-hand side that is zero before the last block (the fairlead's impulse) needs one
// forward block (solve_last), and the last block of A⁻¹ is X_N X_Nᵀ (L⁻¹ is block lower
// triangular, so its last block column is L_N⁻¹ alone): the fairlead's compliance without
// solving for the columns of A⁻¹Pᵀ.
// Measured (2026-12-25, a scratch benchmark of random 21-block matrices, the machine loaded, CPU
// time): factorisation 3.4 µs (4.6 µs with Eigen::LLT through Ref<Block> and its triangular
// solve for L_i⁻¹, whose small-matrix paths are not unrolled), solve 0.57 µs, solve_last
// 0.29 µs; earlier the whole step of 8 lines × 20 elements took 175 µs with LAPACK's banded
// dpbtrf/dpbtrs and 135 µs with the block algorithm.
// Accuracy: tests/mooring/test_block_tridiagonal.cpp (against Eigen's dense Cholesky, 2.4e-16).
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
  /// Cholesky in place (D_i ← X_i = L_i⁻ᵀ, E_i ← F_i); false when the matrix is not positive
  /// definite (a pivot ≤ 0).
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
