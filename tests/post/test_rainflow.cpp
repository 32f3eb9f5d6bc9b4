// Rainflow counting (post/rainflow.hpp) against ASTM E1049-85 (Reapproved 2017) §5.4.4 and its
// Fig. 6 example, and the reversal reduction of §3.1.5–3.1.6.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "post/rainflow.hpp"

namespace {

using abreast::post::rainflow;
using abreast::post::reversals;

// ASTM E1049-85 (2017) §5.4.4, Fig. 6: the history A … I = −2, 1, −3, 5, −1, 3, −4, 4, −2 counts
// (the standard's table of its rainflow example) range 10: 0, 9: 0.5, 8: 1.0, 7: 0, 6: 0.5,
// 5: 0, 4: 1.5, 3: 0.5, 2: 0, 1: 0 cycles. Every value is an integer or a half: exact.
TEST(Rainflow, Astm_E1049_Figure6_PublishedCounts) {
  const std::vector<double> x = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
  std::map<double, double> count;
  for (const auto& c : rainflow(x)) count[c.range] += c.count;
  const std::map<double, double> published = {{3, 0.5}, {4, 1.5}, {6, 0.5}, {8, 1.0}, {9, 0.5}};
  EXPECT_EQ(count, published);
  // The events as the standard's worked steps name them: A-B ½ (mean −0.5), B-C ½, E-F 1 (mean
  // 1), C-D ½, then the residue D-G, G-H, H-I ½ each.
  const auto c = rainflow(x);
  ASSERT_EQ(c.size(), 7u);
  EXPECT_EQ(c[0].range, 3.0);
  EXPECT_EQ(c[0].mean, -0.5);
  EXPECT_EQ(c[0].count, 0.5);
  EXPECT_EQ(c[2].range, 4.0);
  EXPECT_EQ(c[2].mean, 1.0);
  EXPECT_EQ(c[2].count, 1.0);
  EXPECT_EQ(c[6].range, 6.0);
  EXPECT_EQ(c[6].count, 0.5);
}

TEST(Rainflow, ReversalsDropPlateausAndPointsOnAMonotonicRun) {
  EXPECT_EQ(reversals(std::vector<double>{0, 1, 1, 2, 1, 1, 0}), (std::vector<double>{0, 2, 0}));
  EXPECT_EQ(reversals(std::vector<double>{3, 3, 3}), (std::vector<double>{3}));
  EXPECT_EQ(reversals(std::vector<double>{0, 1, 2, 3}), (std::vector<double>{0, 3}));
  // The Fig. 6 history sampled densely (linear between its reversals) reduces to itself.
  const std::vector<double> astm = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
  std::vector<double> dense;
  for (std::size_t i = 0; i + 1 < astm.size(); ++i)
    for (int k = 0; k < 7; ++k) dense.push_back(astm[i] + (astm[i + 1] - astm[i]) * k / 7.0);
  dense.push_back(astm.back());
  EXPECT_EQ(reversals(dense), astm);
}

// A monotonic ramp closes nothing: one half cycle of its range (step 6).
TEST(Rainflow, RampIsOneHalfCycle) {
  const auto c = rainflow(std::vector<double>{0, 1, 2, 3});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].range, 3.0);
  EXPECT_EQ(c[0].count, 0.5);
}

// A small cycle inside a large one is counted whole and the large excursion survives: the
// history 0, 10, 4, 6, 0 gives the cycle 4-6 (range 2, one) and the halves 0-10, 10-0.
TEST(Rainflow, InnerCycleClosesAndTheOuterRangeIsKept) {
  std::map<double, double> count;
  for (const auto& c : rainflow(std::vector<double>{0, 10, 4, 6, 0})) count[c.range] += c.count;
  EXPECT_EQ(count, (std::map<double, double>{{2, 1.0}, {10, 1.0}}));
}

}  // namespace
