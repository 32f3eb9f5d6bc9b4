// See block_tridiagonal.hpp.
#include "mooring/block_tridiagonal.hpp"

#include <algorithm>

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

bool BlockTridiagonalSpd::factorize() {
  for (int I = 0; I < nb_; ++I) {
    const auto i = static_cast<std::size_t>(I);
    if (I > 0) D_[i].noalias() -= E_[i - 1].lazyProduct(E_[i - 1].transpose());
    Eigen::LLT<Eigen::Ref<Block>> llt(D_[i]);  // in place: D_i's lower triangle becomes L_i
    if (llt.info() != Eigen::Success) return false;
    // L_i⁻¹ (lower triangular, exact zeros above) in place of L_i: the solves become 6 × 6
    // products, F_i = E_i L_i⁻ᵀ one product.
    Block inv = Block::Identity();
    D_[i].triangularView<Eigen::Lower>().solveInPlace(inv);
    D_[i] = inv;
    if (I + 1 < nb_) E_[i] = (E_[i] * D_[i].transpose()).eval();
  }
  return true;
}

void BlockTridiagonalSpd::solve(double* b, int nrhs) const {
  using V = Eigen::Matrix<double, 6, 1>;
  for (int k = 0; k < nrhs; ++k) {
    double* x = b + static_cast<std::ptrdiff_t>(k) * n_;
    // L y = b: y_i = L_i⁻¹ (b_i − F_{i−1} y_{i−1}).
    for (int I = 0; I < nb_; ++I) {
      const auto i = static_cast<std::size_t>(I);
      Eigen::Map<V> xi(x + 6 * I);
      V t = xi;
      if (I > 0) t.noalias() -= E_[i - 1] * Eigen::Map<const V>(x + 6 * (I - 1));
      xi.noalias() = D_[i] * t;
    }
    // Lᵀ x = y: x_i = L_i⁻ᵀ (y_i − F_iᵀ x_{i+1}).
    for (int I = nb_ - 1; I >= 0; --I) {
      const auto i = static_cast<std::size_t>(I);
      Eigen::Map<V> xi(x + 6 * I);
      V t = xi;
      if (I + 1 < nb_) t.noalias() -= E_[i].transpose() * Eigen::Map<const V>(x + 6 * (I + 1));
      xi.noalias() = D_[i].transpose() * t;
    }
  }
}

}  // namespace abreast::mooring
