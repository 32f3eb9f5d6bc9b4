// The wave sums of the excitation and slow-drift elements (hydro_forces.hpp: e^{iω_i t} by
// rotation from the previous step, PhasorCache) against the direct sums they replace:
// Re Σ_i H_i e^{−iω_i t} = Σ_i (Re H_i cos ω_i t + Im H_i sin ω_i t) with std::cos/std::sin, and
// hydro::newman_slow_drift per DOF, over 3 h at dt = 0.05 s with the time accumulated as the
// engine does (t += h), 200 components over 0.05-2 rad/s (issue 11's benchmark sea).
// Tolerance kRoundOff = 1e-11 of Σ_i |H_i| (of (Σ_i a_i √|D_i|)² for the drift): the direct
// sum's own rounding of the argument ω t is ε/2 · ω t ≤ 1.2e-12 rad at ω = 2 rad/s, t = 3 h
// (ε = 2.2e-16), once in the reference and once at the cache's re-syncs; the rotations add
// ≈ 2ε each, ≤ 256 between re-syncs (1.2e-13). Measured: 2.1e-13 (excitation), 7.6e-14 (drift).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "hydro/drift.hpp"
#include "timedomain/floating.hpp"
#include "timedomain/hydro_forces.hpp"

namespace td = abreast::timedomain;

