// The public API (include/abreast/*.hpp) against analytic values and round trips, through
// the public headers only: what a program linking libabreast sees.
//  - box mesh: area 2T(L + B) + LB and volume LBT exactly (flat faces: the surface integrals
//    are exact, tolerance 1e-12 relative for round-off over ~1000 panels);
//  - box hydrostatics: V = LBT, z_B = −T/2, A_wp = LB, C33 = ρg LB,
//    GM_T = B²/(12T) − (z_G − z_B) (1e-12 relative, same reason);
//  - mesh file round trip: GDF written then read gives the same vertices bit for bit (the
//    writers use the shortest exact decimal form);
//  - spectra: 4√m0 = Hs for Pierson–Moskowitz (exact closed form; adaptive quadrature to
//    1e-10) and JONSWAP (normalised numerically, 1e-9);
//  - response statistics: a constant spectrum S0 on [1, 2] rad/s with |H| = 2 gives
//    m0 = 4 S0 (the trapezoidal rule is exact for the piecewise-linear integrand, 1e-14);
//  - dispersion: k = ω²/g in deep water (exact), ω² = g k tanh kh in finite depth (1e-13);
//  - errors: InputError's one-line text, and the documented exception types;
//  - the study calls: a case as a struct and the same case as YAML text give the same
//    numbers (the same code on the same mesh: bit-identical in one process, compared
//    exactly); the pendulum run of run_simulation + write_simulation equals `abreast
//    simulate`'s file exactly, every variable and attribute but the timings (the same
//    single-threaded stepper; the floating barge: test_api_floating.cpp), and the rod's centre
//    stays 0.5 m from the hinge (to 1e-8 m: measured 1.6e-9 m over 5 s with the SPOOK
//    drift corrections of docs/multibody.md, h = 1 ms).
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "abreast/abreast.hpp"
#include "cli/run_command.hpp"  // runs the built `abreast` command (tests/cli)
#include "install/netcdf_compare.hpp"

