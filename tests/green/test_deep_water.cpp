// Unit tests of the deep-water Green function (src/green/deep_water.hpp) and its special
// functions: Struve by quadrature vs power series, Hankel asymptotics vs Boost, gradients vs
// central differences, the free-surface condition, reciprocity and the ν → 0, ∞ limits.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include <boost/math/special_functions/bessel.hpp>
#include <gtest/gtest.h>

#include "green/deep_water.hpp"
#include "green/special_functions.hpp"
#include "green/wave_reference.hpp"

namespace abreast::green {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

const DeepWaterGreen& green() {
  static const DeepWaterGreen g;
  return g;
}

// H₀ = (2/π) Σ (−1)^k x^{2k+1}/((2k+1)!!)², H₁ = (2/π) Σ (−1)^k x^{2k+2}/((2k+1)!!² (2k+3))
// (A&S 12.1.3), summed in long double for x ≤ 8.
double struve_series(int order, double x) {
  long double term = order == 0 ? x : (long double)x * x / 3.0L, sum = term;
  for (int k = 1; k < 80; ++k) {
    const long double d = 2.0L * k + 1.0L;
    term *= -(long double)x * x / (d * d);
    if (order == 1) term *= (d) / (d + 2.0L);
    sum += term;
  }
  return static_cast<double>(2.0L / std::numbers::pi_v<long double> * sum);
}

TEST(SpecialFunctions, StruveQuadratureMatchesSeries) {
  for (double x : {1e-6, 0.01, 0.3, 1.0, 2.5, 5.0, 8.0}) {
    EXPECT_NEAR(struve_h0(x), struve_series(0, x), 1e-13) << x;
    EXPECT_NEAR(struve_h1(x), struve_series(1, x), 1e-13) << x;
  }
  // Large x: against the adaptive reference of the tests and the known value H₀(10).
  EXPECT_NEAR(struve_h0(10.0), 0.11874368368750424, 1e-13);
  for (double x : {30.0, 100.0, 300.0}) {
    EXPECT_NEAR(struve_h0(x), reference::struve_h0_adaptive(x), 1e-13) << x;
    EXPECT_NEAR(struve_h1(x), reference::struve_h1_adaptive(x), 1e-13) << x;
  }
}

TEST(SpecialFunctions, HankelAsymptoticsMatchBoost) {
  for (double x : {50.0, 100.0, 137.5, 400.0}) {
    const BesselJY b = bessel_jy_asymptotic(x);
    EXPECT_NEAR(b.j0, boost::math::cyl_bessel_j(0, x), 1e-15) << x;
    EXPECT_NEAR(b.j1, boost::math::cyl_bessel_j(1, x), 1e-15) << x;
    EXPECT_NEAR(b.y0, boost::math::cyl_neumann(0, x), 1e-15) << x;
    EXPECT_NEAR(b.y1, boost::math::cyl_neumann(1, x), 1e-15) << x;
  }
}

TEST(DeepWaterGreen, DimensionlessDerivativesMatchCentralDifferences) {
  // Central differences of the tabulated L: h = 1e-4 (relative), truncation ~h² L''' and the
  // interpolation error (~1e-7) divided by h: tolerance 2e-3 relative to max(|·|, 1).
  const auto& g = green();
  for (double r : {0.05, 0.7, 3.0, 12.0, 60.0, 150.0}) {
    for (double Z : {-0.02, -0.5, -2.0, -9.0, -60.0}) {
      const double h = 1e-4 * std::max(r, 1.0), hz = 1e-4 * std::max(-Z, 1.0);
      const WaveTerms w = g.wave_terms(r, Z);
      const double fd_r = (g.wave_terms(r + h, Z).L - g.wave_terms(r - h, Z).L) / (2 * h);
      const double fd_z = (g.wave_terms(r, Z + hz).L - g.wave_terms(r, Z - hz).L) / (2 * hz);
      EXPECT_NEAR(w.dL_dr, fd_r, 2e-3 * std::max(1.0, std::abs(fd_r))) << r << " " << Z;
      EXPECT_NEAR(w.dL_dZ, fd_z, 2e-3 * std::max(1.0, std::abs(fd_z))) << r << " " << Z;
    }
  }
}

TEST(DeepWaterGreen, GradientMatchesCentralDifferences) {
  // Dimensional: ∇_x of the wave part vs central differences of its value, h = 1e-5 m.
  const auto& g = green();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-6.0, 6.0), depth(-4.0, -0.05);
  for (int k = 0; k < 40; ++k) {
    const Vector3d x(xy(rng), xy(rng), depth(rng)), xi(xy(rng), xy(rng), depth(rng));
    const double nu = 0.05 + 0.1 * k;
    const GreenValue v = g.evaluate(x, xi, nu);
    const double scale = nu / (4 * kPi) * nu;  // the gradient's natural size
    for (int c = 0; c < 3; ++c) {
      const Vector3d h = 1e-5 * Vector3d::Unit(c);
      const auto fd = (g.evaluate(x + h, xi, nu).value - g.evaluate(x - h, xi, nu).value) / 2e-5;
      EXPECT_NEAR(std::abs(v.gradient[c] - fd), 0.0, 1e-3 * scale * std::max(1.0, std::abs(fd) / scale))
          << "k = " << k << ", component " << c;
    }
  }
}

