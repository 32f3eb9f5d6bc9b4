// Floating-body set-up against closed forms, on a database built by hand (no BEM):
//  - the excitation interpolated between database frequencies and headings for a body 40 m
//    from the origin follows F̃ linearly and the incident wave's phase e^{ik(x cos β + y sin β)}
//    exactly (F was built as F̃(ω, β) e^{ik(...)} with F̃ linear in ω and β): phase referencing
//    keeps the interpolation from smearing the phase (a direct interpolation of F errs by
//    tens of degrees here, checked too);
//  - the wave drift element gives A² D(ω) for a regular wave and Newman's slow drift
//    (hydro::newman_slow_drift) with each body's own phase for an irregular sea;
//  - hydrostatics balance gravity: a free body in calm water stays at rest, and a constant
//    vertical load sinks it by F/C33;
//  - A∞: BEM when Ogilvie agrees, Ogilvie (with a warning) when it does not or is missing;
//  - bad input: a component outside the band, a heading outside the database's, a time step
//    too long for the highest component, a reference point other than the COG.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "hydro/drift.hpp"
#include "mbd/simulator.hpp"
#include "timedomain/floating.hpp"
#include "timedomain/hydro_forces.hpp"
#include "waves/dispersion.hpp"

namespace td = abreast::timedomain;
using cd = std::complex<double>;

