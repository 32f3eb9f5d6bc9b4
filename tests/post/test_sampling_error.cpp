// The sampling error of a record's mean and standard deviation (post/statistics.hpp,
// sampling_error: the spectral average of the K = 8 lowest nonzero Fourier frequencies) on two
// Gaussian processes of known spectrum, against the exact variances and against the scatter
// over many realisations:
//  - AR(1) x_i = φ x_{i−1} + e_i (φ = 0.9, e_i ~ N(0, 1), x_0 from the stationary law; a
//    broad-band record, f(0) > 0): γ_k = σ² φ^|k|, σ² = 1/(1 − φ²); exactly
//    n Var(x̄) = Σ_{|k|<n} (1 − |k|/n) γ_k (→ 1/(1 − φ)² = 100), and the estimator's exact
//    expectation E[Ī_K] = (1/K) Σ_j Σ_{|k|<n} (1 − |k|/n) γ_k cos(ω_j k) (post/statistics.hpp);
//    for the standard deviation the Gaussian asymptotic n Var(σ̂²) = 2 Σ_k γ_k²
//    = 2σ⁴ (1 + φ²)/(1 − φ²), Var(σ̂) = Var(σ̂²)/(4σ²).
//  - a narrow-band Gaussian record: a flat one-sided spectrum S0 on [0.8, 1.2] rad/s as 400
//    components at the bin centres with complex Gaussian coefficients (Rayleigh amplitudes,
//    uniform phases: Gaussian, unlike the deterministic amplitudes of waves::WaveComponents),
//    sampled every 1 s over n = 1000 s (the record's period 2π/Δω = 6283 s is longer). Here
//    f(0) = 0: the mean's scatter is the edge effect (O(1/T²), not O(1/T)), exactly
//    Var(x̄) = Σ_m S0 Δω |Σ_i e^{−iω_m t_i}|²/n², and E[I(ω_j)] = Σ_m S0 Δω (|A_m|² + |B_m|²)/(2n)
//    with A, B the sums at ω_m dt ± ω_j. For the standard deviation (Gaussian, continuous
//    record, T ≫ correlation time) Var(σ̂) = (2π/T) ∫ S² dω / (4σ²) = π S0 / (2T) (less the
//    finite record's (2/(πBT)) (ln(BT) + γ_Euler) = 1.0 %, asserted to 0.5 %); the
//    estimator sees S_y at ω_j, and S_y (the spectrum of x²) falls off as 1 − ω/B across the
//    band width B = 0.4 rad/s, so its expectation is low by the mean ω_j / B
//    = (K + 1) π / (T B) = 7.1 % in variance — the bias of the flat-spectrum assumption, stated
//    in post/statistics.hpp; asserted here to 1 % (absolute).
// Tolerances: an ensemble average of R realisations is compared with its expected value to 4
// standard errors of that average (the standard error from the ensemble's own spread; a
// sample variance of R Gaussian values has relative standard error √(2/(R − 1))); the
// AR(1)'s asymptotic forms are allowed 1 % more (their finite-n corrections are
// O(τ_corr/n) ≈ 0.1 %).
// Measured (scatter over realisations / rms of the predicted standard errors): AR(1) mean
// 1.023, std 0.994; narrow band mean 0.998, std 1.057 (the estimator's expectation 6.4 % low
// in variance, 3.2 % in the standard error: the flat-spectrum bias stated above).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "post/statistics.hpp"

