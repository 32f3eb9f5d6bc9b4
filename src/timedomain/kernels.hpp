// Radiation-memory kernels of the Cummins equation (docs/design/THEORY.md §2;
// docs/theory_timedomain.md §1-4) for n DOFs of any number of bodies, coupling included:
//   (M + A∞) ẍ + ∫₀ᵗ K(t − τ) ẋ(τ) dτ + C x = F(t),
//   K(t) = (2/π) ∫₀^∞ B(ω) cos ωt dω                                   (Cummins 1962),
//   A∞   = A(ω) + (1/ω) ∫₀^∞ K(t) sin ωt dt   at every ω of the band     (Ogilvie 1964).
// Convention e^{−iωt}: the frequency-domain radiation force (ω²A + iωB)ξ equals
// −A∞ẍ − μ(t) with μ = Re{[B(ω) − iω(A(ω) − A∞)] V e^{−iωt}} for ẋ = Re{V e^{−iωt}}.
//
// Quadrature of K (theory_timedomain.md §2): B is linear between the tabulated ω_k, is 0 at
// ω = 0 (linear from (0, 0) to the first ω_k: B(ω) → 0 as ω → 0 in deep water), and beyond
// the last ω_M = Ω follows B_ij(Ω)(Ω/ω)^{p_ij} with p_ij fitted (log-log least squares) to
// the last `tail_fit_points` tabulated values (clamped to [1.5, 12]; p = 3 where the last
// values change sign or do not decrease), tabulated on a geometric grid (ratio 1.04) up to
// Ω_end = Ω·min(1000, 10^{3/(p_min−1)}); the part beyond Ω_end is dropped and bounded. The
// whole piecewise-linear B is integrated exactly against cos ωt (trig_quadrature.hpp): no
// aliasing at any t. The sine transform of K (Ogilvie) and the cosine transform of K back to
// B use the same exact rule on K linear between its samples.
//
// Memory length, when not given: the smallest T after which every entry stays below
// `decay_tolerance` of its scale, |K_ij(t)| ≤ ε·sqrt(max|K_ii| max|K_jj|) for T ≤ t ≤ 2π/Δω_max
// (the time the tabulation resolves; theory_timedomain.md §3).
//
// Warnings (returned, never printed): memory T > π/Δω_max (the step is too coarse for the
// memory), a diagonal B_ii(ω_k) far off the line through its neighbours (an irregular
// frequency, or a peak the step does not resolve), a
// negative diagonal B_ii, a tail that carries more than 5 % of K_ii(0) (band too short).
// Measured errors (tests/timedomain/test_kernels.cpp; the analytic two-mode 2 × 2 kernel,
// band 0.05-10 rad/s every 0.025 rad/s, dt = 0.05 s): max |K − K_exact| 1.0e-3 of K(0) (at
// t = 0, from the tail; 3.2 % without it); B back from K within 0.20 % of max B (0.74 % at
// Δω = 0.05: it falls as Δω²); Ogilvie's mean A∞ within 5e-5, each ω within 0.31 %.
// Hemisphere BEM (test_kernels_bem.cpp): Ogilvie vs A(∞) −1.4 % surge, −0.6 % heave (+6 %
// surge without the tail); B back within 0.28 %. Details: theory_timedomain.md §6.
// Depends on: Eigen.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace abreast::timedomain {

/// Frequency-domain radiation coefficients of n DOFs (all bodies; n = 6N for N bodies),
/// as bem::FrequencyResult gives them: A(i, j), B(i, j) force on DOF i due to motion of j.
struct RadiationData {
  std::vector<double> omega;                 ///< rad/s: finite, > 0, strictly increasing, ≥ 2 values
  std::vector<Eigen::MatrixXd> added_mass;   ///< A(ω_k), n × n each (kg, kg·m, kg·m²)
  std::vector<Eigen::MatrixXd> damping;      ///< B(ω_k), n × n each (kg/s, kg·m/s, kg·m²/s)
  std::optional<Eigen::MatrixXd> added_mass_infinite;  ///< A(∞) when the BEM computed it, n × n
  std::optional<Eigen::MatrixXd> added_mass_zero;      ///< A(0) when the BEM computed it, n × n

  int n_dofs() const { return damping.empty() ? 0 : static_cast<int>(damping.front().rows()); }
  /// Throws std::invalid_argument with the member, index and value: fewer than 2
  /// frequencies, a frequency ≤ 0, non-finite or not strictly increasing, a matrix not n × n,
  /// list lengths that differ from omega's, a non-finite entry.
  void validate() const;
};

enum class TailModel {
  power_law,  ///< B ~ β/ω^p beyond the last frequency (default)
  none,       ///< B = 0 beyond the last frequency (truncation; its size is still estimated)
};

struct KernelOptions {
  double time_step = 0.05;        ///< s: spacing of the K samples (the convolution step), > 0
  double memory = 0.0;            ///< s: length of K; ≤ 0: from the decay criterion above
  double decay_tolerance = 1e-3;  ///< ε of the memory criterion, in (0, 1)
  TailModel tail = TailModel::power_law;
  int tail_fit_points = 4;        ///< last tabulated values the tail exponent is fitted to, ≥ 2
  /// Spike (irregular-frequency) warning: B_ii(ω_k) departs from the line through its two
  /// neighbours by more than spike_threshold × max_ω |B_ii|. A smooth B departs by
  /// |B''|Δω²/2, a few 1e-3 of max B where the step resolves the peaks (measured 4 % for a
  /// peak of ζ = 0.3 sampled 16 times per half-power width, the analytic case at Δω = 0.05);
  /// the hemisphere's irregular frequency without a lid departs by 58 %.
  double spike_threshold = 0.05;
  /// Throws std::invalid_argument naming the option when out of range.
  void validate() const;
};

