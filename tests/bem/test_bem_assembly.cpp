// Unit tests of the pair-symmetric influence-matrix fill (src/bem/assembly.hpp): it must give
// the matrices of the per-entry kernel bem::influence() (the generic assembly), entry by
// entry, for both formulations, with hull and lid panels (polar wave rule between close lid
// panels, lid collocation rows) and panels of different sizes (the Rankine tiers depend on
// the source panel's radius). The two differ only in the order of floating-point operations
// (one wave evaluation shared by (i, j) and (j, i), the one-point Rankine distances shared),
// so the criterion is round-off: 1e-12 of the largest entry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "bem/assembly.hpp"
#include "bem/influence.hpp"
#include "bem/panels.hpp"
#include "bem/solver.hpp"
#include "mesh/generators.hpp"

namespace abreast::bem {
namespace {

constexpr double kRoundOff = 1e-12;

Body make_body(std::string name, mesh::Mesh m, Eigen::Vector3d ref) {
  Body b;
  b.name = std::move(name);
  b.mesh = std::move(m);
  b.reference_point = ref;
  return b;
}

// A hemisphere (with its waterplane lid) and a smaller-panelled box beside it.
struct Case {
  PanelSet all;
  int n_hull = 0;
};
Case two_bodies_with_lids() {
  const std::vector<Body> bodies{
      make_body("hemisphere", mesh::make_sphere(1.0, Eigen::Vector3d::Zero(), 0.25), Eigen::Vector3d::Zero()),
      make_body("box", mesh::make_box(1.2, 0.6, 0.4, 0.12).translated(Eigen::Vector3d(0.3, 1.8, 0)),
                Eigen::Vector3d(0.3, 1.8, 0))};
  SolverOptions opt;  // irregular-frequency lids on (the default)
  Case c;
  const PanelSet hull = make_panel_set(bodies);
  const LidSet lids = make_lid_set(bodies, opt);
  c.all = combine(hull, lids);
  c.n_hull = hull.size();
  return c;
}

// Max |pair − per-entry| / max |per-entry| over S and K/D.
double compare(const Case& c, const GreenSetup& g, bool direct) {
  const int n = c.all.size();
  const int nc = direct ? c.n_hull : n;
  CMatrix<double> s_pair, dn_pair;
  fill_pair_symmetric<double>(c.all, g, direct, c.n_hull, n, nc, s_pair, dn_pair);
  EXPECT_EQ(s_pair.rows(), n);
  EXPECT_EQ(s_pair.cols(), nc);
  double max_diff = 0.0, max_entry = 0.0;
  int n_polar = 0;
  for (int j = 0; j < nc; ++j) {
    const green::FlatPanel& src = c.all.panels[std::size_t(j)];
    for (int i = 0; i < n; ++i) {
      const green::FlatPanel& field = c.all.panels[std::size_t(i)];
      const bool polar = i >= c.n_hull && j >= c.n_hull &&
                         (field.centroid - src.centroid).norm() < kPolarWaveRatio * src.radius;
      n_polar += polar ? 1 : 0;
      std::complex<double> s, d;
      influence(field.centroid, field.normal, src, c.all.images[std::size_t(j)], g, direct, s, d, polar);
      max_entry = std::max({max_entry, std::abs(s), std::abs(d)});
      max_diff = std::max({max_diff, std::abs(s - s_pair(i, j)), std::abs(d - dn_pair(i, j))});
    }
  }
  // Source formulation: lid columns exist and the polar rule is exercised off the self terms
  // too; direct: the lid panels are extra rows only.
  if (direct) {
    EXPECT_EQ(n_polar, 0);
  } else {
    EXPECT_GT(n_polar, n - c.n_hull);
  }
  return max_diff / max_entry;
}

TEST(PairSymmetricAssembly, EqualsPerEntryKernelBothFormulationsWithLids) {
  const Case c = two_bodies_with_lids();
  ASSERT_GT(c.all.size(), c.n_hull);
  const green::DeepWaterGreen wave;
  for (double omega : {0.8, 3.0, 7.0}) {
    GreenSetup g;
    g.nu = omega * omega / 9.81;
    g.wave = &wave;
    ASSERT_TRUE(pair_symmetric_applies(g));
    for (bool direct : {false, true}) {
      const double rel = compare(c, g, direct);
      std::printf("pair-symmetric vs per-entry, %d panels (%d lid), omega %.1f, %s: %.1e\n", c.all.size(),
                  c.all.size() - c.n_hull, omega, direct ? "direct" : "source", rel);
      EXPECT_LE(rel, kRoundOff) << "omega " << omega << " direct " << direct;
    }
  }
}

// ColumnInfluence (the symmetric assembly's batches): every column j of the same two-body
// case, the field points in batches of up to kMaxBatch rows in a scrambled order (the field
// panels of a symmetric block are the orbit representatives, not consecutive indices), both
// formulations, against influence() entry by entry; the lid rows and columns exercise the
// polar rule. Criterion: round-off, as for the pair fill.
TEST(ColumnInfluence, EqualsPerEntryKernelBothFormulationsWithLids) {
  const Case c = two_bodies_with_lids();
  const int n = c.all.size();
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[std::size_t(i)] = (i * 37) % n;  // 37 and n coprime: a permutation
  ASSERT_NE(n % 37, 0);
  const green::DeepWaterGreen wave;
  for (double omega : {0.8, 3.0, 7.0}) {
    GreenSetup g;
    g.nu = omega * omega / 9.81;
    g.wave = &wave;
    for (bool direct : {false, true}) {
      const ColumnInfluence column(c.all, g, direct, c.n_hull);
      double max_diff = 0.0, max_entry = 0.0;
      std::complex<double> s_col[ColumnInfluence::kMaxBatch], d_col[ColumnInfluence::kMaxBatch];
      for (int j = 0; j < n; ++j) {
        const green::FlatPanel& src = c.all.panels[std::size_t(j)];
        for (int m0 = 0; m0 < n; m0 += 27) {  // batches of 27: groups of 4 and a remainder
          const int nb = std::min(27, n - m0);
          column(order.data() + m0, nb, j, s_col, d_col);
          for (int m = 0; m < nb; ++m) {
            const int i = order[std::size_t(m0 + m)];
            const green::FlatPanel& field = c.all.panels[std::size_t(i)];
            const bool polar = i >= c.n_hull && j >= c.n_hull &&
                               (field.centroid - src.centroid).norm() < kPolarWaveRatio * src.radius;
            std::complex<double> s, d;
            influence(field.centroid, field.normal, src, c.all.images[std::size_t(j)], g, direct, s, d, polar);
            max_entry = std::max({max_entry, std::abs(s), std::abs(d)});
            max_diff = std::max({max_diff, std::abs(s - s_col[m]), std::abs(d - d_col[m])});
          }
        }
      }
      const double rel = max_diff / max_entry;
      std::printf("column batches vs per-entry, omega %.1f, %s: %.1e\n", omega, direct ? "direct" : "source", rel);
      EXPECT_LE(rel, kRoundOff) << "omega " << omega << " direct " << direct;
    }
  }
}

TEST(PairSymmetricAssembly, NotUsedWithoutADeepWaterWavePart) {
  const green::DeepWaterGreen wave;
  GreenSetup zero;  // ω = 0: 1/r + 1/r₁ only
  EXPECT_FALSE(pair_symmetric_applies(zero));
  GreenSetup inf;
  inf.image_sign = -1.0;  // ω = ∞
  EXPECT_FALSE(pair_symmetric_applies(inf));
  GreenSetup finite;
  finite.nu = 1.0;
  finite.wave = &wave;
  EXPECT_TRUE(pair_symmetric_applies(finite));
}

// The Rankine tiers of influence.hpp: the few-point rule at the inner edge of its tier
// (kExactRatio radii) against the exact integral, worst of 200 directions, value and gradient
// relative to the exact ones, for the panel shapes meshes produce (square, skew quad, 3:1
// rectangle, triangle). Bound: the error the one-point rule already has at the inner edge of
// its own tier (kOnePointRatio radii), which is measured alongside: the few-point tier must
// not be the weakest link. Measured at 4.3 radii: 4.4e-4 … 1.05e-3; one-point at 7 radii
// 6.4e-3 … 1.7e-2.
TEST(RankineTiers, FewPointTierIsMoreAccurateThanTheOnePointTierBeyondIt) {
  const Eigen::Vector3d sq[4] = {{-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0.5, 0.5, 0}, {-0.5, 0.5, 0}};
  const Eigen::Vector3d sk[4] = {{0, 0, 0}, {1.3, 0.1, 0.05}, {1.1, 0.9, -0.02}, {-0.1, 0.7, 0.0}};
  const Eigen::Vector3d re[4] = {{-1.5, -0.5, 0}, {1.5, -0.5, 0}, {1.5, 0.5, 0}, {-1.5, 0.5, 0}};
  const Eigen::Vector3d tr[3] = {{0, 0, 0}, {1, 0, 0}, {0.2, 0.9, 0}};
  const green::FlatPanel panels[4] = {green::make_flat_panel(sq, 4), green::make_flat_panel(sk, 4),
                                      green::make_flat_panel(re, 4), green::make_flat_panel(tr, 3)};
  for (const green::FlatPanel& p : panels) {
    double few = 0.0, one = 0.0;
    for (int k = 0; k < 200; ++k) {
      const double th = M_PI * (k % 20) / 19.0, ph = 0.7 * k;
      const Eigen::Vector3d dir(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      const auto err = [](const green::RankineIntegral& a, const green::RankineIntegral& e) {
        return std::max(std::abs(a.value - e.value) / e.value, (a.gradient - e.gradient).norm() / e.gradient.norm());
      };
      const Eigen::Vector3d x_few = p.centroid + (kExactRatio * (1 + 1e-9)) * p.radius * dir;
      const Eigen::Vector3d x_one = p.centroid + (kOnePointRatio * (1 + 1e-9)) * p.radius * dir;
      // What rankine_tiered gives just outside each boundary, against the exact integral.
      few = std::max(few, err(rankine_tiered(x_few, p), green::rankine_panel_exact(x_few, p)));
      one = std::max(one, err(rankine_tiered(x_one, p), green::rankine_panel_exact(x_one, p)));
    }
    std::printf("%d vertices: few-point %.2e at %.1f radii, one-point %.2e at %.1f radii\n", p.n_vertices, few,
                kExactRatio, one, kOnePointRatio);
    EXPECT_GT(few, 0.0);  // the few-point rule is in use there, not the exact formula
    EXPECT_LT(few, 0.25 * one);
  }
}

// The solver's results with symmetry off (pair-symmetric fill) against the symmetric solve
// (per-entry fill on the blocks) are covered by tests/bem/test_bem_unit.cpp (BemSymmetry.*,
// criterion 1e-10).

}  // namespace
}  // namespace abreast::bem
