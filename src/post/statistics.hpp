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
};

/// The statistics of samples x at times t (same size ≥ 1; t increasing). NaN samples are
/// skipped (a line's tension before its first step).
SeriesStatistics statistics(std::span<const double> t, std::span<const double> x);

/// The Rayleigh most probable maximum x̄ + σ √(2 ln N); NaN for N < 1.
double most_probable_maximum(double mean, double std, long n);

}  // namespace abreast::post