/// K(t) sampled at t_k = k·dt, k = 0 … N (memory = N·dt), and what was assumed on the way.
struct RetardationKernels {
  double time_step = 0.0;          ///< s
  double memory = 0.0;             ///< s, = (samples − 1)·time_step
  std::vector<Eigen::MatrixXd> K;  ///< K(t_k), n × n each (B × rad/s: N/m, N/rad, N·m/m, N·m/rad)
  /// The tabulated band the kernels came from (copied: the fits and checks compare with it).
  std::vector<double> band_omega;
  std::vector<Eigen::MatrixXd> band_damping;
  Eigen::MatrixXd tail_exponent;   ///< p_ij of the power-law tail (NaN with TailModel::none)
  Eigen::MatrixXi tail_fitted;     ///< 1 where p_ij was fitted, 0 where p = 3 was assumed
  /// (2/π)∫_Ω^∞ |B_ij| dω of the tail: its share of K_ij(0) (N/m ...); with
  /// TailModel::none the error made by dropping it.
  Eigen::MatrixXd tail_weight;
  /// Bound of the error of K_ij(t) from the tail beyond Ω_end (power_law) — any t.
  Eigen::MatrixXd tail_truncation_bound;
  double resolved_time = 0.0;      ///< s: π/Δω_max, beyond which the tabulation is too coarse
  bool memory_from_decay = false;  ///< true: memory chosen by the decay criterion
  std::vector<std::string> warnings;

  int n_dofs() const { return K.empty() ? 0 : static_cast<int>(K.front().rows()); }
  int n_samples() const { return static_cast<int>(K.size()); }
};

/// K(t) = (2/π)∫₀^∞ B(ω) cos ωt dω from the tabulated B (see the file header).
/// Throws std::invalid_argument for bad data or options.
RetardationKernels compute_kernels(const RadiationData& data, const KernelOptions& options = {});

/// K(t) at arbitrary times t ≥ 0 (s) by the same quadrature (for checks and plots).
std::vector<Eigen::MatrixXd> kernel_at(const RadiationData& data, const std::vector<double>& times,
                                       const KernelOptions& options = {});

/// ∫₀^T K(t) cos ωt dt with K linear between its samples: B(ω) back from the kernels.
std::vector<Eigen::MatrixXd> cosine_transform(const RetardationKernels& kernels, const std::vector<double>& omega);
/// ∫₀^T K(t) sin ωt dt with K linear between its samples: ω (A∞ − A(ω)).
std::vector<Eigen::MatrixXd> sine_transform(const RetardationKernels& kernels, const std::vector<double>& omega);

/// A∞ by Ogilvie's relation over the band, and the A∞ the Cummins equation should use.
struct InfiniteFrequencyAddedMass {
  Eigen::MatrixXd value;                 ///< A∞ to use: the BEM's A(∞) when given, else ogilvie_mean
  bool from_bem = false;                 ///< true: value is the BEM's A(∞)
  std::vector<Eigen::MatrixXd> ogilvie;  ///< A(ω_k) + (1/ω_k)∫K sin ω_k t dt at every band ω_k
  Eigen::MatrixXd ogilvie_mean;          ///< mean over the band
  Eigen::MatrixXd ogilvie_spread;        ///< max_k |ogilvie_k − mean| per entry
  /// max over entries of spread_ij / sqrt(|mean_ii mean_jj|) (entries whose DOF scale is 0 skipped)
  double relative_spread = 0.0;
  Eigen::MatrixXd difference;            ///< ogilvie_mean − A(∞) (BEM) when given, else empty
  double relative_difference = 0.0;      ///< max_ij |difference_ij| / sqrt(|A∞_ii A∞_jj|)
  /// A(0) + ∫₀^T t K(t) dt, the ω → 0 limit of Ogilvie's relation, when A(0) was given
  std::optional<Eigen::MatrixXd> from_zero_frequency;
  std::vector<std::string> warnings;
};

/// Ogilvie's relation at every band frequency with the given kernels (memory T: the sine
/// transform is truncated there). Throws std::invalid_argument when the kernels' size and
/// the data's differ.
InfiniteFrequencyAddedMass infinite_frequency_added_mass(const RadiationData& data,
                                                         const RetardationKernels& kernels);
/// The same with kernels computed for it over the longest time the tabulation resolves,
/// T = π/Δω_max (options' step and tail; its memory is ignored): at low ω the sine transform
/// is ∫ t K dt, which needs the slow algebraic decay of K (t⁻⁴ in deep water) that a
/// convolution window chosen for the force may cut (hemisphere heave: spread over the band
/// 3.3 % with the 5 s window, 0.5 % with 31 s; theory_timedomain.md §4).
InfiniteFrequencyAddedMass infinite_frequency_added_mass(const RadiationData& data, const KernelOptions& options = {});

/// DOF scale of entry (i, j) for relative measures: sqrt(|m_ii m_jj|).
double dof_scale(const Eigen::MatrixXd& m, int i, int j);

}  // namespace abreast::timedomain
