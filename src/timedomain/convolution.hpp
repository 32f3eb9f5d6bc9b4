// The radiation-memory force μ(t_n) = ∫₀^{t_n} K(t_n − τ) ẋ(τ) dτ of the Cummins equation
// (kernels.hpp; docs/theory_timedomain.md §5), step by step, by direct convolution over the
// memory window T = N·dt with the trapezoidal rule on the kernel samples K_j = K(j·dt):
//   μ_n = dt [½ K_0 ẋ_n + Σ_{j=1}^{N−1} K_j ẋ_{n−j} + ½ K_N ẋ_{n−N}],   ẋ_{m<0} = 0
// (the body at rest before t = 0; the window truncates the integral at T). μ_n is split
// into the part from the history, fixed once ẋ_{n−1} is known, and the instantaneous
// gain D = ½ dt K_0 on the current velocity, so an implicit step can put D into its matrix.
// The history is a circular buffer of the last N velocities stored twice (positions p and
// p + N), so the window is always one contiguous block and the history force one
// matrix-vector product with [dt K_1 … dt K_{N−1}, ½dt K_N] (n × nN); all of it is
// allocated at set-up, nothing per step; save_state/load_state carry the history to a
// checkpoint and back, bit for bit. Trapezoid error O(dt²). Measured
// (tests/timedomain/test_memory.cpp, analytic kernel, dt = 0.05 s, T = 60 s): the steady
// force of a harmonic velocity within 0.18 % of Re{[B − iω(A − A∞)] V e^{−iωt}} at six ω;
// 24 µs per 12 × 12 step with a 60 s window (docs/performance.md).
// Depends on: kernels.hpp, Eigen.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "timedomain/kernels.hpp"

namespace abreast::timedomain {

/// A radiation-memory force element: μ_n = history() + instantaneous_gain()·ẋ_n.
/// Protocol per step n: the engine reads history() (or calls force(ẋ_n) with a trial
/// velocity, as often as it likes), then commits the step's velocity with push(ẋ_n).
class RadiationMemory {
 public:
  virtual ~RadiationMemory() = default;
  /// A deep copy, history included (the force element that owns it is copied with the run).
  virtual std::unique_ptr<RadiationMemory> clone() const = 0;
  virtual int n_dofs() const = 0;
  virtual double time_step() const = 0;                  ///< s
  /// ∂μ_n/∂ẋ_n, n × n (N·s/m ...; the force per unit velocity of this step).
  virtual const Eigen::MatrixXd& instantaneous_gain() const = 0;
  /// The part of μ_n fixed by the committed velocities ẋ_{n−1}, ẋ_{n−2}, … (N, N·m).
  virtual const Eigen::VectorXd& history() const = 0;
  /// Commit ẋ_n (m/s, rad/s; n entries) and advance to step n + 1.
  virtual void push(const Eigen::Ref<const Eigen::VectorXd>& velocity) = 0;
  /// Back to rest: no history.
  virtual void reset() = 0;
  /// The history (for checkpoints), appended to `out` as doubles: bit for bit what push()
  /// has built up, so that a memory built from the same kernels and given it back by
  /// load_state continues exactly.
  virtual void save_state(std::vector<double>& out) const = 0;
  /// Reads what save_state wrote from the front of `in` and advances `in` past it.
  /// @throws std::invalid_argument when `in` is too short.
  virtual void load_state(std::span<const double>& in) = 0;
  /// μ_n for the velocity ẋ_n of the current step, into `force` (n entries; no allocation).
  void force(const Eigen::Ref<const Eigen::VectorXd>& velocity, Eigen::Ref<Eigen::VectorXd> force) const {
    force = history();
    force.noalias() += instantaneous_gain() * velocity;
  }
};

/// For the memories' load_state: n doubles from the front of `in` into p, `in` advanced
/// past them; std::invalid_argument when fewer are left.
void take_memory_state(std::span<const double>& in, double* p, std::size_t n);

/// Direct convolution of the sampled kernels (see the file header).
class DirectConvolution final : public RadiationMemory {
 public:
  /// Throws std::invalid_argument when the kernels have fewer than 2 samples.
  explicit DirectConvolution(const RetardationKernels& kernels);
  std::unique_ptr<RadiationMemory> clone() const override { return std::make_unique<DirectConvolution>(*this); }

  int n_dofs() const override { return n_; }
  double time_step() const override { return dt_; }
  const Eigen::MatrixXd& instantaneous_gain() const override { return gain_; }
  const Eigen::VectorXd& history() const override { return history_; }
  void push(const Eigen::Ref<const Eigen::VectorXd>& velocity) override;
  void reset() override;
  /// The window's N velocities (the buffer's first half: its second half is the same),
  /// the head and the history force.
  void save_state(std::vector<double>& out) const override;
  void load_state(std::span<const double>& in) override;
  int window_steps() const { return N_; }  ///< N: the memory in steps

 private:
  int n_ = 0, N_ = 0, head_ = 0;
  double dt_ = 0.0;
  Eigen::MatrixXd weights_;  // n × nN: [dt K_1, …, dt K_{N−1}, ½ dt K_N]
  Eigen::MatrixXd buffer_;   // n × 2N: velocities, newest at column head_ (and head_ + N)
  Eigen::MatrixXd gain_;     // ½ dt K_0
  Eigen::VectorXd history_;
};

}  // namespace abreast::timedomain