namespace {

namespace fs = std::filesystem;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const abreast::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("abreast_test_api_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

constexpr double kL = 2.47, kB = 0.6, kT = 0.1, kH = 0.05;

TEST(ApiMesh, BoxAreaAndVolumeAreExact) {
  const abreast::Mesh box = abreast::make_box(kL, kB, kT, kH);
  const abreast::MeshProperties p = abreast::mesh_properties(box);
  EXPECT_EQ(p.n_panels, static_cast<int>(box.faces.size()));
  EXPECT_NEAR(p.area, 2 * kT * (kL + kB) + kL * kB, 1e-12 * p.area);
  EXPECT_NEAR(p.volume, kL * kB * kT, 1e-12 * kL * kB * kT);
  EXPECT_NEAR(p.bounds_min.z(), -kT, 1e-15);
  EXPECT_NEAR(p.bounds_max.x(), kL / 2, 1e-15);
  EXPECT_LE(p.max_panel_radius, kH / std::sqrt(2.0) * (1 + 1e-12));  // a square of side ≤ h
  EXPECT_EQ(p.inward_panels, 0);
  EXPECT_EQ(p.above_panels, 0);

  const abreast::PanelGeometry g = abreast::panel_geometry(box);
  ASSERT_EQ(g.areas.size(), p.n_panels);
  EXPECT_NEAR(g.areas.sum(), p.area, 1e-12 * p.area);
  // Normals out of the body: the bottom panels point down.
  int bottom = 0;
  for (Eigen::Index i = 0; i < g.areas.size(); ++i) {
    if (g.centroids(2, i) < -kT + 1e-12) {
      EXPECT_NEAR(g.normals(2, i), -1.0, 1e-12);
      ++bottom;
    }
  }
  EXPECT_EQ(bottom, 50 * 12);  // ceil(2.47/0.05) x ceil(0.6/0.05) bottom panels
}

TEST(ApiMesh, ReversedNormalsAreFoundAndTranslationMovesTheBounds) {
  abreast::Mesh box = abreast::make_box(1.0, 1.0, 0.5, 0.25);
  for (auto& f : box.faces) std::swap(f[1], f[3]);  // every quad reversed
  const abreast::MeshProperties p = abreast::mesh_properties(box);
  EXPECT_NEAR(p.volume, -0.5, 1e-12);
  const abreast::MeshProperties q = abreast::mesh_properties(abreast::translated(box, {1.0, 2.0, -1.0}));
  EXPECT_NEAR(q.bounds_min.x(), 0.5, 1e-15);
  EXPECT_NEAR(q.bounds_max.y(), 2.5, 1e-15);
  EXPECT_NEAR(q.bounds_min.z(), -1.5, 1e-15);
}

TEST(ApiMesh, HalfMeshExpandsToTheWholeBody) {
  const abreast::Mesh box = abreast::make_box(2.0, 1.0, 0.5, 0.25);
  abreast::Mesh half;  // the faces with centroid y > 0, recorded as symmetric about y = 0
  const abreast::PanelGeometry g = abreast::panel_geometry(box);
  half.vertices = box.vertices;
  for (std::size_t i = 0; i < box.faces.size(); ++i)
    if (g.centroids(1, static_cast<Eigen::Index>(i)) > 0) half.faces.push_back(box.faces[i]);
  half.symmetric_y0 = true;
  const abreast::Mesh whole = abreast::expanded(half);
  EXPECT_FALSE(whole.symmetric_y0);
  EXPECT_EQ(whole.faces.size(), 2 * half.faces.size());
  EXPECT_NEAR(abreast::mesh_properties(whole).volume, 1.0, 1e-12);
  EXPECT_NEAR(abreast::mesh_properties(half).volume, 1.0, 1e-12);  // of the whole body, as documented
}

TEST(ApiMesh, GdfRoundTripIsBitExact) {
  const fs::path dir = temp_dir("gdf");
  const abreast::Mesh wigley = abreast::make_wigley(3.0, 0.3, 0.1875, 0.05);
  abreast::write_mesh(wigley, dir / "w.gdf");
  const abreast::Mesh back = abreast::read_mesh(dir / "w.gdf");
  EXPECT_EQ(back.name, "w");
  ASSERT_EQ(back.faces.size(), wigley.faces.size());
  const abreast::PanelGeometry a = abreast::panel_geometry(wigley), b = abreast::panel_geometry(back);
  EXPECT_EQ((a.centroids - b.centroids).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.areas - b.areas).cwiseAbs().maxCoeff(), 0.0);
  fs::remove_all(dir);
}

TEST(ApiMesh, BadInputIsAnInputErrorAndBadIndicesInvalidArgument) {
  const fs::path dir = temp_dir("bad");
  EXPECT_EQ(message_of([&] { abreast::read_mesh(dir / "hull.xyz"); }).rfind((dir / "hull.xyz").string(), 0), 0u);
  EXPECT_NE(message_of([&] { abreast::read_mesh(dir / "hull.xyz"); }).find(".gdf"), std::string::npos);
  {
    std::ofstream(dir / "bad.gdf") << "header\n1.0 9.81\n0 0\n1\n0 0 0  1 0 0  1 1\n";
  }
  const std::string m = message_of([&] { abreast::read_mesh(dir / "bad.gdf"); });
  EXPECT_EQ(m.rfind((dir / "bad.gdf").string() + ":", 0), 0u) << m;  // FILE:LINE: ...
  abreast::Mesh broken;
  broken.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  broken.faces = {{0, 1, 7, -1}};
  EXPECT_THROW(abreast::validate_mesh(broken), std::invalid_argument);
  EXPECT_THROW(abreast::make_box(1.0, -1.0, 1.0, 0.1), std::invalid_argument);
  fs::remove_all(dir);
}

TEST(ApiHydrostatics, BoxMatchesTheClosedForms) {
  abreast::HydrostaticsOptions o;
  o.rho = 1025.0;
  o.center_of_gravity = {0.0, 0.0, 0.02};
  o.radii_of_gyration = Eigen::Vector3d(0.2, 0.7, 0.7);
  const abreast::Hydrostatics h = abreast::compute_hydrostatics(abreast::make_box(kL, kB, kT, kH), o);
  const double V = kL * kB * kT, rel = 1e-12;
  EXPECT_NEAR(h.volume, V, rel * V);
  EXPECT_NEAR(h.mass, o.rho * V, rel * o.rho * V);
  EXPECT_NEAR(h.center_of_buoyancy.z(), -kT / 2, rel);
  EXPECT_NEAR(h.waterplane_area, kL * kB, rel * kL * kB);
  EXPECT_NEAR(h.stiffness(2, 2), o.rho * o.g * kL * kB, rel * o.rho * o.g * kL * kB);
  const double gm_t = kB * kB / (12 * kT) - (0.02 + kT / 2);
  EXPECT_NEAR(h.GM_transverse, gm_t, 1e-12);
  ASSERT_TRUE(h.inertia.has_value());
  EXPECT_NEAR((*h.inertia)(3, 3), h.mass * 0.04, rel * h.mass);
  // About the COG, the restoring matrix of the public struct is the stored one (the
  // waterplane moments about the origin are rebuilt from those about F: round-off).
  const Eigen::Matrix<double, 6, 6> c = abreast::restoring_matrix(h, o.center_of_gravity);
  EXPECT_LE((c - h.stiffness).cwiseAbs().maxCoeff(), 1e-12 * h.stiffness.cwiseAbs().maxCoeff());
  EXPECT_NE(abreast::to_string(h).find("GM"), std::string::npos);
  abreast::HydrostaticsOptions bad;
  bad.rho = -1;
  EXPECT_THROW(abreast::compute_hydrostatics(abreast::make_box(kL, kB, kT, kH), bad), std::invalid_argument);
}

TEST(ApiWaves, SpectraHaveTheirSignificantHeight) {
  const abreast::Spectrum pm = abreast::pierson_moskowitz_spectrum(2.5, 10.0);
  EXPECT_NEAR(abreast::spectrum_moments(pm).significant_double_amplitude(), 2.5, 1e-10 * 2.5);
  EXPECT_NEAR(abreast::peak_frequency(pm), 2 * M_PI / 10.0, 1e-12);
  const abreast::Spectrum js = abreast::jonswap_spectrum(2.5, 10.0, 3.3);
  EXPECT_NEAR(abreast::spectrum_moments(js).significant_double_amplitude(), 2.5, 1e-9 * 2.5);
  EXPECT_EQ(abreast::spectrum_name(js), "JONSWAP");
  EXPECT_GT(abreast::spectral_density(js, 0.63), abreast::spectral_density(pm, 0.63));  // the peak enhancement
  EXPECT_EQ(abreast::spectral_density(pm, 0.0), 0.0);
  EXPECT_THROW(abreast::jonswap_spectrum(-1.0, 10.0), std::invalid_argument);
  EXPECT_THROW(abreast::jonswap_spectrum(2.5, 10.0, 0.5), std::invalid_argument);
}

TEST(ApiWaves, ResponseStatisticsOfAConstantSpectrumAreExact) {
  const double s0 = 0.3;
  const abreast::Spectrum flat = abreast::table_spectrum({1.0, 2.0}, {s0, s0});
  std::vector<double> omega;
  for (int i = 0; i <= 10; ++i) omega.push_back(1.0 + 0.1 * i);
  omega.back() = 2.0;
  const Eigen::VectorXcd h = Eigen::VectorXcd::Constant(11, std::complex<double>(0.0, 2.0));
  const abreast::ResponseStatistics r = abreast::response_statistics(omega, h, flat);
  EXPECT_NEAR(r.m0, 4 * s0, 1e-14);
  EXPECT_NEAR(r.significant_double_amplitude, 4 * std::sqrt(4 * s0), 1e-13);
  // m1 = 4 S0 (2² − 1²)/2 = 6 S0: T1 = 2π m0/m1 = 2π·4/6.
  EXPECT_NEAR(r.mean_period, 2 * M_PI * 4.0 / 6.0, 1e-13);
  const abreast::ResponseStatistics half = abreast::response_statistics(omega, h, flat, abreast::FrequencyBand{1.0, 1.5});
  EXPECT_NEAR(half.m0, 2 * s0, 1e-14);
  EXPECT_THROW(abreast::response_statistics(omega, h.head(3), flat), std::invalid_argument);
}

TEST(ApiWaves, DispersionRelation) {
  EXPECT_EQ(abreast::wave_number(2.0), 4.0 / 9.81);
  const double k = abreast::wave_number(0.8, 10.0);
  EXPECT_NEAR(9.81 * k * std::tanh(k * 10.0), 0.64, 1e-13);
  EXPECT_THROW(abreast::wave_number(1.0, -5.0), std::invalid_argument);
}

TEST(ApiMbd, ScenarioSummaryAndErrors) {
  const abreast::Scenario s = abreast::load_scenario(fs::path(ABREAST_SOURCE_DIR) / "examples/pendulum.yaml");
  EXPECT_EQ(s.body_names(), std::vector<std::string>{"rod"});
  EXPECT_EQ(s.joint_names(), std::vector<std::string>{"pivot"});
  EXPECT_DOUBLE_EQ(s.duration(), 5.0);
  EXPECT_DOUBLE_EQ(s.time_step(), 0.001);
  EXPECT_NE(s.text().find("hinge"), std::string::npos);
  const std::string m = message_of([] { abreast::parse_scenario("simulation: {duration: 1}\nbodis: []\n", "s.yaml"); });
  EXPECT_EQ(m.rfind("s.yaml:", 0), 0u) << m;
  EXPECT_EQ(message_of([] { abreast::load_scenario("/nonexistent/s.yaml"); }),
            "/nonexistent/s.yaml: cannot read the scenario file (expected a readable YAML file)");
}

// A vertical cylinder R = 1 m, T = 0.5 m, coarse (0.25 m panels), two frequencies.
const char* kCylinderCase = R"(environment: {rho: 1025.0, g: 9.81, depth: inf}
bodies:
  - name: cyl
    mesh: {cylinder: {radius: 1.0, draft: 0.5, panel_size: 0.25}}
    center_of_gravity: [0.0, 0.0, -0.1]
    radii_of_gyration: [0.6, 0.6, 0.7]
frequencies: [1.0, 2.0]
headings_deg: [0, 45]
free_surface_points: [[3.0, 0.0]]
irregular_frequency_lid: off
)";

