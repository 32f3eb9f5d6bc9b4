// Fatigue damage of a tension history with a T–N curve (API RP 2SK, 3rd ed., 2005, §7
// "Fatigue analysis", the T–N approach): a component survives N cycles of tension range
// ratio R = ΔT / RBS (RBS the reference breaking strength, here the line's or hawser's MBL),
//   N R^M = K,
// and the damage of a history is Miner's sum over its rainflow cycles (ASTM E1049-85 §5.4.4,
// post/rainflow.hpp; half cycles count half):
//   D = Σ_i n_i / N(R_i) = Σ_i n_i R_i^M / K.
// Wire ropes have a mean-load-dependent intercept, K = 10^(a − b L_m), L_m = mean tension /
// RBS (the record's mean over the analysed window); chain and user curves have b = 0.
// Presets (TnCurve::preset):
//   chain_studless   M = 3.36, K = 316
//   chain_stud       M = 3.36, K = 1000
//   wire_six_strand  M = 4.09, K = 10^(3.20 − 2.79 L_m)   (six/multi-strand rope)
//   wire_spiral      M = 5.05, K = 10^(3.25 − 3.43 L_m)   (spiral strand rope)
// Sources checked (docs/post_processing.md "Sources"): the K values and both rope curves
// agree in every public transcription found; the chain slope does not — M = 3.36 for stud
// and studless chain (a library citing API RP 2SK 3rd ed. 2005) against M = 3.0 for both
// (others, and the ABS guide's Table); none gave 3.36 for one grade and 3.0 for the other.
// The presets use 3.36 for both grades; `fatigue: {tn_curve: {M, K}}` sets any curve.
// Rayleigh closed form (narrow-band Gaussian tension of standard deviation σ, zero-up-
// crossing rate ν0, duration T; ranges 2 × Rayleigh amplitudes):
//   D = ν0 T (2√2 σ / RBS)^M Γ(1 + M/2) / K.
// Measured (tests/post/test_fatigue.cpp): a constant-range history gives n (ΔT/RBS)^M/K within
// 1e-12; 100 narrow-band records ([0.95, 1.05] rad/s, 4000 s) give rainflow / Rayleigh =
// 0.995 ± 0.012 (bounded by 1 from above, Rychlik 1993; Wirsching–Light λ = 0.968 below).
// Depends on: post/rainflow, Boost.Math (tgamma).
#pragma once

#include <cmath>
#include <span>
#include <string>

namespace abreast::post {

struct TnCurve {
  std::string name = "user";  ///< a preset's name or "user"
  double M = 3.36;            ///< slope
  double log10_K = std::log10(316.0);  ///< a: log10 K at L_m = 0
  double mean_slope = 0.0;    ///< b: log10 K = a − b L_m (0: K does not depend on the mean)

  /// K at mean load ratio L_m.
  double K(double mean_ratio) const;
  /// The named preset (chain_studless, chain_stud, wire_six_strand, wire_spiral); false if unknown.
  static bool preset(const std::string& name, TnCurve& out);
  /// The preset names, comma separated (for messages).
  static std::string preset_names();
  /// A user curve N R^M = K (M > 0, K > 0).
  static TnCurve user(double M, double K);
};

struct FatigueResult {
  double damage = 0.0;      ///< Miner's sum over the history
  double duration = 0.0;    ///< s, time spanned by the history
  double damage_per_hour = 0.0;
  double cycles = 0.0;      ///< counted cycles (half cycles count ½)
  double mean_ratio = 0.0;  ///< L_m = mean / RBS
  double K = 0.0;           ///< the K used (at L_m)
};

/// Miner's sum of the tension history `tension` (N), spanning `duration` s, for breaking
/// strength `rbs` (N) and curve `curve`. The mean for L_m is the samples' mean.
FatigueResult fatigue_damage(std::span<const double> tension, double duration, double rbs, const TnCurve& curve);

/// The Rayleigh (narrow-band Gaussian) damage for standard deviation σ, up-crossing rate ν0
/// (Hz) and duration T (s): ν0 T (2√2 σ/RBS)^M Γ(1 + M/2) / K.
double rayleigh_damage(double sigma, double nu0, double duration, double rbs, double M, double K);

}  // namespace abreast::post
