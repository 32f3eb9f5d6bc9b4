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
// 24 µs per 12 × 12 step with a 60 s window (docs/performance.md). PartitionedConvolution
// below is the same sum by FFT blocks (3.05 µs there), what `radiation: convolution` runs
// from kPartitionedMinSteps on (make_convolution).
// Depends on: kernels.hpp, Eigen (and, in the .cpp, Eigen's unsupported FFT module).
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

/// The same trapezoidal convolution as DirectConvolution, the window split into blocks of L
/// steps (uniformly partitioned overlap-save; Stockham 1966, "High-speed convolution and
/// correlation", AFIPS 28; Gardner 1995, J. Audio Eng. Soc. 43(3) for the zero-latency split;
/// docs/theory_timedomain.md §5):
///   μ_n = ½dt K_0 ẋ_n + Σ_{j=1}^{L−1} w_j ẋ_{n−j}  +  Σ_{q=1}^{P} Σ_{t=0}^{L−1} w_{qL+t} ẋ_{n−qL−t},
/// w_j = dt K_j (½ dt K_N at j = N, 0 beyond). The first sum (the head, L − 1 lags) is direct,
/// every step, as DirectConvolution; the second (the tail, lags L … N) uses only velocities of
/// completed blocks, so it is formed once per block for the block's L outputs: the real FFT of
/// size 2L of the last two input blocks per DOF, kept in a ring of the P latest spectra X_b,
/// gives Y_c(k) = Σ_q H_q(k) X_{c−q}(k) (H_q the spectra of the n × n kernel partitions,
/// zero-padded to 2L), whose inverse FFT's last L samples are the tail of block c's steps.
/// Per step that is n²(L − 1) multiply-adds of the head plus, amortised, n²·P·(L + 1)/L complex
/// multiply-adds and 2n FFTs of 2L points per L steps, against n²·N for the direct sum; and the
/// spectra are read once per block, not the whole window every step (the direct sum is bound
/// by memory bandwidth once n²N doubles leave the cache). L is chosen by default_block().
/// Equal to DirectConvolution to round-off (the FFT's ≈ 1e-16·log₂(2L) relative to the tail's
/// magnitude). Measured (tests/timedomain/test_memory.cpp, a coupled 2 × 2 kernel, 1200 steps,
/// L = 4 … 256): max|Δμ|/max|μ| ≤ 2.1e-15; a checkpoint mid-block resumes bit for bit. Cost per
/// step: below (kPartitionedMinSteps) and docs/performance.md. FFT: Eigen's (unsupported/Eigen/FFT, its
/// default kissfft back end, part of Debian's libeigen3-dev).
class PartitionedConvolution final : public RadiationMemory {
 public:
  /// block = 0: default_block(N). Throws std::invalid_argument when the kernels have fewer
  /// than 2 samples or the block is not a power of two ≥ 2.
  explicit PartitionedConvolution(const RetardationKernels& kernels, int block = 0);
  std::unique_ptr<RadiationMemory> clone() const override { return std::make_unique<PartitionedConvolution>(*this); }

  int n_dofs() const override { return n_; }
  double time_step() const override { return dt_; }
  const Eigen::MatrixXd& instantaneous_gain() const override { return gain_; }
  const Eigen::VectorXd& history() const override { return history_; }
  void push(const Eigen::Ref<const Eigen::VectorXd>& velocity) override;
  void reset() override;
  /// The step count, the two input blocks, the ring of input spectra and the current
  /// block's tail (bit for bit).
  void save_state(std::vector<double>& out) const override;
  void load_state(std::span<const double>& in) override;
  int window_steps() const { return N_; }   ///< N: the memory in steps
  int block() const { return L_; }          ///< L
  int partitions() const { return P_; }     ///< P: tail partitions of L lags each
  /// The power of two nearest 2√N (which minimises the per-step count above), at least 4.
  static int default_block(int window_steps);

 private:
  void update_history();
  void end_of_block();

  struct Fft;                          // Eigen's FFT object and its scratch (kept out of this header)
  struct FftHandle {                   // a copy gets a fresh one: plans and scratch hold nothing of the run
    std::unique_ptr<Fft> fft;
    explicit FftHandle(int block);
    FftHandle(const FftHandle& other);
    FftHandle(FftHandle&&) noexcept = default;
    FftHandle& operator=(FftHandle&&) noexcept = default;
    ~FftHandle();
    Fft* operator->() const { return fft.get(); }
  };
  FftHandle fft_{2};
  int n_ = 0, N_ = 0, L_ = 0, P_ = 0;
  long long count_ = 0;                // velocities pushed
  int ring_head_ = 0;                  // newest spectrum at slot ring_head_ (and + P)
  double dt_ = 0.0;
  Eigen::MatrixXd gain_;               // ½ dt K_0
  Eigen::MatrixXd head_weights_;       // n × n(L − 1): [w_{L−1}, …, w_1] (oldest lag first)
  Eigen::MatrixXd input_;              // n × 2L: the previous and the current block
  std::vector<Eigen::MatrixXcd> H_;    // per bin k (L + 1): n × nP, [H_1(k) … H_P(k)]/(2L)
  Eigen::MatrixXcd ring_;              // n·2P × (L + 1): the spectra, slot-major, doubled
  Eigen::MatrixXd tail_;               // n × L: the tail of the current block's steps
  Eigen::MatrixXcd spectra_;           // n × (L + 1): Y_c (scratch of end_of_block)
  Eigen::VectorXd history_;
};

/// The memory `radiation: convolution` uses: PartitionedConvolution when the window is at
/// least kPartitionedMinSteps steps, else DirectConvolution. Measured (bench_timedomain, 12 × 12
/// dense kernels, one core, 2026-12-25, load ≈ 3): 100 steps 1.14 µs against 1.94; 1200 steps
/// (60 s at 0.05 s) 3.18 against 26.1; 8000 steps (400 s) 8.8 against 167 (the direct sum's
/// 9 MB of weights no longer fit the cache). Below 100 steps it is not measured: direct.
inline constexpr int kPartitionedMinSteps = 100;
std::unique_ptr<RadiationMemory> make_convolution(const RetardationKernels& kernels);

}  // namespace abreast::timedomain
