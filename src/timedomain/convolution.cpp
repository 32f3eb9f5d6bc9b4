// See convolution.hpp.
#include "timedomain/convolution.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include <fmt/format.h>
#include <unsupported/Eigen/FFT>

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

// ---- PartitionedConvolution -------------------------------------------------------------

struct PartitionedConvolution::Fft {
  explicit Fft(int L) : real(2 * static_cast<std::size_t>(L)), spectrum(static_cast<std::size_t>(L) + 1) {
    fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    fft.SetFlag(Eigen::FFT<double>::Unscaled);
    forward();  // kissfft builds its plans and scratch on first use: here, not in a step
    inverse();
  }
  Eigen::FFT<double> fft;
  std::vector<double> real;                     // 2L samples
  std::vector<std::complex<double>> spectrum;   // L + 1 bins
  void forward() { fft.fwd(spectrum.data(), real.data(), static_cast<Eigen::Index>(real.size())); }
  void inverse() { fft.inv(real.data(), spectrum.data(), static_cast<Eigen::Index>(real.size())); }
  int block() const { return static_cast<int>(spectrum.size()) - 1; }
};

PartitionedConvolution::FftHandle::FftHandle(int block) : fft(std::make_unique<Fft>(block)) {}
PartitionedConvolution::FftHandle::FftHandle(const FftHandle& other) : fft(std::make_unique<Fft>(other->block())) {}
PartitionedConvolution::FftHandle::~FftHandle() = default;

int PartitionedConvolution::default_block(int window_steps) {
  const double target = 2.0 * std::sqrt(std::max(1, window_steps));
  int L = 4;
  while (2 * L <= window_steps && std::abs(std::log2(2.0 * L / target)) < std::abs(std::log2(L / target))) L *= 2;
  return L;
}

PartitionedConvolution::PartitionedConvolution(const RetardationKernels& k, int block) {
  if (k.n_samples() < 2)
    throw std::invalid_argument(fmt::format("timedomain: convolution with {} kernel samples, expected ≥ 2", k.n_samples()));
  n_ = k.n_dofs();
  N_ = k.n_samples() - 1;
  dt_ = k.time_step;
  L_ = block == 0 ? default_block(N_) : block;
  if (L_ < 2 || (L_ & (L_ - 1)) != 0)
    throw std::invalid_argument(fmt::format("timedomain: convolution block {}, expected a power of two ≥ 2", L_));
  P_ = N_ / L_;
  fft_ = FftHandle(L_);
  const auto n = static_cast<Eigen::Index>(n_);
  auto w = [&](int j) -> Eigen::MatrixXd {  // the trapezoid's weight of lag j
    if (j > N_) return Eigen::MatrixXd::Zero(n, n);
    return (j < N_ ? dt_ : 0.5 * dt_) * k.K[static_cast<std::size_t>(j)];
  };
  gain_ = 0.5 * dt_ * k.K[0];
  head_weights_.resize(n, n * (L_ - 1));
  for (int j = 1; j < L_; ++j) head_weights_.middleCols(n * (L_ - 1 - j), n) = w(j);
  // Tail partitions: H_q(k) = FFT_2L of lags qL … qL + L − 1 per entry, scaled by 1/(2L)
  // (the inverse FFT is unscaled).
  H_.assign(static_cast<std::size_t>(L_) + 1, Eigen::MatrixXcd::Zero(n, n * P_));
  const double scale = 1.0 / (2.0 * L_);
  std::vector<Eigen::MatrixXd> lags(static_cast<std::size_t>(L_));
  for (int q = 1; q <= P_; ++q) {
    for (int t = 0; t < L_; ++t) lags[static_cast<std::size_t>(t)] = w(q * L_ + t);
    for (Eigen::Index a = 0; a < n; ++a)
      for (Eigen::Index b = 0; b < n; ++b) {
        std::fill(fft_->real.begin(), fft_->real.end(), 0.0);
        for (int t = 0; t < L_; ++t) fft_->real[static_cast<std::size_t>(t)] = lags[static_cast<std::size_t>(t)](a, b);
        fft_->forward();
        for (int bin = 0; bin <= L_; ++bin)
          H_[static_cast<std::size_t>(bin)](a, n * (q - 1) + b) = scale * fft_->spectrum[static_cast<std::size_t>(bin)];
      }
  }
  input_ = Eigen::MatrixXd::Zero(n, 2 * static_cast<Eigen::Index>(L_));
  ring_ = Eigen::MatrixXcd::Zero(n * 2 * P_, L_ + 1);
  tail_ = Eigen::MatrixXd::Zero(n, L_);
  spectra_ = Eigen::MatrixXcd::Zero(n, L_ + 1);
  history_ = Eigen::VectorXd::Zero(n);
}

