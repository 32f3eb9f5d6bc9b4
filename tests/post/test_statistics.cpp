// Statistics and the Rayleigh most probable maximum (post/statistics.hpp) on synthetic
// Gaussian records (the random-phase synthesis of src/waves) against their theoretical
// distribution: mean 0, σ² = m0, ν0 = √(m2/m0)/2π (Rice), and the MPM as the level that a
// Gaussian record of N = ν0 T zero-up-crossings up-crosses once on average (Rice's formula:
// E[up-crossings of u] = ν0 T exp(−u²/2σ²) = 1 at u = σ √(2 ln N)).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "narrow_band.hpp"
#include "post/statistics.hpp"

namespace {

using abreast::post::statistics;

TEST(Statistics, SmallRecordByHand) {
  const std::vector<double> t = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  // Mean 1, deviations 0, 2, 0, −2, 0, 2, 0, −2, 0: σ² = 16/9.
  const std::vector<double> x = {1, 3, 1, -1, 1, 3, 1, -1, 1};
  const auto s = statistics(t, x);
  EXPECT_DOUBLE_EQ(s.mean, 1.0);
  EXPECT_DOUBLE_EQ(s.std, 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.min, -1.0);
  EXPECT_DOUBLE_EQ(s.max, 3.0);
  EXPECT_EQ(s.up_crossings, 2);  // −2 → 0 twice (x_i − x̄ < 0 ≤ x_{i+1} − x̄)
  EXPECT_DOUBLE_EQ(s.up_crossing_rate, 2.0 / 8.0);
  EXPECT_DOUBLE_EQ(s.mpm, 1.0 + 4.0 / 3.0 * std::sqrt(2.0 * std::log(2.0)));
  // NaN samples are skipped (a line's tension before the first step).
  std::vector<double> xn = x;
  xn.insert(xn.begin(), std::nan(""));
  std::vector<double> tn = {-1, 0, 1, 2, 3, 4, 5, 6, 7, 8};
  const auto sn = statistics(tn, xn);
  EXPECT_DOUBLE_EQ(sn.mean, 1.0);
  EXPECT_DOUBLE_EQ(sn.duration, 8.0);
  EXPECT_TRUE(std::isnan(abreast::post::most_probable_maximum(0.0, 1.0, 0)));
}

// R = 200 records of 1000 s (seeds 1 … 200) of a flat spectrum on [0.8, 1.2] rad/s, 60
// components. For each statistic the test allows 4 standard errors of the ensemble mean,
// the standard error taken from the ensemble's own spread.
TEST(Statistics, GaussianRecordsMatchTheoryAndTheMpmIsUpCrossedOnceOnAverage) {
  const abreast::test::NarrowBand band{0.8, 1.2, 0.25};
  const double duration = 1000.0, dt = 0.1;
  const int R = 200;
  const double sigma = band.sigma(), nu0 = band.nu0();
  const double N = nu0 * duration;
  const double u = sigma * std::sqrt(2.0 * std::log(N));  // the MPM above the mean 0
  std::vector<double> means, stds, rates, crossings_of_mpm, mpm_identity;
  std::vector<double> t;
  for (int r = 1; r <= R; ++r) {
    const std::vector<double> x = band.record(60, static_cast<std::uint64_t>(1000 + r), dt, duration, t);
    const auto s = statistics(t, x);
    means.push_back(s.mean);
    stds.push_back(s.std);
    rates.push_back(s.up_crossing_rate);
    EXPECT_DOUBLE_EQ(s.mpm, s.mean + s.std * std::sqrt(2.0 * std::log(static_cast<double>(s.up_crossings))));
    int c = 0;
    for (std::size_t i = 0; i + 1 < x.size(); ++i) c += x[i] < u && x[i + 1] >= u;
    crossings_of_mpm.push_back(c);
  }
  const auto check = [&](const std::vector<double>& v, double expected, const char* what) {
    const double m = std::accumulate(v.begin(), v.end(), 0.0) / R;
    double ss = 0.0;
    for (const double e : v) ss += (e - m) * (e - m);
    const double se = std::sqrt(ss / (R - 1) / R);
    EXPECT_NEAR(m, expected, 4.0 * se) << what << ": ensemble mean " << m << ", SE " << se;
    RecordProperty(what, std::to_string(m) + " vs " + std::to_string(expected) + " (SE " + std::to_string(se) + ")");
  };
  check(means, 0.0, "mean");
  check(stds, sigma, "std");
  check(rates, nu0, "up_crossing_rate");
  check(crossings_of_mpm, 1.0, "up-crossings of the MPM");
}

}  // namespace
