// Closed-hull hydrostatics at any attitude (src/stability/hull.*, issue 13 "Done when" 1-4),
// against closed forms:
//  1. wall-sided box 10 × 4 × 3 m at 1.5 m draft, KG 1 m: GZ = sin φ (GM + ½ BM tan²φ) to
//     round-off up to deck-edge immersion (tan φ = 0.75); beyond it, against the exact area
//     and centroid of the immersed section (a rectangle cut by the heeled waterline, by the
//     shoelace formula — a different algorithm);
//  2. cube 5 m, G at its centre: GM = T/2 + B²/(12T) − KG = −0.41667 m at half draft, and
//     upright stability only for T/B < 0.211 or > 0.789;
//  3. horizontal circular cylinder, half immersed: the metacentre is the axis at every angle,
//     GZ = (KM − KG) sin φ within 1e-4 m on 720 sides (the polygon's own error is 2e-5 m);
//  4. equilibrium of the box with G 0.1 m off the centreline heels to the root of the
//     wall-sided cubic tan φ (GM + ½ BM tan²φ) = −y_G within 1e-6 rad; G 0.2 m forward trims
//     it to the root of the same cubic with GM_L, BM_L.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stability/hull.hpp"

namespace st = abreast::stability;
using st::Vec3;

namespace {

constexpr double kL = 10.0, kB = 4.0, kD = 3.0, kT = 1.5, kKG = 1.0;
constexpr double kRoundOff = 1e-10;  // m: flat panels make the box exact

// Root of tan φ (GM + ½ BM tan²φ) = rhs by Newton (the wall-sided cubic in t = tan φ).
double wall_sided_root(double gm, double bm, double rhs) {
  double t = rhs / gm;
  for (int i = 0; i < 100; ++i) t -= (t * (gm + 0.5 * bm * t * t) - rhs) / (gm + 1.5 * bm * t * t);
  return std::atan(t);
}

// Exact immersed section of the box (half-width b, depth D) heeled by φ with the waterline
// found by bisection for the area 2 b T; returns GZ for G at (0, KG) — 2-D, shoelace.
double section_gz(double phi, double b, double depth, double draft, double kg) {
  const double c = std::cos(phi), s = std::sin(phi);
  const std::vector<std::array<double, 2>> rect = {{-b, 0}, {b, 0}, {b, depth}, {-b, depth}};
  // earth coordinates: y_e = y c − z s, z_e = y s + z c (heel about x: port up)
  const auto cut = [&](double h, double& area, double& cy, double& cz) {
    std::vector<std::array<double, 2>> out;  // polygon with z_e ≤ h, in earth coordinates
    for (std::size_t i = 0; i < rect.size(); ++i) {
      const auto& p = rect[i];
      const auto& q = rect[(i + 1) % rect.size()];
      const std::array<double, 2> pe{p[0] * c - p[1] * s, p[0] * s + p[1] * c}, qe{q[0] * c - q[1] * s, q[0] * s + q[1] * c};
      const bool pin = pe[1] <= h, qin = qe[1] <= h;
      if (pin) out.push_back(pe);
      if (pin != qin) {
        const double t = (h - pe[1]) / (qe[1] - pe[1]);
        out.push_back({pe[0] + t * (qe[0] - pe[0]), h});
      }
    }
    area = cy = cz = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      const auto& p = out[i];
      const auto& q = out[(i + 1) % out.size()];
      const double cr = p[0] * q[1] - q[0] * p[1];
      area += 0.5 * cr;
      cy += (p[0] + q[0]) * cr / 6.0;
      cz += (p[1] + q[1]) * cr / 6.0;
    }
    cy /= area;
    cz /= area;
  };
  double lo = -2 * depth, hi = 2 * depth, area = 0, cy = 0, cz = 0;
  for (int i = 0; i < 200; ++i) {
    const double h = 0.5 * (lo + hi);
    cut(h, area, cy, cz);
    (area < 2 * b * draft ? lo : hi) = h;
  }
  cut(0.5 * (lo + hi), area, cy, cz);
  const double gy = -kg * s;  // G at (0, kg) in earth coordinates
  return gy - cy;
}

