// See block_tridiagonal.hpp.
#include "mooring/block_tridiagonal.hpp"

#include <algorithm>
#include <cmath>

namespace abreast::mooring {

void BlockTridiagonalSpd::resize(int n) {
  n_ = n;
  nb_ = n / 6;
  D_.assign(static_cast<std::size_t>(nb_), Block::Zero());
  E_.assign(static_cast<std::size_t>(std::max(nb_ - 1, 0)), Block::Zero());
}

void BlockTridiagonalSpd::set_zero() {
  for (Block& b : D_) b.setZero();
  for (Block& b : E_) b.setZero();
}

void BlockTridiagonalSpd::scale(double s) {
  for (Block& b : D_) b *= s;
  for (Block& b : E_) b *= s;
}

void BlockTridiagonalSpd::add_lower_block(int o, const Eigen::Matrix<double, 12, 12>& K) {
  const auto I = static_cast<std::size_t>(o / 6);
  // Both triangles of D are kept (symmetric), for multiply().
  D_[I] += K.topLeftCorner<6, 6>().selfadjointView<Eigen::Lower>();
  D_[I + 1] += K.bottomRightCorner<6, 6>().selfadjointView<Eigen::Lower>();
  E_[I] += K.bottomLeftCorner<6, 6>();
}

void BlockTridiagonalSpd::multiply(const double* x, double* y) const {
  using V = Eigen::Matrix<double, 6, 1>;
  for (int I = 0; I < nb_; ++I) {
    const auto i = static_cast<std::size_t>(I);
    V yi = D_[i].lazyProduct(Eigen::Map<const V>(x + 6 * I));
    if (I > 0) yi.noalias() += E_[i - 1] * Eigen::Map<const V>(x + 6 * (I - 1));
    if (I + 1 < nb_) yi.noalias() += E_[i].transpose() * Eigen::Map<const V>(x + 6 * (I + 1));
    Eigen::Map<V>(y + 6 * I) = yi;
  }
}

void BlockTridiagonalSpd::column(int i, double* col) const {
  std::fill(col, col + n_, 0.0);
  const int I = i / 6, c = i % 6;
  const auto u = static_cast<std::size_t>(I);
  for (int r = 0; r < 6; ++r) col[6 * I + r] = D_[u](r, c);
  if (I + 1 < nb_)
    for (int r = 0; r < 6; ++r) col[6 * (I + 1) + r] = E_[u](r, c);
  if (I > 0)
    for (int r = 0; r < 6; ++r) col[6 * (I - 1) + r] = E_[u - 1](c, r);
}

void BlockTridiagonalSpd::prescribe(int i, double x_i, double* rhs) {
  const int I = i / 6, c = i % 6;
  const auto u = static_cast<std::size_t>(I);
  for (int r = 0; r < 6; ++r) {
    if (r != c) rhs[6 * I + r] -= D_[u](r, c) * x_i;
    D_[u](r, c) = D_[u](c, r) = r == c ? 1.0 : 0.0;
  }
  if (I + 1 < nb_)
    for (int r = 0; r < 6; ++r) {
      rhs[6 * (I + 1) + r] -= E_[u](r, c) * x_i;
      E_[u](r, c) = 0.0;
    }
  if (I > 0)
    for (int r = 0; r < 6; ++r) {
      rhs[6 * (I - 1) + r] -= E_[u - 1](c, r) * x_i;
      E_[u - 1](c, r) = 0.0;
    }
  rhs[i] = x_i;
}

namespace {

using V6 = BlockTridiagonalSpd::Vec6;
using Block = BlockTridiagonalSpd::Block;

// Cholesky in place: the lower triangle of A becomes L (L Lᵀ = A; above it is left as it was),
// inv_d the reciprocals of L's diagonal. False when a pivot is not positive (A not positive
// definite). Left-looking, column by column on fixed-size columns (unrolled).
bool cholesky(Block& A, V6& inv_d) {
  for (int j = 0; j < 6; ++j) {
    for (int k = 0; k < j; ++k) A.col(j).tail(6 - j) -= A(j, k) * A.col(k).tail(6 - j);
    const double d = A(j, j);
    if (!(d > 0.0)) return false;
    const double l = std::sqrt(d);
    A(j, j) = l;
    inv_d[j] = 1.0 / l;
    A.col(j).tail(5 - j) *= inv_d[j];
  }
  return true;
}

// X ← X L⁻ᵀ (L lower, reciprocals of its diagonal inv_d): X Lᵀ = X_old, column by column.
void solve_right_transpose(const Block& L, const V6& inv_d, Block& X) {
  for (int j = 0; j < 6; ++j) {
    for (int k = 0; k < j; ++k) X.col(j) -= L(j, k) * X.col(k);
    X.col(j) *= inv_d[j];
  }
}

}  // namespace

bool BlockTridiagonalSpd::factorize() {
  V6 inv_d;
  for (int I = 0; I < nb_; ++I) {
    const auto i = static_cast<std::size_t>(I);
    if (I > 0) D_[i].noalias() -= E_[i - 1].lazyProduct(E_[i - 1].transpose());
    if (!cholesky(D_[i], inv_d)) return false;
    if (I + 1 < nb_) solve_right_transpose(D_[i], inv_d, E_[i]);  // F_i = E_i L_i⁻ᵀ
    // X_i = L_i⁻ᵀ (upper) in place of L_i: each block step of the solves is one product.
    Block X = Block::Identity();
    solve_right_transpose(D_[i], inv_d, X);
    D_[i] = X;
  }
  return true;
}

void BlockTridiagonalSpd::solve(double* b, int nrhs) const {
  for (int k = 0; k < nrhs; ++k) {
    double* x = b + static_cast<std::ptrdiff_t>(k) * n_;
    // L y = b: y_i = X_iᵀ (b_i − F_{i−1} y_{i−1}).
    for (int I = 0; I < nb_; ++I) {
      const auto i = static_cast<std::size_t>(I);
      Eigen::Map<V6> xi(x + 6 * I);
      V6 t = xi;
      if (I > 0) t.noalias() -= E_[i - 1] * Eigen::Map<const V6>(x + 6 * (I - 1));
      xi.noalias() = D_[i].transpose() * t;
    }
    backward(x);
  }
}

void BlockTridiagonalSpd::backward(double* x) const {
  // Lᵀ x = y: x_i = X_i (y_i − F_iᵀ x_{i+1}).
  for (int I = nb_ - 1; I >= 0; --I) {
    const auto i = static_cast<std::size_t>(I);
    Eigen::Map<V6> xi(x + 6 * I);
    V6 t = xi;
    if (I + 1 < nb_) t.noalias() -= E_[i].transpose() * Eigen::Map<const V6>(x + 6 * (I + 1));
    xi.noalias() = D_[i] * t;
  }
}

void BlockTridiagonalSpd::solve_last(const Vec6& b_last, double* x) const {
  // L y = b with b zero before the last block: y is too, y_N = X_Nᵀ b_N; then the backward
  // sweep as solve().
  std::fill(x, x + n_, 0.0);
  const auto last = static_cast<std::size_t>(nb_ - 1);
  Eigen::Map<V6>(x + 6 * (nb_ - 1)).noalias() = D_[last].transpose() * b_last;
  backward(x);
}

BlockTridiagonalSpd::Block BlockTridiagonalSpd::inverse_last_block() const {
  // A⁻¹ = L⁻ᵀ L⁻¹ with L⁻¹ block lower triangular: its last block column is L_N⁻¹ alone, so
  // (A⁻¹)_NN = L_N⁻ᵀ L_N⁻¹ = X_N X_Nᵀ.
  const Block& X = D_[static_cast<std::size_t>(nb_ - 1)];
  return X.lazyProduct(X.transpose());
}

}  // namespace abreast::mooring