abreast::FrequencyCase cylinder_case() {
  abreast::FrequencyCase c;
  c.rho = 1025.0;
  abreast::CaseBody b;
  b.name = "cyl";
  b.mesh = abreast::make_cylinder(1.0, 0.5, 0.25);
  b.center_of_gravity = {0.0, 0.0, -0.1};
  b.radii_of_gyration = Eigen::Vector3d(0.6, 0.6, 0.7);
  c.bodies.push_back(b);
  c.omegas = {1.0, 2.0};
  c.headings = {0.0, 45 * M_PI / 180.0};  // as the parser converts degrees
  c.free_surface_points = {{3.0, 0.0}};
  c.irregular_frequency_lid = abreast::FrequencyCase::IrregularFrequencyLid::off;
  return c;
}

TEST(ApiSolve, StructCaseEqualsTextCase) {
  std::vector<int> done;
  abreast::RunOptions o;
  o.progress = [&](int d, int total, const std::string&) {
    EXPECT_EQ(total, 2);
    done.push_back(d);
  };
  const abreast::FrequencyResults t = abreast::solve_case_text(kCylinderCase, "cyl.yaml", o);
  EXPECT_EQ(done, (std::vector<int>{0, 1, 2}));
  const abreast::FrequencyResults s = abreast::solve(cylinder_case());
  ASSERT_EQ(t.omegas, s.omegas);
  ASSERT_EQ(t.dof_names, s.dof_names);
  EXPECT_EQ(t.case_file, "cyl.yaml");
  EXPECT_EQ(t.termination, "completed");
  EXPECT_FALSE(t.summary_json.empty());
  for (std::size_t i = 0; i < t.omegas.size(); ++i) {
    EXPECT_EQ(t.added_mass[i], s.added_mass[i]);
    EXPECT_EQ(t.radiation_damping[i], s.radiation_damping[i]);
    EXPECT_EQ(t.excitation(i), s.excitation(i));
    EXPECT_EQ(t.rao[i], s.rao[i]);
    EXPECT_EQ(t.free_surface_elevation[i], s.free_surface_elevation[i]);
  }
  EXPECT_EQ(t.hydrostatic_stiffness, s.hydrostatic_stiffness);
  const Eigen::VectorXcd heave = abreast::transfer_function(t, abreast::Response::rao, 0, t.dof_index("cyl", "Heave"));
  EXPECT_EQ(heave(1), t.rao[1](0, 2));
  EXPECT_THROW(abreast::transfer_function(t, abreast::Response::rao, 2, 0), std::out_of_range);
  EXPECT_THROW((void)t.dof_index("cyl", "Sway2"), std::out_of_range);
}

