// Unit tests of the Rankine panel integrals (src/green/rankine.hpp): closed-form self term of
// a square, brute-force quadrature, finite differences of the value against the gradient, the
// ±2π jump of the normal derivative, the far-field switch and the image panel.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>
#include <boost/math/quadrature/gauss.hpp>
#include <gtest/gtest.h>

#include "green/rankine.hpp"

namespace abreast::green {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

FlatPanel square(double a) {  // side 2a in the plane z = 0, normal +z
  const Vector3d v[4] = {{-a, -a, 0}, {a, -a, 0}, {a, a, 0}, {-a, a, 0}};
  return make_flat_panel(v, 4);
}

FlatPanel skew_quad() {  // a tilted, non-rectangular flat quad
  const Vector3d e1 = Vector3d(1, 0.2, 0.3).normalized();
  const Vector3d e2 = Vector3d(-0.1, 1, -0.4).normalized().cross(e1).cross(e1).normalized();
  const Vector3d o(0.3, -0.2, -1.0);
  const double uv[4][2] = {{0, 0}, {1.1, 0.1}, {0.9, 0.8}, {-0.1, 0.6}};
  Vector3d v[4];
  for (int i = 0; i < 4; ++i) v[i] = o + uv[i][0] * e1 + uv[i][1] * e2;
  return make_flat_panel(v, 4);
}

FlatPanel triangle() {
  const Vector3d v[3] = {{0, 0, -0.5}, {0.8, 0.1, -0.6}, {0.2, 0.7, -0.3}};
  return make_flat_panel(v, 3);
}

// Brute force: bilinear map of the panel (triangle = degenerate quad), split into m × m
// sub-squares, 20-point Gauss–Legendre on each side: ∫ f(ξ) dS.
template <class F>
double brute_force(const FlatPanel& p, F f, int m = 8) {
  using boost::math::quadrature::gauss;
  const Vector3d& a = p.vertices[0];
  const Vector3d& b = p.vertices[1];
  const Vector3d& c = p.vertices[2];
  const Vector3d d = p.n_vertices == 4 ? p.vertices[3] : p.vertices[0];
  double total = 0.0;
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) {
      const double s0 = double(i) / m, s1 = double(i + 1) / m;
      const double t0 = double(j) / m, t1 = double(j + 1) / m;
      auto inner = [&](double s) {
        return gauss<double, 20>::integrate(
            [&](double t) {
              const Vector3d xi = (1 - s) * (1 - t) * a + s * (1 - t) * b + s * t * c + (1 - s) * t * d;
              const Vector3d ds = (1 - t) * (b - a) + t * (c - d);
              const Vector3d dt = (1 - s) * (d - a) + s * (c - b);
              return f(xi) * ds.cross(dt).norm();
            },
            t0, t1);
      };
      total += gauss<double, 20>::integrate(inner, s0, s1);
    }
  }
  return total;
}

TEST(Rankine, SquareSelfTermClosedForm) {
  const double a = 0.7;
  const auto s = rankine_panel_exact(Vector3d::Zero(), square(a));
  EXPECT_NEAR(s.value, 8.0 * a * std::log(1.0 + std::sqrt(2.0)), 1e-13);
  EXPECT_NEAR(s.gradient.norm(), 0.0, 1e-13);  // in-plane by symmetry, normal: principal value
}

TEST(Rankine, NormalDerivativeJumpsByFourPi) {
  const FlatPanel p = skew_quad();
  const double eps = 1e-9 * p.radius;
  const auto up = rankine_panel_exact(p.centroid + eps * p.normal, p);
  const auto dn = rankine_panel_exact(p.centroid - eps * p.normal, p);
  EXPECT_NEAR(up.gradient.dot(p.normal), -2 * kPi, 1e-7);
  EXPECT_NEAR(dn.gradient.dot(p.normal), 2 * kPi, 1e-7);
  const auto on = rankine_panel_exact(p.centroid, p);
  EXPECT_NEAR(on.gradient.dot(p.normal), 0.0, 1e-12);
  EXPECT_NEAR(up.value, on.value, 1e-8);
  EXPECT_NEAR(rankine_double_layer(up, p), 2 * kPi, 1e-7);
}

