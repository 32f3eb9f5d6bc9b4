// Loading conditions and criteria (src/stability/loading.*, issue 13 "Done when" 5 and the
// IMO criteria), against closed forms:
//  - a rectangular tank 4 × 3 × 2 m half full: the free surface's i_t = l b³/12 = 9 m⁴, and at
//    1° of heel the liquid's centre moves across the tank by i_t tan φ / v (a wall-sided tank:
//    exact) — the issue asks for 1 %, the clipping gives round-off;
//  - the box of test_hull.cpp with that tank: the GM correction ρ_t i_t/(ρ∇), and the GZ
//    curve's slope at the origin (liquid shifted exactly) equals the corrected GM within 1 %;
//  - the IMO areas of the wall-sided box's GZ curve against ∫ sin φ (GM + ½BM tan²φ) dφ =
//    GM(1 − cos φ) + ½BM(sec φ + cos φ − 2), within 1e-5 m·rad at 0.5° steps; a condition
//    with GM₀ below 0.15 m fails that criterion with the negative margin.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "stability/loading.hpp"

namespace st = abreast::stability;
using st::Vec3;

namespace {

constexpr double kL = 10.0, kB = 4.0, kD = 3.0, kT = 1.5, kRho = 1025.0;

st::ClosedHull box() { return st::ClosedHull(st::make_closed_box(kL, kB, kD), "box"); }

// A box tank l × b × h with its bottom centre at c (ship axes).
st::Tank tank(double l, double b, double h, const Vec3& c, double fill, double density) {
  abreast::mesh::Mesh m = st::make_closed_box(l, b, h, 4, 3, 2);
  std::vector<abreast::mesh::Vec3> v = m.vertices();
  for (auto& p : v) p += c;
  return st::Tank{"tank", st::ClosedHull(abreast::mesh::Mesh(v, m.faces()), "tank"), density, fill};
}

TEST(StabilityLoading, RectangularTankFreeSurfaceMomentAndShift) {
  const st::Tank t = tank(4.0, 3.0, 2.0, Vec3(0, 0, 0.5), 0.5, 800.0);
  const auto up = t.liquid({});
  EXPECT_NEAR(up.free_surface_inertia, 4.0 * 27.0 / 12.0, 1e-12);
  EXPECT_NEAR(up.center.z(), 0.5 + 0.5, 1e-12);
  const double phi = M_PI / 180, v = t.liquid_volume();
  const auto heeled = t.liquid({0, phi, 0});
  const double shift = std::abs(heeled.center.y() - up.center.y());
  EXPECT_NEAR(shift, 9.0 * std::tan(phi) / v, 1e-12);
  EXPECT_NEAR(heeled.center.z() - up.center.z(), 0.5 * 9.0 * std::tan(phi) * std::tan(phi) / v, 1e-12);
  EXPECT_LT(heeled.center.y(), 0.0) << "positive heel immerses starboard: the liquid runs to −y";
}

TEST(StabilityLoading, FreeSurfaceCorrectionIsTheSlopeOfTheLoadedGZCurve) {
  const st::ClosedHull hull = box();
  st::LoadingCondition lc;
  const st::Tank t = tank(4.0, 3.0, 1.0, Vec3(0, 0, 0.2), 0.5, 1000.0);
  lc.tanks.push_back(t);
  lc.lightship_mass = kRho * kL * kB * kT - t.mass();
  lc.lightship_center = Vec3(0, 0, 1.0);
  const st::Metacentric m = st::metacentric_height(hull, lc, kRho);
  const double V = lc.mass() / kRho;
  EXPECT_NEAR(m.free_surface_correction, 1000.0 * 9.0 / (kRho * V), 1e-12);
  const double phi = 1.0 * M_PI / 180;
  const double gz = st::gz_curve(hull, lc, kRho, {phi}).front();
  EXPECT_NEAR(gz / std::sin(phi), m.gm_corrected, 0.01 * m.gm_corrected);
  EXPECT_LT(gz / std::sin(phi), m.gm_solid) << "the free surface costs stability";
  // Equilibrium of the condition is upright (symmetric), its mass conserved.
  const st::Floating f = st::equilibrium(hull, lc, kRho);
  EXPECT_NEAR(f.attitude.heel, 0.0, 1e-9);
  EXPECT_NEAR(f.immersed.volume * kRho, lc.mass(), 1e-9 * lc.mass());
}

TEST(StabilityLoading, ImoCriteriaOnTheWallSidedBox) {
  const st::ClosedHull hull = box();
  const double V = kL * kB * kT, bm = kB * kB / (12 * kT);
  for (const double kg : {1.0, 1.5}) {
    const double gm = kT / 2 + bm - kg;
    std::vector<double> heels, gz;
    for (int k = 0; k <= 120; ++k) heels.push_back(0.5 * k * M_PI / 180);
    gz = st::gz_curve(hull, V, Vec3(0, 0, kg), heels);
    const double a30 = M_PI / 6;
    const double exact30 = gm * (1 - std::cos(a30)) + 0.5 * bm * (1 / std::cos(a30) + std::cos(a30) - 2);
    EXPECT_NEAR(st::gz_area(heels, gz, 0.0, a30), exact30, 1e-5) << "KG " << kg;
    const auto c = st::imo_general_criteria(heels, gz, gm);
    ASSERT_EQ(c.size(), 6u);
    EXPECT_EQ(c[0].name, "area 0-30 deg");
    EXPECT_NEAR(c[0].value, exact30, 1e-5);
    EXPECT_EQ(c[5].name, "GM0 (free-surface corrected)");
    EXPECT_DOUBLE_EQ(c[5].value, gm);
    EXPECT_EQ(c[5].pass, gm >= 0.15) << "KG " << kg << ": GM " << gm;
    EXPECT_DOUBLE_EQ(c[5].margin, gm - 0.15);
    for (const auto& k : c) EXPECT_EQ(k.pass, k.value >= k.limit) << k.name;
  }
  EXPECT_THROW(st::imo_general_criteria({0.0, 0.1, 0.2}, {0.0, 0.01, 0.02}, 0.5), std::invalid_argument)
      << "a curve that stops before 30°";
}

TEST(StabilityLoading, BadLoadingConditionsAreRefused) {
  const st::ClosedHull hull = box();
  st::LoadingCondition lc;
  lc.lightship_mass = kRho * kL * kB * kD * 1.2;  // heavier than the hull can carry
  lc.lightship_center = Vec3(0, 0, 1.0);
  try {
    st::equilibrium(hull, lc, kRho);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sinks the ship"), std::string::npos) << e.what();
  }
  lc.lightship_mass = 1e4;
  lc.tanks.push_back(tank(2.0, 2.0, 2.0, Vec3(0, 2.5, 0.5), 0.5, 1000.0));  // sticks out to port
  try {
    st::equilibrium(hull, lc, kRho);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reaches outside the hull"), std::string::npos) << e.what();
  }
  lc.tanks.back() = tank(2.0, 2.0, 2.0, Vec3(0, 0, 0.5), 1.5, 1000.0);
  try {
    st::equilibrium(hull, lc, kRho);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fill 1.5 (expected 0-1)"), std::string::npos) << e.what();
  }
}

}  // namespace
