// State-space realisation of the radiation-memory kernels (docs/theory_timedomain.md §5):
// one SISO system per entry K_ij that is not negligible,
//   K_ij(t) ≈ Σ_q e^{σ_q t}(a_q cos β_q t + b_q sin β_q t),   σ_q < 0,
// i.e. ż = A z + b ẋ_j, μ_i += c z with A block diagonal (1 × 1 for a real pole, 2 × 2
// [[σ, β], [−β, σ]] for a pair), so K_ij(t) = c e^{At} b.
// Identification: Kung's (1978) SVD realisation of the sampled impulse response — the
// Hankel matrix H0 = [h_{i+j}] of h_m = K_ij(m Δt_f) (at most `fit_samples` samples over the
// memory) is truncated to its r largest singular values, A_d = S^{−½}Uᵀ H1 V S^{−½} with the
// shifted Hankel H1 = [h_{i+j+1}], poles σ + iβ = ln(λ(A_d))/Δt_f; then the residues
// (a, b) by linear least squares on the samples (Taghipour, Perez & Moan 2008 compare this
// realisation-theory route with frequency-domain fits; Kristiansen, Egeland & Fossen 2005;
// Perez & Fossen 2008 for the passivity requirement). Order: the smallest r = 1 …
// max_order whose relative L2 error over [0, T], ‖K_fit − K‖/‖K‖ (‖K‖ floored at
// `negligible`·sqrt(‖K_ii‖‖K_jj‖) for small couplings), is ≤ `tolerance` and, on the
// diagonal, with Re K_ii,fit(iω) ≥ −passivity_tolerance·max Re K_ii,fit. Stability is
// enforced: a pole with σ ≥ 0 is reflected to −|σ| (at least 1/(100 T)) before the residues
// are fitted; poles on the negative real axis of A_d (oscillation at the sampling Nyquist
// frequency) are dropped. Passivity is checked, not enforced: the Hermitian part of the n × n
// transfer matrix, Re K_fit(iω) (K_fit(s) = Σ c(sI − A)⁻¹b, K(iω) = B(ω) + iω(A(ω) − A∞)),
// must be positive semi-definite on a dense ω grid; its smallest eigenvalue relative to the
// largest is reported.
// Cost of the fit: one SVD and one Uᵀ H1 V per entry (order r's A_d is its leading r × r
// block); each mode's samples e^{(σ+iβ)kΔt} by the recurrence w_{k+1} = w_k e^{(σ+iβ)Δt},
// re-anchored with exp/sincos every 64 samples (rounding ≤ ~1e-14 relative) for the residues'
// least squares and the L2 error. The two barges' 12 × 12 kernels of 5,279 samples
// (td_two_barges_resolved.nc): 1.38 → 1.12 s CPU with the defaults (750 states), 3.92 → 1.84 s
// with tolerance 0.001 and max_order 80 (1,866 states; then the pair's RAO is within 0.94 %
// and 0.0081 rad of its database's, test_floating.cpp), the same fits as before.
// Reuse: fit_state_space keeps its last fit (below); a sweep on one database fits once.
// Stepping: exact for a velocity linear over each step (first-order hold),
//   z_{k+1} = Φ z_k + Γ0 ẋ_k + Γ1 ẋ_{k+1},  Φ = e^{Ah},  Γ0 + Γ1 = ∫₀ʰ e^{As} ds b,
//   Γ1 = ∫₀ʰ e^{A(h−s)} b s/h ds,
// from one matrix exponential of the augmented [[A, b, 0], [0, 0, 1/h], [0, 0, 0]]h per mode
// at set-up; μ_{k+1} = history + D ẋ_{k+1} with D_ij = Σ c Γ1. No allocation per step.
// The step carries p_k = Φ z_k + Γ0 ẋ_k instead of z_k (p_{k+1} = Φ p_k + (ΦΓ1 + Γ0) ẋ_{k+1},
// history = c p), scaled per mode to output Re P (StateSpaceMemory below), in AVX2 lanes of
// 4 modes (lanes.hpp): the same transfer function, 6 multiply-adds per mode and step.
// Measured (tests/timedomain/test_memory.cpp, test_kernels_bem.cpp; theory_timedomain.md §6):
// analytic two-mode kernel 4 states per entry, fit error 4.5e-4, harmonic force within 0.21 %,
// 0.05 % RMS from the direct convolution for a broadband velocity; hemisphere BEM kernels
// 5-6 states per entry, fitted B within 0.20 % of the BEM's, passivity margin −8.7e-4;
// 0.32 µs per 12 × 12 step with 572 states (1.05 µs before the p-form and the lanes), 0.50 µs
// with the two ships' 1080 states (2.0 µs before); a 1 h run of the two ships with state space
// and drift moves as the former code's within 6.0e-13 of each DOF's largest motion (round-off
// through a different but equal recursion); without AVX2 (baseline lanes) 2.2 µs for the 1080
// (docs/performance.md).
// Depends on: kernels.hpp, convolution.hpp (the RadiationMemory interface), Eigen
// (unsupported MatrixFunctions for the exponential).
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "timedomain/convolution.hpp"
#include "timedomain/kernels.hpp"