TEST(DeepWaterGreen, FreeSurfaceCondition) {
  // ∂G/∂z = ν G on z = 0 for the total G (source below the surface), to 1e-6 relative to
  // max(|νG|, ν²/4π) with the analytic gradient; and to 1e-4 with a one-sided difference of
  // the value, which checks the table itself (the ~1e-7 interpolation error, differentiated
  // over the local grid spacing, bounds how well the interpolant's slope can agree).
  const auto& g = green();
  for (double nu : {0.1, 1.0, 4.0}) {
    for (const Vector3d& xi : {Vector3d(0.3, -0.2, -0.4), Vector3d(2.0, 1.0, -1.5), Vector3d(-7.0, 3.0, -0.05)}) {
      for (const Vector3d& x : {Vector3d(0.0, 0.0, 0.0), Vector3d(1.5, -2.0, 0.0), Vector3d(10.0, 4.0, 0.0)}) {
        const GreenValue v = total_green(g, x, xi, nu);
        const double scale = std::max(std::abs(nu * v.value), nu * nu / (4 * kPi));
        EXPECT_LT(std::abs(v.gradient.z() - nu * v.value), 1e-6 * scale);
        // Second-order one-sided difference from below: (3f(0) − 4f(−h) + f(−2h)) / 2h.
        const double h = 1e-4 / nu;
        const auto f0 = v.value, f1 = total_green(g, x - h * Vector3d::UnitZ(), xi, nu).value,
                   f2 = total_green(g, x - 2 * h * Vector3d::UnitZ(), xi, nu).value;
        const auto dz = (3.0 * f0 - 4.0 * f1 + f2) / (2 * h);
        EXPECT_LT(std::abs(dz - nu * v.value), 1e-4 * scale);
      }
    }
  }
}

TEST(DeepWaterGreen, Reciprocity) {
  const auto& g = green();
  const Vector3d x(1.0, 2.0, -0.3), xi(-0.5, 0.7, -1.2);
  for (double nu : {0.0, 0.3, 2.0, std::numeric_limits<double>::infinity()}) {
    const GreenValue a = total_green(g, x, xi, nu), b = total_green(g, xi, x, nu);
    EXPECT_EQ(a.value, b.value);
  }
}

TEST(DeepWaterGreen, LimitsOfNu) {
  const auto& g = green();
  const Vector3d x(1.0, 2.0, -0.3), xi(-0.5, 0.7, -1.2);
  const double r = (x - xi).norm(), r1 = Vector3d(x.x() - xi.x(), x.y() - xi.y(), x.z() + xi.z()).norm();
  // ν = 0: rigid lid, G = −(1/r + 1/r₁)/4π; ν = ∞: φ = 0 on z = 0, G = −(1/r − 1/r₁)/4π.
  EXPECT_NEAR(total_green(g, x, xi, 0.0).value.real(), -(1 / r + 1 / r1) / (4 * kPi), 1e-15);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NEAR(total_green(g, x, xi, inf).value.real(), -(1 / r - 1 / r1) / (4 * kPi), 1e-15);
  // The finite-ν values approach both limits.
  const auto lo = total_green(g, x, xi, 1e-6).value, hi = total_green(g, x, xi, 1e4).value;
  EXPECT_NEAR(std::abs(lo - total_green(g, x, xi, 0.0).value), 0.0, 1e-4);
  // The leading correction at large ν is 2|z + ζ|/(4π ν r₁³) ≈ 1.5e-6 here.
  EXPECT_NEAR(std::abs(hi - total_green(g, x, xi, inf).value), 0.0, 3e-6);
  // Gradient at ν = ∞ against differences.
  const auto gi = g.evaluate(x, xi, inf);
  const Vector3d h = 1e-6 * Vector3d::UnitZ();
  const double fd = (g.evaluate(x + h, xi, inf).value.real() - g.evaluate(x - h, xi, inf).value.real()) / 2e-6;
  EXPECT_NEAR(gi.gradient.z().real(), fd, 1e-7);
}