namespace {

using abreast::post::kSamplingErrorFrequencies;
using abreast::post::sampling_error;
using abreast::post::statistics;
constexpr double kPi = std::numbers::pi;

// Platform-fixed normal deviates: Box–Muller on std::mt19937_64's top 53 bits.
struct Normal {
  std::mt19937_64 g;
  explicit Normal(std::uint64_t seed) : g(seed) {}
  double uniform() { return static_cast<double>(g() >> 11) * 0x1.0p-53; }
  double operator()() { return std::sqrt(-2.0 * std::log(1.0 - uniform())) * std::cos(2.0 * kPi * uniform()); }
};

struct Ensemble {
  std::vector<double> v;
  double mean() const {
    double s = 0.0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  }
  double variance() const {  // about the ensemble mean, R − 1
    const double m = mean();
    double s = 0.0;
    for (double x : v) s += (x - m) * (x - m);
    return s / static_cast<double>(v.size() - 1);
  }
  double standard_error() const { return std::sqrt(variance() / static_cast<double>(v.size())); }
};

// Σ_{|k|<n} (1 − |k|/n) c_k cos(ω k) for an even sequence c_k (c[0 … n−1]).
double fejer_sum(const std::vector<double>& c, double omega) {
  const double n = static_cast<double>(c.size());
  double s = c[0];
  for (std::size_t k = 1; k < c.size(); ++k) s += 2.0 * (1.0 - static_cast<double>(k) / n) * c[k] * std::cos(omega * static_cast<double>(k));
  return s;
}

// The estimator's exact expectation (1/K) Σ_j of fejer_sum at ω_j = 2πj/n.
double expected_spectral_average(const std::vector<double>& c) {
  const int K = kSamplingErrorFrequencies;
  double s = 0.0;
  for (int j = 1; j <= K; ++j) s += fejer_sum(c, 2.0 * kPi * j / static_cast<double>(c.size()));
  return s / K;
}

TEST(SamplingError, Ar1MeanAndStdMatchTheExactVariancesAndTheScatterOverRealisations) {
  const double phi = 0.9, sigma2 = 1.0 / (1.0 - phi * phi);
  const std::size_t n = 4096;
  const int R = 2000;
  Ensemble means, stds, var_mean, var_std;  // var_*: the per-record predicted variances SE²
  std::vector<double> x(n), t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i);
  for (int r = 0; r < R; ++r) {
    Normal z(static_cast<std::uint64_t>(7000 + r));
    x[0] = std::sqrt(sigma2) * z();
    for (std::size_t i = 1; i < n; ++i) x[i] = phi * x[i - 1] + z();
    const auto s = statistics(t, x);
    const auto e = sampling_error(x);
    EXPECT_EQ(s.mean_standard_error, e.mean);
    EXPECT_EQ(s.std_standard_error, e.std);
    means.v.push_back(s.mean);
    stds.v.push_back(s.std);
    var_mean.v.push_back(e.mean * e.mean);
    var_std.v.push_back(e.std * e.std);
  }
  std::vector<double> gamma(n), gamma2(n);
  for (std::size_t k = 0; k < n; ++k) {
    gamma[k] = sigma2 * std::pow(phi, static_cast<double>(k));
    gamma2[k] = 2.0 * gamma[k] * gamma[k];
  }
  const double nn = static_cast<double>(n);
  const double var_mean_exact = fejer_sum(gamma, 0.0) / nn;
  const double var_mean_expected = expected_spectral_average(gamma) / nn;
  // The estimator's bias for this spectrum (S(ω)/S(0) = 1 − φω²/(1 − φ)² + …): < 1 %.
  EXPECT_NEAR(var_mean_expected / var_mean_exact, 1.0, 0.01);
  EXPECT_NEAR(var_mean.mean(), var_mean_expected, 4.0 * var_mean.standard_error());
  EXPECT_NEAR(means.variance(), var_mean_exact, 4.0 * std::sqrt(2.0 / (R - 1)) * var_mean_exact);
  // Standard deviation: the Gaussian asymptotic Var(σ̂) = 2Σγ_k² / (4σ² n).
  const double var_std_gauss = 2.0 * sigma2 * sigma2 * (1.0 + phi * phi) / (1.0 - phi * phi) / (4.0 * sigma2 * nn);
  const double var_std_expected = expected_spectral_average(gamma2) / (4.0 * sigma2 * nn);
  EXPECT_NEAR(var_std_expected / var_std_gauss, 1.0, 0.01);
  EXPECT_NEAR(var_std.mean(), var_std_gauss, 4.0 * var_std.standard_error() + 0.01 * var_std_gauss);
  EXPECT_NEAR(stds.variance(), var_std_gauss, (4.0 * std::sqrt(2.0 / (R - 1)) + 0.01) * var_std_gauss);
  const double ratio_mean = std::sqrt(means.variance() / var_mean.mean());
  const double ratio_std = std::sqrt(stds.variance() / var_std.mean());
  RecordProperty("mean: scatter / rms predicted SE", std::to_string(ratio_mean));
  RecordProperty("std: scatter / rms predicted SE", std::to_string(ratio_std));
  std::printf("AR(1): SE(mean) exact %.5g, rms predicted %.5g, scatter %.5g; SE(std) Gaussian %.5g, rms predicted %.5g, "
              "scatter %.5g\n",
              std::sqrt(var_mean_exact), std::sqrt(var_mean.mean()), std::sqrt(means.variance()), std::sqrt(var_std_gauss),
              std::sqrt(var_std.mean()), std::sqrt(stds.variance()));
}