namespace abreast::timedomain {

struct StateSpaceOptions {
  double tolerance = 0.01;            ///< relative L2 error of every fitted entry over [0, T], in (0, 1)
  int max_order = 24;                 ///< largest number of states per entry, ≥ 1
  int fit_samples = 400;              ///< Hankel from at most this many samples, ≥ 8
  double negligible = 1e-4;           ///< ‖K_ij‖ ≤ negligible·sqrt(‖K_ii‖‖K_jj‖): no system
  double passivity_tolerance = 1e-3;  ///< allowed λ_min(Re K_fit) / λ_max(Re K_fit) below 0
  int passivity_points = 2000;        ///< ω grid of the passivity check, ≥ 10
  void validate() const;              ///< throws std::invalid_argument naming the option
};

/// One exponential mode e^{σt}(a cos βt + b sin βt); β = 0: a real pole (b unused).
struct KernelMode {
  double sigma = 0.0;  ///< 1/s, < 0
  double beta = 0.0;   ///< rad/s, ≥ 0
  double a = 0.0;      ///< residue of the cosine part (units of K)
  double b = 0.0;      ///< residue of the sine part
};

/// The fitted system of one kernel entry K_ij (force on DOF row due to velocity of DOF col).
struct KernelEntryFit {
  int row = 0, col = 0;
  std::vector<KernelMode> modes;
  double error = 0.0;       ///< relative L2 error over the kernel samples
  bool converged = false;   ///< error ≤ tolerance (and diagonal passive) at this order
  int reflected = 0;        ///< poles moved from σ ≥ 0 to the left half plane
  int states() const;       ///< 1 per real mode, 2 per pair
  double kernel(double t) const;                       ///< K_fit(t), t ≥ 0 (s)
  std::complex<double> transfer(double omega) const;   ///< ∫₀^∞ K_fit e^{−iωt} dt
};

struct StateSpaceFit {
  int n_dofs = 0;
  std::vector<KernelEntryFit> entries;  ///< the non-negligible entries
  int states = 0;                       ///< total number of states
  double max_error = 0.0;               ///< worst entry error
  double max_sigma = 0.0;               ///< largest Re(pole), 1/s (< 0: stable)
  bool stable = false;
  double passivity_margin = 0.0;        ///< min over the grid of λ_min(Re K_fit(iω)) / max λ_max
  double passivity_omega = 0.0;         ///< rad/s where λ_min is smallest
  bool passive = false;                 ///< passivity_margin ≥ −passivity_tolerance
  /// max over band ω_k and entries of |Re K_fit,ij(iω_k) − B_ij(ω_k)| / sqrt(max|B_ii| max|B_jj|)
  double band_error = 0.0;
  bool reused = false;                  ///< a copy of the previous call's fit (same kernels and options)
  std::vector<std::string> warnings;

  Eigen::MatrixXcd transfer(double omega) const;  ///< K_fit(iω), n × n
  Eigen::MatrixXd kernel(double t) const;         ///< K_fit(t), n × n
};

/// Fits every non-negligible kernel entry (see the file header). Entries with K_ji = K_ij
/// (to 1e-9 relative) share one fit (each still gets its own states: the inputs differ).
/// Throws std::invalid_argument for bad options or kernels with fewer than 8 samples.
/// The last fit is kept in the process with a copy of what it read (K, time_step, memory,
/// band_omega, band_damping, every option): a call with all of them equal (exactly, not by a
/// hash) returns a copy of it with `reused` set, without fitting again (a sweep of frequencies,
/// seeds or headings on one database fits once). Thread-safe. The copy stays for the process's
/// life (the two barges' 12 × 12 × 5,279 samples: 6 MB).
StateSpaceFit fit_state_space(const RetardationKernels& kernels, const StateSpaceOptions& options = {});

/// The memory force of a StateSpaceFit, stepped exactly with first-order hold.
class StateSpaceMemory final : public RadiationMemory {
 public:
  /// dt: the step, s (> 0, any value: the realisation is continuous in time).
  StateSpaceMemory(const StateSpaceFit& fit, double dt);
  std::unique_ptr<RadiationMemory> clone() const override { return std::make_unique<StateSpaceMemory>(*this); }

  int n_dofs() const override { return n_; }
  double time_step() const override { return dt_; }
  const Eigen::MatrixXd& instantaneous_gain() const override { return gain_; }
  const Eigen::VectorXd& history() const override { return history_; }
  void push(const Eigen::Ref<const Eigen::VectorXd>& velocity) override;
  void reset() override;
  /// Per mode lane its two states p (below), then the history force.
  void save_state(std::vector<double>& out) const override;
  void load_state(std::span<const double>& in) override;
  int states() const { return 2 * modes_; }  ///< stored states (a real mode uses 1 of its 2)

 private:
  // Per mode, in the state p_k = Φ z_k + Γ0 ẋ_k (the part of z_{k+1} known at step k) scaled
  // so that its output is p_a: as a complex number P = C(p_a + i p_b), C = c_a − i c_b,
  //   P_{k+1} = λ P_k + C(Φ Γ1 + Γ0) ẋ_{k+1},  λ = α − iβ (Φ = [[α, β], [−β, α]]),
  // history_{k+1} = Σ Re P_{k+1}: 6 multiply-adds per mode and step. Modes sit in lanes of 4,
  // grouped by output DOF (each output's lanes padded to a multiple of 4 with zero modes).
  int n_ = 0;
  double dt_ = 0.0;
  int modes_ = 0;                 // fitted modes (the lanes without padding)
  std::vector<int> group_begin_;  // per output DOF its first group of 4 lanes; n_ + 1 entries
  std::vector<int> in_;           // per lane its input DOF
  std::vector<double> coef_;      // per group α[4], β[4], Re CΓ[4], Im CΓ[4]
  std::vector<double> state_;     // per group Re P[4], Im P[4]
  Eigen::MatrixXd gain_;
  Eigen::VectorXd history_;
};

}  // namespace abreast::timedomain