TEST(StabilityHull, WallSidedBoxGZToRoundOffAndTheExactSectionBeyond) {
  const st::ClosedHull hull(st::make_closed_box(kL, kB, kD), "box");
  ASSERT_NEAR(hull.volume(), kL * kB * kD, 1e-9);
  const double V = kL * kB * kT;
  const double bm = kB * kB / (12 * kT), gm = kT / 2 + bm - kKG;
  const Vec3 G(0, 0, kKG);
  double worst_formula = 0, worst_section = 0, gz60 = 0;
  for (int deg = 0; deg <= 80; deg += 5) {
    const double phi = deg * M_PI / 180;
    const st::Floating f = st::at_heel(hull, V, G, phi);
    EXPECT_TRUE(f.converged);
    EXPECT_NEAR(f.attitude.trim, 0.0, 1e-9) << deg;
    if (std::tan(phi) <= 2 * (kD - kT) / kB) {
      const double exact = std::sin(phi) * (gm + 0.5 * bm * std::tan(phi) * std::tan(phi));
      EXPECT_NEAR(f.gz, exact, kRoundOff) << deg << "°";
      worst_formula = std::max(worst_formula, std::abs(f.gz - exact));
    } else {
      const double exact = section_gz(phi, kB / 2, kD, kT, kKG);
      EXPECT_NEAR(f.gz, exact, 1e-9) << deg << "° (deck edge immersed)";
      worst_section = std::max(worst_section, std::abs(f.gz - exact));
      if (deg == 60) gz60 = f.gz;
    }
  }
  std::printf("box: |GZ − wall-sided| ≤ %.2g m to 35°, |GZ − section| ≤ %.2g m beyond (GZ(60°) = %.4f m)\n",
              worst_formula, worst_section, gz60);
  // Upright: the integrals themselves.
  const st::Immersed im = hull.immersed({kT, 0, 0});
  EXPECT_NEAR(im.volume, V, 1e-9);
  EXPECT_NEAR(im.center_of_buoyancy.z(), kT / 2, 1e-12);
  EXPECT_NEAR(im.waterplane_area, kL * kB, 1e-9);
  EXPECT_NEAR(im.waterplane_ixx, kL * kB * kB * kB / 12, 1e-9);
  EXPECT_NEAR(im.waterplane_iyy, kB * kL * kL * kL / 12, 1e-8);
}

TEST(StabilityHull, CubeAtHalfDraftIsUnstableAndTheStableDraftsAreAsTheFormulaSays) {
  const double a = 5.0;
  const st::ClosedHull hull(st::make_closed_box(a, a, a, 5, 5, 5), "cube");
  const auto gm = [&](double T) {
    const st::Immersed im = hull.immersed({T, 0, 0});
    return im.center_of_buoyancy.z() + im.waterplane_ixx / im.volume - a / 2;
  };
  EXPECT_NEAR(gm(a / 2), -0.416666666666667, 1e-12);
  const double r1 = 0.5 - std::sqrt(3.0) / 6, r2 = 0.5 + std::sqrt(3.0) / 6;  // roots of 6t² − 6t + 1
  EXPECT_NEAR(r1, 0.211, 5e-4);
  EXPECT_NEAR(r2, 0.789, 5e-4);
  EXPECT_NEAR(gm(r1 * a), 0.0, 1e-12);
  EXPECT_NEAR(gm(r2 * a), 0.0, 1e-12);
  for (double t : {0.1, 0.2, 0.8, 0.9}) EXPECT_GT(gm(t * a), 0.0) << t;
  for (double t : {0.22, 0.4, 0.6, 0.78}) EXPECT_LT(gm(t * a), 0.0) << t;
}

TEST(StabilityHull, CircularCylinderMetacentreStaysOnTheAxis) {
  const double R = 2.0, L = 10.0, kg = 1.2;
  const st::ClosedHull hull(st::make_closed_cylinder(L, R, 720), "cylinder");
  const double V = 0.5 * hull.volume();
  double worst = 0;
  // Off the polygon's symmetry axes (every 0.25°), where it is not a circle.
  for (int k = 0; k <= 9; ++k) {
    const double deg = 10.0 * k + 0.1;
    const double phi = deg * M_PI / 180;
    const st::Floating f = st::at_heel(hull, V, Vec3(0, 0, kg), phi);
    EXPECT_NEAR(f.gz, (R - kg) * std::sin(phi), 1e-4) << deg << "°";
    worst = std::max(worst, std::abs(f.gz - (R - kg) * std::sin(phi)));
  }
  std::printf("cylinder, 720 sides: |GZ − (KM − KG) sin φ| ≤ %.2g m\n", worst);
}

