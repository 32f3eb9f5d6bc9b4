// See convolution.hpp.
#include "timedomain/convolution.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace abreast::timedomain {

DirectConvolution::DirectConvolution(const RetardationKernels& k) {
  if (k.n_samples() < 2)
    throw std::invalid_argument(fmt::format("timedomain: convolution with {} kernel samples, expected ≥ 2", k.n_samples()));
  n_ = k.n_dofs();
  N_ = k.n_samples() - 1;
  dt_ = k.time_step;
  weights_.resize(n_, static_cast<Eigen::Index>(n_) * N_);
  for (int j = 1; j <= N_; ++j) weights_.middleCols(static_cast<Eigen::Index>(j - 1) * n_, n_) = (j < N_ ? dt_ : 0.5 * dt_) * k.K[j];
  gain_ = 0.5 * dt_ * k.K[0];
  buffer_ = Eigen::MatrixXd::Zero(n_, 2 * static_cast<Eigen::Index>(N_));
  history_ = Eigen::VectorXd::Zero(n_);
  head_ = 0;
}

void DirectConvolution::push(const Eigen::Ref<const Eigen::VectorXd>& v) {
  head_ = (head_ == 0 ? N_ : head_) - 1;
  buffer_.col(head_) = v;
  buffer_.col(head_ + N_) = v;
  // Columns head_ … head_ + N − 1 are ẋ_n, ẋ_{n−1}, …: the lags 1 … N of step n + 1.
  const Eigen::Map<const Eigen::VectorXd> window(buffer_.data() + static_cast<Eigen::Index>(head_) * n_,
                                                 static_cast<Eigen::Index>(n_) * N_);
  history_.noalias() = weights_ * window;
}

void DirectConvolution::reset() {
  buffer_.setZero();
  history_.setZero();
  head_ = 0;
}

// Shared by the memories' load_state: n doubles from the front of `in`.
void take_memory_state(std::span<const double>& in, double* p, std::size_t n) {
  if (in.size() < n)
    throw std::invalid_argument(
        fmt::format("timedomain: the saved radiation memory ends early ({} values left, {} expected)", in.size(), n));
  std::copy_n(in.begin(), n, p);
  in = in.subspan(n);
}

void DirectConvolution::save_state(std::vector<double>& out) const {
  out.push_back(static_cast<double>(head_));
  const double* b = buffer_.data();
  out.insert(out.end(), b, b + static_cast<std::size_t>(n_) * static_cast<std::size_t>(N_));
  out.insert(out.end(), history_.data(), history_.data() + n_);
}

void DirectConvolution::load_state(std::span<const double>& in) {
  double head = 0.0;
  take_memory_state(in, &head, 1);
  if (!(head >= 0 && head < N_) || head != std::floor(head))
    throw std::invalid_argument(fmt::format("timedomain: saved convolution head {} outside 0 … {}", head, N_ - 1));
  head_ = static_cast<int>(head);
  const auto half = static_cast<std::size_t>(n_) * static_cast<std::size_t>(N_);
  take_memory_state(in, buffer_.data(), half);
  buffer_.rightCols(N_) = buffer_.leftCols(N_);
  take_memory_state(in, history_.data(), static_cast<std::size_t>(n_));
}

}  // namespace abreast::timedomain
