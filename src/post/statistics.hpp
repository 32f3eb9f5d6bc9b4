// Statistics and short-term extremes of a sampled record x(t) (equally spaced samples):
//   mean  x̄ = (1/n) Σ x_i;  std σ = √((1/n) Σ (x_i − x̄)²) (the population form);
//   min, max of the samples;
//   zero-up-crossings N: the i with x_i − x̄ < 0 ≤ x_{i+1} − x̄ (crossings of the mean,
//   upwards), rate ν0 = N / T with T = t_last − t_first;
//   most probable maximum (Rayleigh: narrow-band Gaussian, N maxima in the duration, the
//   mode of the largest of N Rayleigh maxima for large N; e.g. DNV-RP-C205 (2019) §3.5.11,
//   Ochi 1998 §8): MPM = x̄ + σ √(2 ln N) (NaN when N < 1).
// The MPM is also the level a Gaussian record of N up-crossings up-crosses once on average
// (Rice: E[up-crossings of x̄ + u] = N exp(−u²/2σ²)). Measured (tests/post/test_statistics.cpp,
// 200 random-phase records of 1000 s, flat spectrum on [0.8, 1.2] rad/s): σ 0.3158 vs 0.3162,
// ν0 0.16040 vs 0.16021 Hz, up-crossings of the MPM 0.90 ± 0.08 per record vs 1.
//
// Sampling error (the scatter of x̄ and σ over realisations of the same length — over seeds —
// estimated from the one record; sampling_error() below):
//   Var(x̄) = (1/n²) Σ_{i,l} γ_{i−l} = (1/n) Σ_{|k|<n} (1 − |k|/n) γ_k   (γ_k: autocovariance at lag k),
//   → 2π f(0) / n for n → ∞ (f the spectral density; Brockwell & Davis 1991, Time Series: Theory
//   and Methods, 2nd ed., Thm 7.1.1). Estimator: the discrete spectral average at zero frequency
//   of the K lowest nonzero Fourier frequencies ω_j = 2πj/n (Brockwell & Davis §10.4),
//     n Var(x̄) ≈ Ī_K = (1/K) Σ_{j=1..K} I(ω_j),   I(ω) = (1/n) |Σ_{i=0}^{n−1} (x_i − x̄) e^{−iωi}|²,
//   SE(x̄) = √(Ī_K / n). Removing x̄ does not change I(ω_j) for j ≥ 1, and exactly
//   E[I(ω_j)] = Σ_{|k|<n} (1 − |k|/n) γ_k cos(ω_j k): the same Fejér-weighted sum as n Var(x̄),
//   shifted by ω_j. For a Gaussian record the I(ω_j) are nearly independent exponentials
//   (Brockwell & Davis Thm 10.3.2): Ī_K ≈ n Var(x̄) χ²_{2K}/(2K), a relative scatter 1/√K of the
//   variance (K = 8: 35 %, about 18 % of the standard error). The approach is that of
//   Heidelberger & Welch (1981), "A spectral method for confidence interval generation and run
//   length control in simulations", Comm. ACM 24(4) 233–245 (they fit the log-periodogram at
//   the lowest frequencies; here a plain average, as the records are short).
//   Why not batch means or a Bartlett lag window: wave responses are narrow-band about the
//   peak frequency ω_p with f(0) ≈ 0, so their mean's scatter is the edge effect of the
//   record's ends, O(1/n²), not O(1/n). The periodogram at ω_j ≪ ω_p sees the same edge
//   effect (a component at ω contributes sin²(nω/2)/(n sin²((ω ∓ ω_j)/2)) against
//   sin²(nω/2)/(n sin²(ω/2)) to n Var(x̄): equal to a relative 3 (ω_j/ω)² after the ±ω
//   terms are summed), whereas b batch means overestimate it by about the factor b and a
//   Bartlett window of M lags by about n/M.
//   Assumed: the spectrum flat over [0, ω_K] = [0, 2πK/T] (8 cycles per record for K = 8);
//   where it is not (a slow-drift resonance inside that band, a transient at the start of the
//   window), the estimate is biased (docs/post_processing.md).
//   Standard deviation: σ̂² is the mean of y_i = (x_i − x̄)², so the same estimator of y gives
//   Var(σ̂²) ≈ Ī_K[y]/n, and SE(σ̂) = SE(σ̂²)/(2σ̂) (delta method). This assumes no Gaussianity
//   (only a stationary x with finite fourth moments, so that y has a summable autocovariance).
//   For a Gaussian x, Isserlis' theorem (E[x_t² x_s²] = R(0)² + 2R(t − s)²) gives
//   Cov(y_t, y_s) = 2R(t − s)², so Var(σ̂²) = (1/T²) ∫∫ 2R(t − s)² ≈ (2/T) ∫_{−∞}^{∞} R(τ)² dτ
//   = (2π/T) ∫_0^∞ S(ω)² dω (S one-sided, Parseval) for T much longer than the correlation
//   time, and Var(σ̂) ≈ Var(σ̂²)/(4σ²); the unit tests check the estimator against this.
//   Measured (tests/post/test_sampling_error.cpp): see there and docs/post_processing.md.
// Depends on: nothing (std only).
#pragma once

#include <span>

namespace abreast::post {

struct SeriesStatistics {
  double mean = 0.0, std = 0.0, min = 0.0, max = 0.0;
  long up_crossings = 0;       ///< N
  double duration = 0.0;       ///< T, s
  double up_crossing_rate = 0.0;  ///< ν0 = N / T, Hz (NaN when T = 0)
  double mpm = 0.0;            ///< x̄ + σ √(2 ln N)
  double mean_standard_error = 0.0;  ///< SE(x̄), sampling_error() (NaN for a record too short)
  double std_standard_error = 0.0;   ///< SE(σ), sampling_error()
};

/// The estimator's number of Fourier frequencies K (see above).
inline constexpr int kSamplingErrorFrequencies = 8;

struct SamplingError {
  double mean = 0.0;  ///< SE(x̄) = √(Ī_K[x] / n)
  double std = 0.0;   ///< SE(σ̂) = √(Ī_K[(x − x̄)²] / n) / (2σ̂); 0 for a constant record
};

/// The sampling error of the mean and the standard deviation of equally spaced samples x
/// (no NaN), from the K lowest nonzero Fourier frequencies (see above). NaN for n < 4K.
SamplingError sampling_error(std::span<const double> x, int frequencies = kSamplingErrorFrequencies);

/// Ī_K = (1/K) Σ_{j=1..K} I(ω_j) of x about `mean` (the estimate of n Var(x̄), see above).
double low_frequency_periodogram(std::span<const double> x, double mean, int frequencies = kSamplingErrorFrequencies);

/// The statistics of samples x at times t (same size ≥ 1; t increasing). NaN samples are
/// skipped (a line's tension before its first step); the sampling error is that of the
/// samples left (taken as equally spaced).
SeriesStatistics statistics(std::span<const double> t, std::span<const double> x);

/// The Rayleigh most probable maximum x̄ + σ √(2 ln N); NaN for N < 1.
double most_probable_maximum(double mean, double std, long n);

}  // namespace abreast::post