namespace {

constexpr double kDt = 0.05;
constexpr long kSteps = 216000;  // 3 h
constexpr double kRoundOff = 1e-11;
constexpr int kComponents = 200, kDofs = 12;

std::vector<double> omegas() {
  std::vector<double> w;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const double dw = (2.0 - 0.05) / kComponents;
  for (int i = 0; i < kComponents; ++i) w.push_back(0.05 + (i + u(rng)) * dw);  // random in bin
  return w;
}

Eigen::MatrixXcd transfer() {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXcd H(kComponents, kDofs);
  for (int i = 0; i < kComponents; ++i)
    for (int j = 0; j < kDofs; ++j) H(i, j) = std::complex<double>(n(rng), n(rng)) * std::pow(10.0, j % 6);  // N … N·m scales
  return H;
}

// The sum as the element computed it before the phasor cache.
Eigen::VectorXd direct_excitation(const std::vector<double>& w, const Eigen::MatrixXcd& H, double t, double ramp) {
  Eigen::VectorXd F = Eigen::VectorXd::Zero(kDofs);
  for (int i = 0; i < kComponents; ++i) {
    const double a = w[static_cast<std::size_t>(i)] * t, c = std::cos(a), s = std::sin(a);
    for (int j = 0; j < kDofs; ++j) F[j] += H(i, j).real() * c + H(i, j).imag() * s;
  }
  return F * td::ramp_factor(t, ramp);
}

TEST(WavePhasors, ExcitationEqualsTheDirectSumOverThreeHours) {
  const std::vector<double> w = omegas();
  const Eigen::MatrixXcd H = transfer();
  const double ramp = 20.0;
  const td::WaveExcitationForce e("wave_excitation", {0, 1}, w, H, ramp);
  Eigen::VectorXd scale = H.cwiseAbs().colwise().sum().transpose();  // Σ_i |H_ij| per DOF
  Eigen::VectorXd F(kDofs), again(kDofs);
  double t = 0.0, worst = 0.0;
  for (long k = 0; k <= kSteps; ++k, t += kDt) {
    e.force(t, F);
    e.force(t, again);  // the record's call at the same state: the same value
    ASSERT_TRUE((F.array() == again.array()).all()) << "t = " << t;
    if (k % 7 && k < kSteps) continue;  // the reference on every 7th step (and the last)
    const Eigen::VectorXd ref = direct_excitation(w, H, t, ramp);
    worst = std::max(worst, ((F - ref).cwiseAbs().array() / scale.array()).maxCoeff());
  }
  EXPECT_LE(worst, kRoundOff);
  RecordProperty("max_relative_difference", std::to_string(worst));
  std::printf("excitation: max |F - F_direct| / sum|H| = %.3g over 3 h\n", worst);
}

TEST(WavePhasors, DriftEqualsNewmanSlowDriftOverThreeHours) {
  const std::vector<double> w = omegas();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::vector<abreast::hydro::WaveComponent>> per_body(2);
  for (int b = 0; b < 2; ++b)
    for (int i = 0; i < kComponents; ++i)
      per_body[static_cast<std::size_t>(b)].push_back({w[static_cast<std::size_t>(i)], 0.05 * u(rng), 2 * M_PI * u(rng)});
  Eigen::MatrixXd D(kComponents, kDofs);  // drift per unit amplitude², both signs and some zeros
  for (int i = 0; i < kComponents; ++i)
    for (int j = 0; j < kDofs; ++j) D(i, j) = (i % 17 == 3) ? 0.0 : (u(rng) - 0.3) * std::pow(10.0, j % 6);
  const double ramp = 20.0;
  const td::WaveDriftForce e("wave_drift", {0, 1}, per_body, D, ramp);
  Eigen::VectorXd scale(kDofs);
  std::vector<std::vector<double>> column(kDofs);
  for (int j = 0; j < kDofs; ++j) {
    double s = 0;
    for (int i = 0; i < kComponents; ++i) s += per_body[static_cast<std::size_t>(j / 6)][static_cast<std::size_t>(i)].amplitude * std::sqrt(std::abs(D(i, j)));
    scale[j] = s * s;
    column[static_cast<std::size_t>(j)].assign(D.col(j).data(), D.col(j).data() + kComponents);
  }
  Eigen::VectorXd F(kDofs);
  double t = 0.0, worst = 0.0;
  for (long k = 0; k <= kSteps; ++k, t += kDt) {
    e.force(t, F);
    if (k % 23 && k < kSteps) continue;  // the reference on every 23rd step (and the last)
    const double r = td::ramp_factor(t, ramp);
    for (int j = 0; j < kDofs; ++j) {
      const double ref = r * r * abreast::hydro::newman_slow_drift(per_body[static_cast<std::size_t>(j / 6)],
                                                                   column[static_cast<std::size_t>(j)], t);
      worst = std::max(worst, std::abs(F[j] - ref) / scale[j]);
    }
  }
  EXPECT_LE(worst, kRoundOff);
  std::printf("drift: max |F - F_newman| / (sum a sqrt|D|)^2 = %.3g over 3 h\n", worst);
}

// A copy taken mid-run (a snapshot of the run) continues bit for bit like the original; a
// jump back in time gives the direct sum (an exact re-sync) within round-off.
TEST(WavePhasors, CopyContinuesBitForBitAndJumpsResync) {
  const std::vector<double> w = omegas();
  const Eigen::MatrixXcd H = transfer();
  td::WaveExcitationForce a("wave_excitation", {0, 1}, w, H, 0.0);
  Eigen::VectorXd Fa(kDofs), Fb(kDofs);
  double t = 0.0;
  for (int k = 0; k < 1000; ++k, t += kDt) a.force(t, Fa);
  const td::WaveExcitationForce b = a;
  for (int k = 0; k < 1000; ++k, t += kDt) {
    a.force(t, Fa);
    b.force(t, Fb);
    ASSERT_TRUE((Fa.array() == Fb.array()).all()) << "step " << k;
  }
  const Eigen::VectorXd scale = H.cwiseAbs().colwise().sum().transpose();
  for (double tj : {12.345, 3.0, 3.05, 3.1, 7000.0}) {
    a.force(tj, Fa);
    const Eigen::VectorXd ref = direct_excitation(w, H, tj, 0.0);
    EXPECT_LE(((Fa - ref).cwiseAbs().array() / scale.array()).maxCoeff(), kRoundOff) << "t = " << tj;
  }
}

}  // namespace
