// T–N fatigue (post/fatigue.hpp): Miner's sum of rainflow cycles against the closed forms —
// a constant-range history (exact to round-off) and a narrow-band Gaussian record against
// the Rayleigh damage ν0 T (2√2 σ/RBS)^M Γ(1 + M/2)/K within a derived sampling tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

#include "narrow_band.hpp"
#include "post/fatigue.hpp"
#include "post/statistics.hpp"

namespace {

using abreast::post::fatigue_damage;
using abreast::post::TnCurve;

// T(t) = T0 + (ΔT/2) cos(2π t/P) from a peak to a peak over n periods: its reversals are
// 2n + 1 alternating peaks and valleys, which ASTM §5.4.4 counts as 2n half cycles of range ΔT
// (each new reversal closes Y = ΔT at the starting point): D = n (ΔT/RBS)^M / K exactly.
TEST(Fatigue, ConstantRangeHistoryGivesTheClosedFormToRoundOff) {
  const double T0 = 2.0e6, dT = 6.0e5, rbs = 1.2e7, P = 10.0;
  const int n = 500, per = 40;
  std::vector<double> x;
  for (int i = 0; i <= n * per; ++i) x.push_back(T0 + 0.5 * dT * std::cos(2.0 * std::numbers::pi * i / per));
  const double duration = n * P;
  for (const char* name : {"chain_studless", "chain_stud"}) {
    TnCurve c;
    ASSERT_TRUE(TnCurve::preset(name, c));
    const auto d = fatigue_damage(x, duration, rbs, c);
    const double expected = n * std::pow(dT / rbs, c.M) / c.K(0.0);
    EXPECT_NEAR(d.damage, expected, 1e-12 * expected) << name;
    EXPECT_NEAR(d.damage_per_hour, expected * 3600.0 / duration, 1e-12 * expected) << name;
    EXPECT_DOUBLE_EQ(d.cycles, n);
  }
  // A wire rope: K = 10^(3.20 − 2.79 L_m) at the samples' mean (API RP 2SK six/multi-strand).
  TnCurve w;
  ASSERT_TRUE(TnCurve::preset("wire_six_strand", w));
  const double lm = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size()) / rbs;
  const auto d = fatigue_damage(x, duration, rbs, w);
  EXPECT_NEAR(d.K, std::pow(10.0, 3.20 - 2.79 * lm), 1e-12 * d.K);
  const double expected = n * std::pow(dT / rbs, 4.09) / d.K;
  EXPECT_NEAR(d.damage, expected, 1e-12 * expected);
  // A user curve.
  const auto u = fatigue_damage(x, duration, rbs, TnCurve::user(3.0, 1000.0));
  EXPECT_NEAR(u.damage, n * std::pow(dT / rbs, 3.0) / 1000.0, 1e-12 * u.damage);
}

TEST(Fatigue, PresetsAreTheApiRp2skValues) {
  TnCurve c;
  ASSERT_TRUE(TnCurve::preset("chain_studless", c));
  EXPECT_DOUBLE_EQ(c.M, 3.36);
  EXPECT_NEAR(c.K(0.3), 316.0, 1e-12);
  ASSERT_TRUE(TnCurve::preset("chain_stud", c));
  EXPECT_NEAR(c.K(0.3), 1000.0, 1e-12);
  ASSERT_TRUE(TnCurve::preset("wire_spiral", c));
  EXPECT_DOUBLE_EQ(c.M, 5.05);
  EXPECT_NEAR(c.K(0.2), std::pow(10.0, 3.25 - 3.43 * 0.2), 1e-12);
  EXPECT_FALSE(TnCurve::preset("polyester", c));
}

// Narrow-band Gaussian tension T0 + s η(t), η the random-phase synthesis of a flat spectrum on
// [0.95, 1.05] rad/s (50 components), against the Rayleigh closed form. Tolerance, derived:
//  - sampling: the ensemble of R = 100 independent records (seeds 1 … 100) of 4000 s gives the
//    standard error SE of the mean damage from its own spread; the test allows 4 SE;
//  - bandwidth: the rainflow damage of a Gaussian process never exceeds the narrow-band
//    (Rayleigh) damage (Rychlik 1993, J. Appl. Prob. 30: rainflow ranges are dominated by
//    the Rayleigh ones in expectation of R^M, M ≥ 1), and Wirsching & Light (1980, J. Struct.
//    Div. ASCE 106) bound the reduction: λ = a + (1 − a)(1 − ε)^b, a = 0.926 − 0.033 M,
//    b = 1.587 M − 2.323, ε = √(1 − m2²/(m0 m4)); here ε = 0.058, λ = 0.968.
//  - sampling of the peaks at 63 points per period: range error ≤ 1 − cos(π/63) = 1.2e-3,
//    i.e. ≤ 0.5 % of damage (M = 3.36), inside the band below.
// So: λ − 4 SE ≤ D̄ / D_Rayleigh ≤ 1 + 4 SE (relative).
TEST(Fatigue, NarrowBandRainflowDamageMatchesRayleighWithinSamplingError) {
  const abreast::test::NarrowBand band{0.95, 1.05, 0.5};
  const double T0 = 3.0e6, scale = 1.0e6, rbs = 1.5e7, duration = 4000.0, dt = 0.1;
  TnCurve c;
  ASSERT_TRUE(TnCurve::preset("chain_studless", c));
  const double sigma = scale * band.sigma(), nu0 = band.nu0();
  const double rayleigh = abreast::post::rayleigh_damage(sigma, nu0, duration, rbs, c.M, c.K(0.0));
  const int R = 100;
  std::vector<double> d;
  std::vector<double> t;
  for (int r = 1; r <= R; ++r) {
    std::vector<double> x = band.record(50, static_cast<std::uint64_t>(r), dt, duration, t);
    for (double& v : x) v = T0 + scale * v;
    d.push_back(fatigue_damage(x, duration, rbs, c).damage / rayleigh);
  }
  const double mean = std::accumulate(d.begin(), d.end(), 0.0) / R;
  double ss = 0.0;
  for (const double v : d) ss += (v - mean) * (v - mean);
  const double se = std::sqrt(ss / (R - 1) / R);
  const double m0 = band.moment(0), m2 = band.moment(2), m4 = band.moment(4);
  const double eps = std::sqrt(1.0 - m2 * m2 / (m0 * m4));
  const double a = 0.926 - 0.033 * c.M, b = 1.587 * c.M - 2.323;
  const double lambda = a + (1.0 - a) * std::pow(1.0 - eps, b);
  RecordProperty("damage_ratio", std::to_string(mean));
  RecordProperty("standard_error", std::to_string(se));
  EXPECT_LT(se, 0.03) << "the ensemble is large enough for a sharp test";
  EXPECT_GE(mean, lambda - 4.0 * se) << "rainflow / Rayleigh = " << mean << " ± " << se << ", λ = " << lambda;
  EXPECT_LE(mean, 1.0 + 4.0 * se) << "rainflow / Rayleigh = " << mean << " ± " << se;
}

}  // namespace