TEST(ApiSolve, BadCaseValuesAreInputErrorsNamingTheMember) {
  abreast::FrequencyCase c = cylinder_case();
  c.bodies[0].mass = -1.0;
  EXPECT_EQ(message_of([&] { abreast::solve(c); }),
            "<case>: bodies[0] 'cyl': mass = -1 kg (expected a positive mass, or none for the displaced mass)");
  c = cylinder_case();
  c.bodies.push_back(c.bodies[0]);
  EXPECT_EQ(message_of([&] { abreast::solve(c); }),
            "<case>: bodies[1] 'cyl': body name 'cyl' used twice (expected unique body names)");
  c = cylinder_case();
  c.omegas = {1.0, -2.0};
  EXPECT_EQ(message_of([&] { abreast::solve(c); }), "<case>: frequency -2 rad/s (expected a frequency >= 0 (or inf))");
  c = cylinder_case();
  c.bodies[0].external_stiffness = Eigen::MatrixXd::Zero(3, 3);
  EXPECT_EQ(message_of([&] { abreast::solve(c); }),
            "<case>: bodies[0] 'cyl': external_stiffness is 3 x 3 (expected a 6 x 6 matrix, or an empty one)");
  c = cylinder_case();
  c.free_surface_points = {{0.2, 0.0}};  // inside the waterplane
  EXPECT_NE(message_of([&] { abreast::solve(c); }).find("lies inside the waterplane of body 'cyl'"), std::string::npos);
  c = cylinder_case();
  c.bodies[0].mesh.faces[0][1] = 100000;
  EXPECT_THROW(abreast::solve(c), std::invalid_argument);
  const std::string m = message_of([] { abreast::solve_case_text("bodies: []\nfrequencies: [1]\nheadings_deg: [0]\n", "t.yaml"); });
  EXPECT_EQ(m.rfind("t.yaml:1:", 0), 0u) << m;
  abreast::RunOptions o;
  o.max_wall_time_s = 0.0;
  EXPECT_THROW(abreast::solve(cylinder_case(), o), std::invalid_argument);
}