TEST(Rankine, MatchesBruteForceQuadrature) {
  // Tolerance: the brute force converges to ~1e-11 at these distances (≥ 0.2 panel sizes).
  constexpr double kTol = 1e-9;
  for (const FlatPanel& p : {square(0.5), skew_quad(), triangle()}) {
    const Vector3d pts[] = {p.centroid + 0.3 * p.normal, p.centroid - 0.2 * p.normal + Vector3d(0.4, 0.1, 0),
                            p.vertices[1] + 0.25 * p.normal, Vector3d(2.0, -1.0, 0.5)};
    for (const Vector3d& x : pts) {
      const auto ex = rankine_panel_exact(x, p);
      const double v = brute_force(p, [&](const Vector3d& xi) { return 1.0 / (x - xi).norm(); });
      Vector3d g;
      for (int k = 0; k < 3; ++k) {
        g[k] = brute_force(p, [&](const Vector3d& xi) {
          const Vector3d d = x - xi;
          return -d[k] / std::pow(d.norm(), 3);
        });
      }
      const double dlayer = brute_force(p, [&](const Vector3d& xi) {
        const Vector3d d = x - xi;
        return p.normal.dot(d) / std::pow(d.norm(), 3);
      });
      EXPECT_NEAR(ex.value, v, kTol * std::max(1.0, std::abs(v)));
      EXPECT_NEAR((ex.gradient - g).norm(), 0.0, kTol * std::max(1.0, g.norm()));
      EXPECT_NEAR(rankine_double_layer(ex, p), dlayer, kTol * std::max(1.0, std::abs(dlayer)));
    }
  }
}

TEST(Rankine, GradientMatchesCentralDifferences) {
  // Central differences with h = 1e-5: truncation ~h² · S''' ≈ 1e-9, round-off ~1e-11.
  constexpr double kH = 1e-5, kTol = 1e-7;
  for (const FlatPanel& p : {square(0.5), skew_quad(), triangle()}) {
    const Vector3d pts[] = {p.centroid + 0.05 * p.normal, p.vertices[2] - 0.03 * p.normal,
                            p.centroid + Vector3d(0.1, 0.2, 0.3)};
    for (const Vector3d& x : pts) {
      const auto ex = rankine_panel_exact(x, p);
      for (int k = 0; k < 3; ++k) {
        const Vector3d h = kH * Vector3d::Unit(k);
        const double fd = (rankine_panel_exact(x + h, p).value - rankine_panel_exact(x - h, p).value) / (2 * kH);
        EXPECT_NEAR(ex.gradient[k], fd, kTol) << "component " << k;
      }
    }
  }
}

TEST(Rankine, FarFieldSwitchError) {
  // Few-point rule error at 7 radii (bound stated in rankine.hpp: 3e-4) and its decay;
  // the one-point rule for comparison (≈1 % at 7 radii, ∝ (radius/d)²).
  for (const FlatPanel& p : {square(0.5), skew_quad(), triangle()}) {
    double few7 = 0.0, few20 = 0.0, one7 = 0.0;
    for (int k = 0; k < 16; ++k) {
      const double th = kPi * k / 15.0;
      const Vector3d dir(std::sin(th) * std::cos(0.3 * k), std::sin(th) * std::sin(0.3 * k), std::cos(th));
      auto err = [&](const RankineIntegral& a, const RankineIntegral& b) {
        return std::max(std::abs(a.value - b.value) / b.value, (a.gradient - b.gradient).norm() / b.gradient.norm());
      };
      const Vector3d x7 = p.centroid + 7.01 * p.radius * dir;
      const Vector3d x20 = p.centroid + 20.0 * p.radius * dir;
      few7 = std::max(few7, err(rankine_panel_integral(x7, p), rankine_panel_exact(x7, p)));
      few20 = std::max(few20, err(rankine_panel_integral(x20, p), rankine_panel_exact(x20, p)));
      one7 = std::max(one7, err(rankine_panel_one_point(x7, p), rankine_panel_exact(x7, p)));
    }
    EXPECT_LT(few7, 3e-4);
    EXPECT_LT(few20, 1e-5);
    EXPECT_LT(one7, 2e-2);
    std::printf("far rule error (n = %d): few-point %.2e at 7 radii, %.2e at 20; one-point %.2e at 7\n",
                p.n_vertices, few7, few20, one7);
  }
  // Inside the ratio the entry point is the exact formula.
  const FlatPanel p = square(0.5);
  const Vector3d x = p.centroid + 3.0 * p.radius * Vector3d::UnitX();
  EXPECT_EQ(rankine_panel_integral(x, p).value, rankine_panel_exact(x, p).value);
}