TEST(StabilityHull, EquilibriumHeelsAndTrimsToTheWallSidedRoots) {
  const st::ClosedHull hull(st::make_closed_box(kL, kB, kD), "box");
  const double V = kL * kB * kT;
  const double bm = kB * kB / (12 * kT), gm = kT / 2 + bm - kKG;
  const double bml = kL * kL / (12 * kT), gml = kT / 2 + bml - kKG;
  {
    const st::Floating f = st::equilibrium(hull, V, Vec3(0, 0.1, kKG));
    ASSERT_TRUE(f.converged);
    EXPECT_NEAR(f.attitude.heel, wall_sided_root(gm, bm, -0.1), 1e-6);
    EXPECT_NEAR(f.attitude.trim, 0.0, 1e-9);
    EXPECT_LT(f.attitude.heel, 0.0) << "G to port heels to port (port down: φ < 0)";
  }
  {
    const st::Floating f = st::equilibrium(hull, V, Vec3(0.2, 0.0, kKG));
    ASSERT_TRUE(f.converged);
    EXPECT_NEAR(std::abs(f.attitude.trim), std::abs(wall_sided_root(gml, bml, 0.2)), 1e-6);
    EXPECT_GT(f.attitude.trim, 0.0) << "G forward: bow down (θ > 0)";
    EXPECT_NEAR(f.attitude.heel, 0.0, 1e-9);
  }
}

// Curves of form of the box against their closed forms (Δ = ρLBT, KB = T/2, BM = B²/12T,
// BM_L = L²/12T, TPC = ρLB/100, MCT = ρBL³/(12·100 L), LCB = LCF = 0), and its cross curve
// KN(φ) = GZ(φ) + KG sin φ: the wall-sided formula with KG = 0.
TEST(StabilityHull, BoxCurvesOfFormAndCrossCurves) {
  const st::ClosedHull hull(st::make_closed_box(kL, kB, kD), "box");
  const double rho = 1025.0;
  const auto form = st::curves_of_form(hull, {0.5, 1.5, 2.5}, rho);
  for (const auto& p : form) {
    const double T = p.draft;
    EXPECT_NEAR(p.displacement, rho * kL * kB * T, 1e-9 * rho * kL * kB * T);
    EXPECT_NEAR(p.kb, T / 2, 1e-12);
    EXPECT_NEAR(p.bm, kB * kB / (12 * T), 1e-12);
    EXPECT_NEAR(p.bml, kL * kL / (12 * T), 1e-10);
    EXPECT_NEAR(p.km, T / 2 + kB * kB / (12 * T), 1e-12);
    EXPECT_NEAR(p.tpc, rho * kL * kB / 100, 1e-9);
    EXPECT_NEAR(p.mct, rho * kB * kL * kL * kL / 12 / (100 * kL), 1e-6);
    EXPECT_NEAR(p.lcb, 0.0, 1e-12);
    EXPECT_NEAR(p.lcf, 0.0, 1e-12);
  }
  const double V = kL * kB * kT, bm = kB * kB / (12 * kT);
  std::vector<double> heels;
  for (int d = 0; d <= 35; d += 5) heels.push_back(d * M_PI / 180);
  const auto kn = st::cross_curve(hull, V, 0.0, heels);
  for (std::size_t i = 0; i < heels.size(); ++i) {
    const double phi = heels[i];
    EXPECT_NEAR(kn[i], std::sin(phi) * (kT / 2 + bm + 0.5 * bm * std::tan(phi) * std::tan(phi)), kRoundOff) << phi;
  }
  EXPECT_THROW(st::curves_of_form(hull, {kD + 1}, rho), std::invalid_argument);
}

TEST(StabilityHull, BadHullsAndSinkingLoadsAreRefused) {
  auto open = st::make_closed_box(kL, kB, kD);
  std::vector<abreast::mesh::Face> faces(open.faces().begin(), open.faces().end() - 1);  // one panel missing
  const abreast::mesh::Mesh holed(open.vertices(), faces);
  try {
    st::ClosedHull h(holed, "holed");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hull 'holed' is not closed"), std::string::npos) << e.what();
  }
  const st::ClosedHull hull(open, "box");
  try {
    st::equilibrium(hull, 1.1 * hull.volume(), Vec3(0, 0, kKG));
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sinks the ship"), std::string::npos) << e.what();
  }
}

}  // namespace