TEST(DeepWaterGreen, HorizontalGradientVanishesOnTheAxis) {
  const auto v = green().evaluate(Vector3d(1.0, 1.0, -0.2), Vector3d(1.0, 1.0, -0.7), 1.3);
  EXPECT_EQ(v.gradient.x(), 0.0);
  EXPECT_EQ(v.gradient.y(), 0.0);
  EXPECT_TRUE(std::isfinite(v.value.real()));
}

// The batched kernel (AVX2/FMA lanes where the CPU has them, the scalar kernel otherwise)
// gives the one-by-one evaluate_wave() to round-off: the same formulas and tables, only FMA
// contractions differ (a few ulp of the table entries). Pairs span the table (νR up to 60,
// ν(z+ζ) down to −30), beyond it (νR ≥ 100: the asymptotic branch), R = 0 and z + ζ = 0;
// n = 203 leaves a partial group of 4. Tolerance 1e-12 of the entry's own size.
TEST(DeepWaterGreen, BatchEqualsOneByOne) {
  const auto& g = green();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr int n = 203;
  const double nu = 1.7;
  std::vector<double> dx(n), dy(n), zs(n);
  for (int k = 0; k < n; ++k) {
    const double r = (k % 7 == 0 ? 70.0 : 35.0) * u(rng) / nu, t = 2 * std::numbers::pi * u(rng);
    dx[std::size_t(k)] = r * std::cos(t);
    dy[std::size_t(k)] = r * std::sin(t);
    zs[std::size_t(k)] = -30.0 * u(rng) * u(rng) / nu;
  }
  dx[5] = dy[5] = 0.0;  // on the axis
  zs[9] = 0.0;          // both points on z = 0 (log-singular only at R = 0)
  std::vector<WaveGradient> batch(n);
  g.evaluate_wave_batch(n, dx.data(), dy.data(), zs.data(), nu, batch.data());
  // The struct-of-arrays form: the same numbers.
  std::vector<double> soa(6 * std::size_t(n));
  const WaveBatch arrays{&soa[0], &soa[std::size_t(n)], &soa[2 * std::size_t(n)], &soa[3 * std::size_t(n)],
                         &soa[4 * std::size_t(n)], &soa[5 * std::size_t(n)]};
  g.evaluate_wave_batch(n, dx.data(), dy.data(), zs.data(), nu, arrays);
  double worst = 0.0;
  for (int k = 0; k < n; ++k) {
    const auto i = std::size_t(k);
    const WaveGradient one = g.evaluate_wave(dx[i], dy[i], zs[i], nu);
    const double scale = std::abs(one.value) + std::abs(one.h) + std::abs(one.gz);
    EXPECT_LE(std::abs(batch[i].value - one.value), 1e-12 * scale) << k;
    EXPECT_LE(std::abs(batch[i].h - one.h), 1e-12 * scale) << k;
    EXPECT_LE(std::abs(batch[i].gz - one.gz), 1e-12 * scale) << k;
    worst = std::max({worst, std::abs(batch[i].value - one.value) / scale, std::abs(batch[i].h - one.h) / scale,
                      std::abs(batch[i].gz - one.gz) / scale});
    const WaveGradient b = arrays.get(k);
    EXPECT_EQ(b.value, batch[i].value) << k;
    EXPECT_EQ(b.h, batch[i].h) << k;
    EXPECT_EQ(b.gz, batch[i].gz) << k;
  }
  std::printf("batch vs one by one: %.1e of the entry's size\n", worst);
}

}  // namespace
}  // namespace abreast::green