TEST(ApiMbd, PendulumRunEqualsTheCommandsFile) {
  const fs::path dir = temp_dir("sim");
  const fs::path scenario = fs::path(ABREAST_SOURCE_DIR) / "examples/pendulum.yaml";
  int reports = 0;
  abreast::RunOptions o;
  o.progress = [&](int, int, const std::string&) { ++reports; };
  const abreast::SimulationResults r = abreast::run_simulation(abreast::load_scenario(scenario), o);
  EXPECT_GT(reports, 10);
  ASSERT_EQ(r.time.size(), 501);  // 5 s every 0.01 s, and t = 0
  EXPECT_NEAR(r.time(500), 5.0, 1e-12);
  EXPECT_EQ(r.termination, "completed");
  ASSERT_EQ(r.position.size(), 1u);
  const Eigen::VectorXd radius = r.position[0].rowwise().norm();
  EXPECT_LE((radius.array() - 0.5).abs().maxCoeff(), 1e-8);  // measured 1.6e-9 m over the 5 s
  EXPECT_GT(r.constraint_violation_max, 0.0);
  EXPECT_LT(r.constraint_violation_max, 1e-8);  // measured 5.9e-10 m
  // No water: the floating part is empty; the budget is there (no force elements: zero power).
  EXPECT_TRUE(r.motion.empty() && r.excitation_force.empty() && r.viscous_force.empty());
  EXPECT_EQ(r.points.rows(), 0);
  EXPECT_EQ(r.wave_elevation.size(), 0);
  EXPECT_EQ(r.floating.n_bodies, 0);
  EXPECT_TRUE(r.floating.dofs.empty() && r.floating.retardation_kernel.empty());
  EXPECT_TRUE(r.force_elements.empty());
  ASSERT_EQ(r.power_non_conservative.size(), r.time.size());
  EXPECT_EQ(r.power_non_conservative.cwiseAbs().maxCoeff(), 0.0);
  abreast::write_simulation(r, dir / "api.nc");
  const abreast::test::CommandResult cli =
      abreast::test::run_abreast("simulate '" + scenario.string() + "' -o cli.nc --quiet", dir);
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  // Every variable (the element budget included) and attribute but the run's timings.
  abreast::test::expect_same_file(dir / "api.nc", dir / "cli.nc", {"wall_time_s", "summary"});
  EXPECT_THROW(abreast::run_simulation(abreast::Scenario{}), std::invalid_argument);
  fs::remove_all(dir);
}

TEST(ApiResults, WriteChecksSizesAndReadNamesTheFile) {
  abreast::FrequencyResults r;
  r.body_names = {"a"};
  r.dof_names = {"a__Surge"};  // 1 name for 6 DOFs
  EXPECT_THROW(abreast::write_results(r, "/tmp/never_written.nc"), std::invalid_argument);
  EXPECT_FALSE(fs::exists("/tmp/never_written.nc"));
  const std::string m = message_of([] { abreast::read_results("/nonexistent/r.nc"); });
  EXPECT_EQ(m.rfind("/nonexistent/r.nc", 0), 0u) << m;
}

TEST(ApiError, InputErrorIsOneLine) {
  const abreast::InputError e("case.yaml:12", "unknown key 'drat'", "one of: draft");
  EXPECT_STREQ(e.what(), "case.yaml:12: unknown key 'drat' (expected one of: draft)");
  EXPECT_EQ(e.where(), "case.yaml:12");
  EXPECT_EQ(e.problem(), "unknown key 'drat'");
  EXPECT_EQ(e.expected(), "one of: draft");
  EXPECT_FALSE(abreast::version().empty());
}

}  // namespace