void PartitionedConvolution::update_history() {
  const auto r = static_cast<Eigen::Index>(count_ % L_);
  const auto n = static_cast<Eigen::Index>(n_);
  // Columns r + 1 … r + L − 1 of the two blocks are ẋ_{n−L+1} … ẋ_{n−1} (n = count_).
  const Eigen::Map<const Eigen::VectorXd> window(input_.data() + (r + 1) * n, n * (L_ - 1));
  history_ = tail_.col(r);
  history_.noalias() += head_weights_ * window;
}

void PartitionedConvolution::end_of_block() {
  const auto n = static_cast<Eigen::Index>(n_);
  if (P_ > 0) {
    // The spectra of the last two blocks, per DOF, into the ring's new newest slot.
    ring_head_ = (ring_head_ == 0 ? P_ : ring_head_) - 1;
    for (Eigen::Index b = 0; b < n; ++b) {
      for (Eigen::Index m = 0; m < 2 * L_; ++m) fft_->real[static_cast<std::size_t>(m)] = input_(b, m);
      fft_->forward();
      for (int bin = 0; bin <= L_; ++bin) {
        const std::complex<double> x = fft_->spectrum[static_cast<std::size_t>(bin)];
        ring_(n * ring_head_ + b, bin) = x;
        ring_(n * (ring_head_ + P_) + b, bin) = x;
      }
    }
    // Y_c(k) = Σ_q H_q(k) X_{c−q}(k), then per output DOF the inverse FFT's last L samples.
    Eigen::MatrixXcd& Y = spectra_;
    for (int bin = 0; bin <= L_; ++bin)
      Y.col(bin).noalias() = H_[static_cast<std::size_t>(bin)] * ring_.col(bin).segment(n * ring_head_, n * P_);
    for (Eigen::Index a = 0; a < n; ++a) {
      for (int bin = 0; bin <= L_; ++bin) fft_->spectrum[static_cast<std::size_t>(bin)] = Y(a, bin);
      fft_->inverse();
      for (Eigen::Index r = 0; r < L_; ++r) tail_(a, r) = fft_->real[static_cast<std::size_t>(L_ + r)];
    }
  }
  input_.leftCols(L_) = input_.rightCols(L_);
}

void PartitionedConvolution::push(const Eigen::Ref<const Eigen::VectorXd>& v) {
  input_.col(L_ + static_cast<Eigen::Index>(count_ % L_)) = v;
  ++count_;
  if (count_ % L_ == 0) end_of_block();
  update_history();
}

void PartitionedConvolution::reset() {
  count_ = 0;
  ring_head_ = 0;
  input_.setZero();
  ring_.setZero();
  tail_.setZero();
  history_.setZero();
}

void PartitionedConvolution::save_state(std::vector<double>& out) const {
  out.push_back(static_cast<double>(count_));
  out.push_back(static_cast<double>(ring_head_));
  out.insert(out.end(), input_.data(), input_.data() + input_.size());
  // The ring's first P slots (the other P are their copy), real and imaginary parts.
  const auto n = static_cast<Eigen::Index>(n_);
  for (int bin = 0; bin <= L_; ++bin)
    for (Eigen::Index i = 0; i < n * P_; ++i) {
      out.push_back(ring_(i, bin).real());
      out.push_back(ring_(i, bin).imag());
    }
  out.insert(out.end(), tail_.data(), tail_.data() + tail_.size());
}

void PartitionedConvolution::load_state(std::span<const double>& in) {
  double head[2] = {0.0, 0.0};
  take_memory_state(in, head, 2);
  if (!(head[0] >= 0 && head[0] < 9.0e15) || head[0] != std::floor(head[0]) || !(head[1] >= 0 && head[1] < std::max(P_, 1)) ||
      head[1] != std::floor(head[1]))
    throw std::invalid_argument(fmt::format("timedomain: saved partitioned convolution step {} / ring slot {} outside 0 … {}",
                                            head[0], head[1], std::max(P_, 1) - 1));
  count_ = static_cast<long long>(head[0]);
  ring_head_ = static_cast<int>(head[1]);
  take_memory_state(in, input_.data(), static_cast<std::size_t>(input_.size()));
  const auto n = static_cast<Eigen::Index>(n_);
  std::vector<double> ring(2 * static_cast<std::size_t>(n * P_) * static_cast<std::size_t>(L_ + 1));
  take_memory_state(in, ring.data(), ring.size());
  std::size_t at = 0;
  for (int bin = 0; bin <= L_; ++bin)
    for (Eigen::Index i = 0; i < n * P_; ++i, at += 2) {
      ring_(i, bin) = {ring[at], ring[at + 1]};
      ring_(i + n * P_, bin) = ring_(i, bin);
    }
  take_memory_state(in, tail_.data(), static_cast<std::size_t>(tail_.size()));
  update_history();
}

std::unique_ptr<RadiationMemory> make_convolution(const RetardationKernels& kernels) {
  if (kernels.n_samples() - 1 >= kPartitionedMinSteps) return std::make_unique<PartitionedConvolution>(kernels);
  return std::make_unique<DirectConvolution>(kernels);
}

}  // namespace abreast::timedomain