namespace {

constexpr double kX = 40.0, kY = 10.0;      // m: the body's COG, far from the origin
constexpr double kMass = 1000.0, kC33 = 2.0e4;
const double kInf = std::numeric_limits<double>::infinity();

double f_tilde(double omega, double beta) { return 100.0 * omega + 30.0 * beta; }  // N/m: linear in ω and β
double damping(double omega) { return 5.0 * omega * std::exp(-omega); }             // B(ω) smooth, small: A(ω) ≈ const

// One body, 6 DOFs, ω = 0.2 … 4 every 0.05 and ∞, headings 0 and 90°.
abreast::hydro::Database database(bool with_infinite = true, double inconsistent_infinite = 0.0,
                                  std::vector<double> headings = {0.0, std::numbers::pi / 2}) {
  abreast::hydro::Database d;
  d.body_names = {"b"};
  d.body_positions = {Eigen::Vector3d(kX, kY, 0.0)};
  d.body_centers_of_gravity = {Eigen::Vector3d::Zero()};
  for (const char* n : {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"}) d.dof_names.push_back(std::string("b__") + n);
  for (int k = 4; k <= 80; ++k) d.omegas.push_back(0.05 * k);
  if (with_infinite) d.omegas.push_back(kInf);
  d.headings = headings;
  d.water_depth = kInf;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(6, 6);
  M.diagonal() << kMass, kMass, kMass, 1e4, 1e4, 1e4;
  d.inertia_matrix = M;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(6, 6);
  C(2, 2) = kC33;
  C(3, 3) = C(4, 4) = 5e4;
  d.hydrostatic_stiffness = C;
  // A(ω) from Ogilvie's relation for B: with A∞ = 200 kg diag, A(ω) = A∞ − (1/ω)∫K sin; the
  // test needs only a consistent A∞, so A(ω) is taken constant = A∞ and B small: Ogilvie then
  // agrees with A∞ within the sine transform of K, itself ~ B/ω.
  for (double w : d.omegas) {
    const double b = std::isinf(w) ? 0.0 : damping(w);
    Eigen::MatrixXd A = 200.0 * Eigen::MatrixXd::Identity(6, 6), B = b * Eigen::MatrixXd::Identity(6, 6);
    if (std::isinf(w)) A += inconsistent_infinite * Eigen::MatrixXd::Identity(6, 6);
    d.added_mass.push_back(A);
    d.radiation_damping.push_back(B);
    const auto nh = static_cast<Eigen::Index>(d.headings.size());
    Eigen::MatrixXcd fk = Eigen::MatrixXcd::Zero(nh, 6), dif = Eigen::MatrixXcd::Zero(nh, 6);
    Eigen::MatrixXd drift = Eigen::MatrixXd::Zero(nh, 6);
    if (!std::isinf(w)) {
      const double k = abreast::waves::wave_number(w);
      for (int h = 0; h < nh; ++h) {
        const double beta = d.headings[static_cast<std::size_t>(h)];
        const cd phase = std::exp(cd(0, k * (kX * std::cos(beta) + kY * std::sin(beta))));
        for (int j = 0; j < 6; ++j) {
          fk(h, j) = 0.7 * f_tilde(w, beta) * (j + 1) * phase;
          dif(h, j) = 0.3 * f_tilde(w, beta) * (j + 1) * phase;
          drift(h, j) = (j + 1) * 10.0 * w * (1 + h);  // linear in ω: interpolated exactly
        }
      }
    }
    d.froude_krylov.push_back(fk);
    d.diffraction.push_back(dif);
    d.drift_force.push_back(drift);
  }
  return d;
}

abreast::mbd::Model model_with_body(const abreast::hydro::Database& d) {
  abreast::mbd::Model m;
  abreast::mbd::Body b;
  b.name = "b";
  td::database_rigid_mass(d, 0, b.mass, b.inertia);
  b.position = td::database_cog(d, 0);
  m.bodies.push_back(b);
  return m;
}

TEST(FloatingSetup, ExcitationInterpolationKeepsTheWavePhase) {
  const auto d = database();
  const std::vector<int> dofs = {0, 1, 2, 3, 4, 5};
  for (double beta : {0.0, 0.3, std::numbers::pi / 4, std::numbers::pi / 2}) {
    const std::vector<double> omega = {0.2, 0.7321, 1.2345, 3.99, 4.0};
    const Eigen::MatrixXcd F = td::interpolate_excitation(d, dofs, omega, beta);
    for (std::size_t c = 0; c < omega.size(); ++c) {
      const double k = abreast::waves::wave_number(omega[c]);
      const cd phase = std::exp(cd(0, k * (kX * std::cos(beta) + kY * std::sin(beta))));
      for (int j = 0; j < 6; ++j) {
        const cd expected = f_tilde(omega[c], beta) * (j + 1) * phase;
        EXPECT_LT(std::abs(F(static_cast<Eigen::Index>(c), j) - expected), 1e-9 * std::abs(expected))
            << "ω = " << omega[c] << " β = " << beta << " DOF " << j;
      }
    }
  }
  // Without the phase referencing, a linear interpolation of F itself between 1.20 and 1.25
  // rad/s (k x changes by 0.2 rad... at 40 m) shrinks |F| and shifts its phase.
  const double w = 1.225, k0 = abreast::waves::wave_number(1.2), k1 = abreast::waves::wave_number(1.25);
  const cd direct = 0.5 * (f_tilde(1.2, 0) * std::exp(cd(0, k0 * kX)) + f_tilde(1.25, 0) * std::exp(cd(0, k1 * kX)));
  const cd exact = f_tilde(w, 0) * std::exp(cd(0, abreast::waves::wave_number(w) * kX));
  EXPECT_GT(std::abs(direct - exact), 0.01 * std::abs(exact)) << "the case really needs phase referencing";
}

TEST(FloatingSetup, OutOfRangeComponentsAndHeadingsAreRefused) {
  const auto d = database();
  const std::vector<int> dofs = {2};
  try {
    td::interpolate_excitation(d, dofs, {5.0}, 0.0);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("outside the database's band 0.2-4 rad/s"), std::string::npos) << e.what();
  }
  try {
    td::interpolate_excitation(d, dofs, {1.0}, std::numbers::pi);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("heading 180° is outside the database's headings (0, 90 deg)"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(td::interpolate_excitation(d, dofs, {1.0}, 2 * std::numbers::pi)) << "360° is 0°";
}

td::FloatingBody floating() {
  td::FloatingBody b;
  b.database_body = 0;
  b.model_body = 0;
  return b;
}

TEST(FloatingSetup, CalmWaterIsEquilibriumAndAConstantLoadSinksByFOverC33) {
  const auto d = database();
  for (const double load : {0.0, -500.0}) {
    abreast::mbd::Model m = model_with_body(d);
    if (load != 0.0) {
      abreast::mbd::ForceElement f;
      f.name = "load";
      f.type = abreast::mbd::ForceType::constant;
      f.body1 = 0;
      f.point1 = td::database_cog(d, 0);
      f.force = abreast::mbd::Vec3(0, 0, load);
      m.forces.push_back(f);
      // damping so that it settles
      td::FloatingBody b = floating();
      b.linear_damping(2, 2) = 2 * std::sqrt(kC33 * 1200.0);
      td::add_floating_bodies(d, {b}, std::nullopt, nullptr, {}, 0.01, m);
    } else {
      td::add_floating_bodies(d, {floating()}, std::nullopt, nullptr, {}, 0.01, m);
    }
    abreast::mbd::StepOptions so;
    so.time_step = 0.01;
    abreast::mbd::Simulator sim(m, so);
    for (int k = 0; k < 3000; ++k) sim.step();
    const double dz = sim.state()[0].position.z();
    if (load == 0.0) {
      EXPECT_EQ(dz, 0.0) << "buoyancy at rest balances gravity exactly";
      EXPECT_EQ(sim.state()[0].position.x(), kX);
    } else {
      EXPECT_NEAR(dz, load / kC33, 1e-6 * std::abs(load / kC33)) << "static heave F/C33";
    }
  }
}

// A floating body joins the multibody model like any rigid body: a 10 kg mass welded (fixed
// joint) to the deck 0.5 m forward of the COG sinks the body by m g / C33 and trims it by
// m g x / C55 (linear statics; the second-order terms are below 1e-3 of these).
TEST(FloatingSetup, AWeldedDeckLoadSinksAndTrimsAsTheStaticsSay) {
  const auto d = database();
  abreast::mbd::Model m = model_with_body(d);
  abreast::mbd::Body arm;
  arm.name = "arm";
  arm.mass = 10.0;
  arm.inertia = abreast::mbd::Vec3(0.1, 0.1, 0.1).asDiagonal();
  arm.position = td::database_cog(d, 0) + abreast::mbd::Vec3(0.5, 0.0, 0.05);
  m.bodies.push_back(arm);
  abreast::mbd::Joint weld;
  weld.name = "weld";
  weld.type = abreast::mbd::JointType::fixed;
  weld.body1 = 0;
  weld.body2 = 1;
  weld.point1 = weld.point2 = arm.position;
  m.joints.push_back(weld);
  td::FloatingBody b = floating();
  for (int k = 0; k < 6; ++k) b.linear_damping(k, k) = k < 3 ? 2 * std::sqrt(kC33 * 1200.0) : 2 * std::sqrt(5e4 * 1.02e4);
  td::add_floating_bodies(d, {b}, std::nullopt, nullptr, {}, 0.005, m);
  abreast::mbd::StepOptions so;
  so.time_step = 0.005;
  abreast::mbd::Simulator sim(m, so);
  for (int k = 0; k < 4000; ++k) sim.step();
  const double W = 10.0 * 9.81;
  EXPECT_NEAR(sim.state()[0].position.z(), -W / kC33, 1e-3 * W / kC33);
  const Eigen::AngleAxisd a(sim.state()[0].orientation);
  const double pitch = (a.angle() * a.axis()).y();
  EXPECT_NEAR(pitch, 0.5 * W / 5e4, 2e-3 * 0.5 * W / 5e4);
}

TEST(FloatingSetup, DriftIsASquaredTimesDAndNewmanInIrregularSeas) {
  const auto d = database();
  // Regular wave of 0.5 m at 1.1 rad/s, heading 90° (drift table ×2 there): F_j = A² D_j.
  {
    abreast::mbd::Model m = model_with_body(d);
    td::Sea sea{abreast::waves::WaveComponents({{1.1, 0.0, 0.5, 0.3, 0.0}}, std::numbers::pi / 2), 0.0, {}};
    const td::FloatingReport r = td::add_floating_bodies(d, {floating()}, sea, nullptr, {}, 0.01, m);
    ASSERT_TRUE(r.drift_used);
    std::shared_ptr<const abreast::mbd::Force> drift;
    for (const auto& e : m.elements)
      if (e->type() == "wave_drift") drift = e;
    ASSERT_TRUE(drift);
    const auto& f = static_cast<const td::WaveDriftForce&>(*drift);
    Eigen::VectorXd F(6);
    for (double t : {0.0, 3.7, 100.0}) {
      f.force(t, F);
      for (int j = 0; j < 6; ++j) EXPECT_NEAR(F[j], 0.25 * (j + 1) * 10.0 * 1.1 * 2, 1e-9 * std::abs(F[j])) << t;
    }
  }
  // Irregular: Newman's approximation with the body's own phases.
  {
    abreast::mbd::Model m = model_with_body(d);
    const abreast::waves::Jonswap s(2.0, 6.0);
    td::Sea sea{abreast::waves::WaveComponents::from_spectrum(s, {0.3, 3.9}, 50, 0.0, 7), 0.0, {}};
    td::add_floating_bodies(d, {floating()}, sea, &s, {}, 0.01, m);
    std::shared_ptr<const abreast::mbd::Force> drift;
    for (const auto& e : m.elements)
      if (e->type() == "wave_drift") drift = e;
    ASSERT_TRUE(drift);
    const auto& f = static_cast<const td::WaveDriftForce&>(*drift);
    std::vector<abreast::hydro::WaveComponent> at_body;
    std::vector<double> D;
    for (const auto& c : sea.components.components()) {
      at_body.push_back({c.omega, c.amplitude, c.phase - c.k * kX});
      D.push_back(3 * 10.0 * c.omega);  // heave, heading 0
    }
    Eigen::VectorXd F(6);
    for (double t : {0.0, 12.3, 456.0}) {
      f.force(t, F);
      const double expected = abreast::hydro::newman_slow_drift(at_body, D, t);
      EXPECT_NEAR(F[2], expected, 1e-9 * std::abs(expected)) << t;
    }
  }
}

// cos-2s spreading: the direction bins hold all but the tails of D (where D < 1e-3 of its
// peak), are symmetric about the mean, and their mean cosine is s/(s + 1) (the moment of D
// behind DNV-RP-C205's spread σ = √(2/(s+1))); the short-crested sea's variance is the
// long-crested one's times that fraction, and every direction enters the excitation.
TEST(FloatingSetup, CosTwoSSpreadingWeightsAndShortCrestedSea) {
  for (const double s : {1.0, 4.0, 15.0}) {
    const td::DirectionalWeights w = td::cos2s_directions(0.3, {s, 41});
    double c = 0, m = 0;
    for (std::size_t j = 0; j < w.weight.size(); ++j) {
      c += w.weight[j] * std::cos(w.heading[j] - 0.3);
      m += w.weight[j] * (w.heading[j] - 0.3);
      EXPECT_NEAR(w.weight[j], w.weight[w.weight.size() - 1 - j], 1e-12);
    }
    EXPECT_GT(w.fraction, 0.995) << s;
    EXPECT_LE(w.fraction, 1.0 + 1e-12) << s;
    EXPECT_NEAR(m / w.fraction, 0.0, 1e-12) << s;
    // midpoint directions of 41 bins: the mean cosine within 0.2 % of the exact moment
    // (the midpoint rule's width²/24 = 0.09 % at s = 1)
    EXPECT_NEAR(c / w.fraction, s / (s + 1), 2e-3 * s / (s + 1)) << s;
  }
  const abreast::waves::Jonswap spec(2.0, 6.0);
  std::vector<double> every_15deg;
  for (int h = -12; h <= 12; ++h) every_15deg.push_back(h * std::numbers::pi / 12);
  const auto d = database(true, 0.0, every_15deg);
  {  // the database must cover the spread
    abreast::mbd::Model m0 = model_with_body(database());
    const td::Sea wide = td::short_crested(spec, {0.3, 3.9}, 10, std::numbers::pi / 4, 5, {6.0, 9}, {}, 0.0);
    try {
      td::add_floating_bodies(database(), {floating()}, wide, &spec, {}, 0.01, m0);
      ADD_FAILURE() << "no throw";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("a spread sea needs the database's headings to cover"), std::string::npos) << e.what();
    }
  }
  const td::Sea sea = td::short_crested(spec, {0.3, 3.9}, 100, std::numbers::pi / 4, 5, {6.0, 9}, {}, 0.0);
  ASSERT_EQ(sea.more_directions.size(), 8u);
  const td::DirectionalWeights w = td::cos2s_directions(std::numbers::pi / 4, {6.0, 9});
  double var = sea.components.variance();
  for (const auto& dir : sea.more_directions) var += dir.variance();
  const auto one = abreast::waves::WaveComponents::from_spectrum(spec, {0.3, 3.9}, 100, 0.0, 5);
  EXPECT_NEAR(var, w.fraction * one.variance(), 0.05 * one.variance()) << "random frequencies per direction";
  abreast::mbd::Model m = model_with_body(d);
  const td::FloatingReport r = td::add_floating_bodies(d, {floating()}, sea, &spec, {}, 0.01, m);
  EXPECT_EQ(r.n_directions, 9);
  EXPECT_EQ(r.n_components, 900);
  EXPECT_NEAR(r.wave_variance, var, 1e-12 * var);
}

TEST(FloatingSetup, InfiniteFrequencyAddedMassChoice) {
  {
    abreast::mbd::Model m = model_with_body(database(true));
    const auto r = td::add_floating_bodies(database(true), {floating()}, std::nullopt, nullptr, {}, 0.01, m);
    EXPECT_TRUE(r.added_mass_infinite_from_bem) << "Ogilvie agrees within 2 %: " << r.ogilvie_relative_difference;
  }
  {
    const auto d = database(true, 100.0);  // A(∞) 50 % off what B and A(ω) say
    abreast::mbd::Model m = model_with_body(d);
    const auto r = td::add_floating_bodies(d, {floating()}, std::nullopt, nullptr, {}, 0.01, m);
    EXPECT_FALSE(r.added_mass_infinite_from_bem);
    EXPECT_GT(r.ogilvie_relative_difference, 0.3);
    EXPECT_NEAR(r.added_mass_infinite(2, 2), 200.0, 0.02 * 200.0) << "Ogilvie reproduces A(ω) = 200 kg";
    bool warned = false;
    for (const auto& w : r.warnings) warned = warned || w.find("differs from the database's ω = ∞ result") != std::string::npos;
    EXPECT_TRUE(warned);
    td::FloatingOptions o;
    o.added_mass_infinite = td::AddedMassInfinite::bem;
    abreast::mbd::Model m2 = model_with_body(d);
    const auto r2 = td::add_floating_bodies(d, {floating()}, std::nullopt, nullptr, o, 0.01, m2);
    EXPECT_TRUE(r2.added_mass_infinite_from_bem);
    EXPECT_DOUBLE_EQ(r2.added_mass_infinite(2, 2), 300.0);
  }
  {
    const auto d = database(false);
    abreast::mbd::Model m = model_with_body(d);
    const auto r = td::add_floating_bodies(d, {floating()}, std::nullopt, nullptr, {}, 0.01, m);
    EXPECT_FALSE(r.added_mass_infinite_from_bem);
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings.front().find("no ω = ∞ result"), std::string::npos) << r.warnings.front();
    td::FloatingOptions o;
    o.added_mass_infinite = td::AddedMassInfinite::bem;
    abreast::mbd::Model m2 = model_with_body(d);
    EXPECT_THROW(td::add_floating_bodies(d, {floating()}, std::nullopt, nullptr, o, 0.01, m2), std::invalid_argument);
  }
}

TEST(FloatingSetup, BadInputIsRefusedWithAReason) {
  const auto d = database();
  const auto message = [&](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  {
    abreast::mbd::Model m = model_with_body(d);
    td::Sea sea{abreast::waves::WaveComponents({{3.9, 0.0, 0.5, 0.0, 0.0}}, 0.0), 0.0, {}};
    const std::string e = message([&] { td::add_floating_bodies(d, {floating()}, sea, nullptr, {}, 0.2, m); });
    EXPECT_NE(e.find("time step 0.2 s is too long for the highest wave component"), std::string::npos) << e;
  }
  {
    auto bad = d;
    bad.inertia_matrix(0, 4) = bad.inertia_matrix(4, 0) = 500.0;  // m z_G: a point other than the COG
    abreast::mbd::Model m;
    m.bodies.resize(1);
    const std::string e = message([&] {
      double mass;
      abreast::mbd::Mat3 I;
      td::database_rigid_mass(bad, 0, mass, I);
    });
    EXPECT_NE(e.find("couples translation and rotation"), std::string::npos) << e;
  }
  {
    abreast::mbd::Model m = model_with_body(d);
    const std::string e = message([&] { td::add_floating_bodies(d, {}, std::nullopt, nullptr, {}, 0.01, m); });
    EXPECT_NE(e.find("no floating bodies"), std::string::npos) << e;
  }
}

}  // namespace