// rankine_panel_exact and rankine_panel_far run in AVX2/FMA lanes when the CPU has them; the
// lanes use the same formulas in another order (FMA contraction, lane sums), so they must
// equal the scalar code paths to round-off: 1e-13 of max(|value|, |gradient|) at points near
// and far, above, below and on the panel's plane, at a vertex's projection and beside an edge.
TEST(Rankine, VectorLanesEqualTheScalarPath) {
  double worst = 0.0;
  for (const FlatPanel& p : {square(0.5), skew_quad(), triangle(), mirror_in_free_surface(skew_quad())}) {
    std::vector<Vector3d> pts = {p.centroid, p.centroid + 0.01 * p.normal, p.centroid - 0.3 * p.normal,
                                 p.vertices[1] + 1e-3 * p.normal, 0.5 * (p.vertices[0] + p.vertices[1]) + 0.2 * p.normal,
                                 p.centroid + Vector3d(0.1, 0.2, 0.3)};
    for (int k = 0; k < 40; ++k) {
      const double th = kPi * (k % 8) / 7.0, ph = 0.9 * k, d = p.radius * (0.2 + 0.25 * k);
      pts.push_back(p.centroid + d * Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
    for (const Vector3d& x : pts) {
      const RankineIntegral a = rankine_panel_exact(x, p), b = rankine_panel_exact_scalar(x, p);
      const double scale = std::max(std::abs(b.value), b.gradient.norm());
      worst = std::max(worst, std::max(std::abs(a.value - b.value), (a.gradient - b.gradient).norm()) / scale);
      if ((x - p.centroid).norm() > 2.0 * p.radius) {
        const RankineIntegral f = rankine_panel_far(x, p), g = rankine_panel_far_scalar(x, p);
        const double sf = std::max(std::abs(g.value), g.gradient.norm());
        worst = std::max(worst, std::max(std::abs(f.value - g.value), (f.gradient - g.gradient).norm()) / sf);
      }
    }
  }
  std::printf("vector lanes vs scalar: %.2e of the largest component\n", worst);
  EXPECT_LT(worst, 1e-13);
}

TEST(Rankine, ImagePanelIsTheMirror) {
  const FlatPanel p = skew_quad();
  const FlatPanel m = mirror_in_free_surface(p);
  EXPECT_NEAR(m.normal.z(), -p.normal.z(), 1e-15);
  EXPECT_NEAR(m.area, p.area, 1e-15);
  const Vector3d x(0.2, 0.4, -0.7);
  const Vector3d xm(x.x(), x.y(), -x.z());
  const auto a = rankine_panel_exact(x, m);
  const auto b = rankine_panel_exact(xm, p);
  EXPECT_NEAR(a.value, b.value, 1e-13);
  EXPECT_NEAR(a.gradient.x(), b.gradient.x(), 1e-13);
  EXPECT_NEAR(a.gradient.z(), -b.gradient.z(), 1e-13);
  // The rebuilt panel has the same geometry.
  const FlatPanel q = make_flat_panel(m.vertices.data(), 4);
  EXPECT_NEAR((q.normal - m.normal).norm(), 0.0, 1e-14);
}

TEST(Rankine, RejectsBadPanels) {
  const Vector3d v[4] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  EXPECT_THROW(make_flat_panel(v, 2), std::invalid_argument);
  EXPECT_THROW(make_flat_panel(v, 4), std::invalid_argument);
}

}  // namespace
}  // namespace abreast::green