TEST(SamplingError, NarrowBandGaussianMeanIsTheEdgeEffectAndStdMatchesTheGaussianForm) {
  const double lo = 0.8, hi = 1.2, s0 = 0.25, dt = 1.0;
  const int M = 400;
  const std::size_t n = 1000;
  const double T = static_cast<double>(n) * dt, B = hi - lo, dw = B / M;
  const int R = 400;
  std::vector<double> omega(M);
  for (int m = 0; m < M; ++m) omega[static_cast<std::size_t>(m)] = lo + (m + 0.5) * dw;
  Ensemble means, stds, var_mean, var_std;
  std::vector<double> x(n), t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i) * dt;
  std::vector<std::complex<double>> c(M), z(M), rot(M);
  for (int m = 0; m < M; ++m) rot[static_cast<std::size_t>(m)] = std::polar(1.0, -omega[static_cast<std::size_t>(m)] * dt);
  for (int r = 0; r < R; ++r) {
    Normal g(static_cast<std::uint64_t>(9000 + r));
    for (auto& cm : c) cm = std::sqrt(s0 * dw) * std::complex<double>(g(), g());  // E|c|² = 2 S0 Δω
    std::fill(z.begin(), z.end(), std::complex<double>(1.0, 0.0));
    for (std::size_t i = 0; i < n; ++i) {
      double v = 0.0;
      for (std::size_t m = 0; m < c.size(); ++m) {
        v += (c[m] * z[m]).real();
        z[m] *= rot[m];
      }
      x[i] = v;
    }
    const auto s = statistics(t, x);
    means.v.push_back(s.mean);
    stds.v.push_back(s.std);
    var_mean.v.push_back(s.mean_standard_error * s.mean_standard_error);
    var_std.v.push_back(s.std_standard_error * s.std_standard_error);
  }
  const double nn = static_cast<double>(n);
  // |Σ_{i<n} e^{−iθi}|² = sin²(nθ/2) / sin²(θ/2).
  const auto d2 = [&](double theta) {
    const double s = std::sin(0.5 * theta);
    return std::abs(s) < 1e-300 ? nn * nn : std::pow(std::sin(0.5 * nn * theta), 2) / (s * s);
  };
  double var_mean_exact = 0.0, expected = 0.0;
  const int K = kSamplingErrorFrequencies;
  for (double w : omega) {
    var_mean_exact += s0 * dw * d2(w * dt) / (nn * nn);
    for (int j = 1; j <= K; ++j) {
      const double wj = 2.0 * kPi * j / nn;
      expected += s0 * dw * (d2(w * dt + wj) + d2(w * dt - wj)) / (2.0 * nn) / K;
    }
  }
  const double var_mean_expected = expected / nn;
  // The edge effect: O(1/T²): with sin²(nθ/2) averaged to 1/2 over the band,
  // (S0/(2n²)) ∫ dω / sin²(ω dt/2) = S0 (cot(lo dt/2) − cot(hi dt/2)) / (n² dt)
  // (→ 2 S0 (1/lo − 1/hi)/T² for dt → 0); the average holds to a few 1/(n B dt).
  const double edge = s0 * (1.0 / std::tan(0.5 * lo * dt) - 1.0 / std::tan(0.5 * hi * dt)) / (nn * nn * dt);
  EXPECT_NEAR(var_mean_exact / edge, 1.0, 0.05);
  // The periodogram at ω_j sees the same edge effect to a relative 3 (ω_K / lo)² = 1.2 %.
  EXPECT_NEAR(var_mean_expected / var_mean_exact, 1.0, 3.0 * std::pow(2.0 * kPi * K / T / lo, 2));
  EXPECT_NEAR(var_mean.mean(), var_mean_expected, 4.0 * var_mean.standard_error());
  EXPECT_NEAR(means.variance(), var_mean_exact, 4.0 * std::sqrt(2.0 / (R - 1)) * var_mean_exact);
  // Standard deviation: Gaussian π S0 / (2T); the estimator's expectation from the exact
  // autocovariance of y = x² (2γ_k², γ_k = Σ S0 Δω cos(ω_m k dt)), low by (K + 1)π/(T B).
  std::vector<double> gamma2(n);
  for (std::size_t k = 0; k < n; ++k) {
    double g = 0.0;
    for (double w : omega) g += s0 * dw * std::cos(w * static_cast<double>(k) * dt);
    gamma2[k] = 2.0 * g * g;
  }
  const double sigma2 = s0 * B;
  const double var_std_gauss = kPi * s0 / (2.0 * T);
  const double var_std_exact = fejer_sum(gamma2, 0.0) / (4.0 * sigma2 * nn);
  const double var_std_expected = expected_spectral_average(gamma2) / (4.0 * sigma2 * nn);
  // The record's finite length: the Fejér weight 1 − |τ|/T on R(τ)² = 2 S0² sin²(Bτ/2)/τ²
  // (cos² averaged) takes (2/(πBT)) (ln(BT) + γ_Euler) off the Gaussian form (1.0 % here).
  const double finite_T = 2.0 / (kPi * B * T) * (std::log(B * T) + 0.5772156649);
  EXPECT_NEAR(var_std_exact / var_std_gauss, 1.0 - finite_T, 0.005);
  const double bias = (K + 1) * kPi / (T * B);
  EXPECT_NEAR(var_std_expected / var_std_exact, 1.0 - bias, 0.01);
  EXPECT_NEAR(var_std.mean(), var_std_expected, 4.0 * var_std.standard_error());
  EXPECT_NEAR(stds.variance(), var_std_exact, 4.0 * std::sqrt(2.0 / (R - 1)) * var_std_exact);
  RecordProperty("mean: scatter / rms predicted SE", std::to_string(std::sqrt(means.variance() / var_mean.mean())));
  RecordProperty("std: scatter / rms predicted SE", std::to_string(std::sqrt(stds.variance() / var_std.mean())));
  std::printf("narrow band: SE(mean) exact %.5g (edge form %.5g), expected estimate %.5g, rms predicted %.5g, scatter %.5g\n",
              std::sqrt(var_mean_exact), std::sqrt(edge), std::sqrt(var_mean_expected), std::sqrt(var_mean.mean()),
              std::sqrt(means.variance()));
  std::printf("narrow band: SE(std) Gaussian %.5g, exact %.5g, expected estimate %.5g (bias form %.4f, exact %.4f), rms "
              "predicted %.5g, scatter %.5g\n",
              std::sqrt(var_std_gauss), std::sqrt(var_std_exact), std::sqrt(var_std_expected), 1.0 - bias,
              var_std_expected / var_std_exact, std::sqrt(var_std.mean()), std::sqrt(stds.variance()));
}

TEST(SamplingError, ShortAndConstantRecords) {
  const std::vector<double> short_record(4 * kSamplingErrorFrequencies - 1, 1.0);
  EXPECT_TRUE(std::isnan(sampling_error(short_record).mean));
  EXPECT_TRUE(std::isnan(sampling_error(short_record).std));
  const std::vector<double> constant(100, 3.0);
  EXPECT_EQ(sampling_error(constant).mean, 0.0);
  EXPECT_EQ(sampling_error(constant).std, 0.0);
  // A pure cosine of whole periods at a Fourier frequency above ω_K: no power at ω_1 … ω_K.
  std::vector<double> c(512);
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = std::cos(2.0 * kPi * 40.0 * static_cast<double>(i) / 512.0);
  EXPECT_LT(sampling_error(c).mean, 1e-14);
}

}  // namespace
