// Statistics and short-term extremes of a sampled record x(t) (equally spaced samples):
//   mean  x̄ = (1/n) Σ x_i;  std σ = √((1/n) Σ (x_i − x̄)²) (the population form);
//   min, max of the samples;
//   zero-up-crossings N: the i with x_i − x̄ < 0 ≤ x_{i+1} − x̄ (crossings of the mean,
//   upwards), rate ν0 = N / T with T = t_last − t_first;
//   most probable maximum (Rayleigh: narrow-band Gaussian, N maxima in the duration, the
//   mode of the largest of N Rayleigh maxima for large N; e.g. DNV-RP-C205 (2019) §3.5.11,
//   Ochi 1998 §8): MPM = x̄ + σ √(2 ln N) (NaN when N < 1).
// Measured (tests/post/test_statistics.cpp): on 400 narrow-band random-phase records
// (waves::WaveComponents) the fraction of records whose maximum stays below their MPM is
// within sampling error of the theoretical F(MPM) = (1 − 1/N)^N.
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
