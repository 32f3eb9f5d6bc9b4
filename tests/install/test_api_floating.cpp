// The public API (include/abreast/mbd.hpp) on a floating barge (issue 11): run_simulation
// carries what `abreast simulate` writes, and write_simulation writes it back as the command
// does. The scenario: the barge of tests/timedomain/data/td_barge.yaml (the database the
// ctest fixture `timedomain_databases` writes) in a regular wave (a = 1 cm, ω = 6 rad/s,
// β = 45°, 0.5 s ramp), state-space radiation, linear and quadratic viscous damping, a linear
// spring element, two wave gauges; 2 s of 10 ms steps (41 records). Checks:
//  - the file from run_simulation + write_simulation equals the command's: every variable
//    bit for bit (dims, types, attributes) and every global attribute but the run's timings
//    (wall_time_s, the summary JSON): the same serial set-up and stepper in both programs;
//  - the results' matrices are the file's variables in the documented layout, read back
//    with the netCDF C library by explicit index (motion and the force components (time,
//    body, dof); element_* (time, force_element); wave_elevation (time, point);
//    added_mass_infinite (radiating_dof, influenced_dof) and retardation_kernel
//    (kernel_time, radiating_dof, influenced_dof) hold A(i, j) and K_k(i, j) at [j][i]);
//  - identities independent of the file: motion's translation = position − position(0)
//    (the same subtraction, exact); the gauges' η = r(t) a cos(ωt − k(x cos β + y sin β)),
//    k = ω²/g (deep water) and r the ramp ½(1 − cos πt/T) (1e-15 m: round-off of cos at
//    arguments below 20 rad, ~4e-15 rad, times a = 0.01 m; measured 1.7e-18 m); at t = 0 the
//    hydrostatic heave force is the buoyancy at rest m g = ρ g L B T (1e-12 relative: the
//    box mesh's volume is exact to round-off; measured 1e-14) and the excitation and
//    radiation forces are zero (ramp r(0) = 0, no velocity: exact); after the ramp the
//    excitation is a Re{F(ω, β) e^{−iωt}} with F of the database at its node ω = 6 rad/s
//    (1e-12 of a max|F|: the phase-referenced interpolation at a node is F to round-off;
//    measured 2.1e-14 N); power_conservative = the row sums of
//    element_power_conservative (1e-12 of the largest |P|: summation order only);
//  - write_simulation refuses a floating part given in part (std::invalid_argument).
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "abreast/abreast.hpp"
#include "cli/run_command.hpp"
#include "install/netcdf_compare.hpp"

namespace {

namespace fs = std::filesystem;

constexpr double kAmplitude = 0.01, kOmega = 6.0, kHeadingDeg = 45.0, kRamp = 0.5, kG = 9.81, kRho = 1000.0;
constexpr double kLength = 2.47, kBeam = 0.6, kDraft = 0.1;  // tests/timedomain/data/td_barge.yaml
const double kGauges[2][2] = {{0.0, 0.0}, {0.5, 1.0}};

std::string scenario_text() {
  const std::string db = (fs::path(ABREAST_TD_DATABASES) / "td_barge.nc").string();
  return "simulation: {duration: 2.0, time_step: 0.01, output_step: 0.05}\n"
         "hydrodynamics: {database: '" + db + "', radiation: state_space}\n"
         "bodies:\n"
         "  - name: barge\n"
         "    hydrodynamic_body: barge\n"
         "    viscous_damping:\n"
         "      linear: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],\n"
         "               [0, 0, 0, 10, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 70]]\n"
         "      quadratic: [[0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],\n"
         "                  [0, 0, 0, 5, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0]]\n"
         "forces:\n"
         "  - {type: linear, name: mooring, bodies: [barge],\n"
         "     stiffness: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],\n"
         "                 [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 75]]}\n"
         "waves: {type: regular, amplitude: 0.01, omega: 6.0, heading_deg: 45, ramp: 0.5}\n"
         "output_points: [[0.0, 0.0], [0.5, 1.0]]\n";
}

// gtest_discover_tests runs each test in its own process: one run per process, its
// folder removed at exit.
struct FloatingRun {
  fs::path dir = fs::temp_directory_path() / ("abreast_test_api_floating_" + std::to_string(::getpid()));
  fs::path scenario = dir / "barge.yaml";
  abreast::SimulationResults r;
  FloatingRun() {
    fs::create_directories(dir);
    std::ofstream(scenario) << scenario_text();
    r = abreast::run_simulation(abreast::load_scenario(scenario));
  }
  FloatingRun(const FloatingRun&) = delete;
  FloatingRun& operator=(const FloatingRun&) = delete;
  ~FloatingRun() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

const FloatingRun& run() {
  static const FloatingRun once;
  return once;
}

// The API's file api.nc (write_simulation of the results) and the command's cli.nc, in run().dir.
const fs::path& files() {
  static const fs::path dir = [] {
    const FloatingRun& x = run();
    abreast::write_simulation(x.r, x.dir / "api.nc");
    const abreast::test::CommandResult cli =
        abreast::test::run_abreast("simulate '" + x.scenario.string() + "' -o cli.nc --quiet", x.dir);
    EXPECT_EQ(cli.exit_code, 0) << cli.err;
    return x.dir;
  }();
  return dir;
}

TEST(ApiFloating, FileFromTheResultsEqualsTheCommandsFile) {
  const fs::path& dir = files();
  ASSERT_TRUE(fs::exists(dir / "cli.nc"));
  abreast::test::expect_same_file(dir / "api.nc", dir / "cli.nc", {"wall_time_s", "summary"});
  // The floating variables are there (not two files equally without them).
  const abreast::test::NcReader f(dir / "cli.nc");
  for (const char* v : {"motion", "excitation_force", "radiation_force", "hydrostatic_force", "drift_force",
                        "viscous_force", "wave_elevation", "point_x", "added_mass_infinite", "retardation_kernel",
                        "kernel_time", "element_force", "power_non_conservative"})
    EXPECT_GE(f.var(v), 0) << v;
}

TEST(ApiFloating, ResultsAreTheFilesVariablesInTheDocumentedLayout) {
  const abreast::SimulationResults& r = run().r;
  const abreast::test::NcReader f(files() / "cli.nc");
  const auto nt = static_cast<std::size_t>(r.time.size());
  ASSERT_EQ(nt, 41u);  // 2 s every 0.05 s and t = 0
  ASSERT_EQ(r.bodies, std::vector<std::string>{"barge"});
  const std::vector<abreast::SimulationResults::Dof6>* comps[] = {
      &r.motion, &r.excitation_force, &r.radiation_force, &r.hydrostatic_force, &r.drift_force, &r.viscous_force};
  const char* names[] = {"motion", "excitation_force", "radiation_force", "hydrostatic_force", "drift_force",
                         "viscous_force"};
  for (int c = 0; c < 6; ++c) {
    ASSERT_EQ(comps[c]->size(), 1u) << names[c];
    ASSERT_EQ(static_cast<std::size_t>((*comps[c])[0].rows()), nt) << names[c];
    const std::vector<double> v = f.doubles(names[c]);  // (time, body, dof)
    ASSERT_EQ(v.size(), nt * 6) << names[c];
    for (std::size_t t = 0; t < nt; ++t)
      for (int d = 0; d < 6; ++d) ASSERT_EQ((*comps[c])[0](static_cast<Eigen::Index>(t), d), v[t * 6 + d]) << names[c];
  }
  EXPECT_EQ(f.strings("dof"), (std::vector<std::string>{"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"}));

  const std::vector<std::string> fe = f.strings("force_element");
  ASSERT_EQ(r.force_elements, fe);
  ASSERT_FALSE(fe.empty());
  const std::size_t ne = fe.size();
  const Eigen::MatrixXd* el[] = {&r.element_force, &r.element_energy, &r.element_power_conservative,
                                 &r.element_power_non_conservative};
  const char* el_names[] = {"element_force", "element_energy", "element_power_conservative",
                            "element_power_non_conservative"};
  for (int c = 0; c < 4; ++c) {
    const std::vector<double> v = f.doubles(el_names[c]);  // (time, force_element)
    ASSERT_EQ(el[c]->rows(), r.time.size()) << el_names[c];
    ASSERT_EQ(static_cast<std::size_t>(el[c]->cols()), ne) << el_names[c];
    for (std::size_t t = 0; t < nt; ++t)
      for (std::size_t e = 0; e < ne; ++e)
        ASSERT_EQ((*el[c])(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(e)), v[t * ne + e]) << el_names[c];
  }

  const std::vector<double> eta = f.doubles("wave_elevation"), px = f.doubles("point_x"), py = f.doubles("point_y");
  ASSERT_EQ(r.points.rows(), 2);
  ASSERT_EQ(r.wave_elevation.rows(), r.time.size());
  ASSERT_EQ(r.wave_elevation.cols(), 2);
  for (int p = 0; p < 2; ++p) {
    EXPECT_EQ(r.points(p, 0), px[static_cast<std::size_t>(p)]);
    EXPECT_EQ(r.points(p, 1), py[static_cast<std::size_t>(p)]);
    for (std::size_t t = 0; t < nt; ++t) ASSERT_EQ(r.wave_elevation(static_cast<Eigen::Index>(t), p), eta[t * 2 + static_cast<std::size_t>(p)]);
  }

  const abreast::FloatingSetup& s = r.floating;
  ASSERT_EQ(s.n_bodies, 1);
  ASSERT_EQ(s.dofs, f.strings("influenced_dof"));
  EXPECT_EQ(s.dofs, (std::vector<std::string>{"barge__Surge", "barge__Sway", "barge__Heave", "barge__Roll",
                                              "barge__Pitch", "barge__Yaw"}));
  const std::vector<double> a = f.doubles("added_mass_infinite");  // (radiating j, influenced i)
  ASSERT_EQ(s.added_mass_infinite.rows(), 6);
  ASSERT_EQ(s.added_mass_infinite.cols(), 6);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) EXPECT_EQ(s.added_mass_infinite(i, j), a[static_cast<std::size_t>(6 * j + i)]);
  const std::vector<double> kt = f.doubles("kernel_time"), k = f.doubles("retardation_kernel");
  ASSERT_EQ(static_cast<std::size_t>(s.kernel_time.size()), kt.size());
  ASSERT_EQ(s.retardation_kernel.size(), kt.size());
  ASSERT_GT(kt.size(), 100u);
  for (std::size_t n = 0; n < kt.size(); ++n) {
    EXPECT_EQ(s.kernel_time[static_cast<Eigen::Index>(n)], kt[n]);
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) ASSERT_EQ(s.retardation_kernel[n](i, j), k[36 * n + static_cast<std::size_t>(6 * j + i)]);
  }
  EXPECT_DOUBLE_EQ(s.kernel_time[1], 0.01);  // sampled at the engine's step
  // The attributes the file carries and the summary's fields.
  EXPECT_EQ(f.attribute(NC_GLOBAL, "added_mass_infinite_source").find(s.added_mass_infinite_source) != std::string::npos, true);
  EXPECT_EQ(s.radiation, "state_space");
  EXPECT_GT(s.state_space_states, 0);
  EXPECT_EQ(s.wave_components, 1);
  EXPECT_DOUBLE_EQ(s.wave_variance, kAmplitude * kAmplitude / 2);
  EXPECT_DOUBLE_EQ(s.kernel_memory, s.kernel_time[s.kernel_time.size() - 1]);
  EXPECT_NE(r.summary_json.find("\"n_floating_bodies\": 1"), std::string::npos) << r.summary_json;
}

TEST(ApiFloating, MotionGaugesAndForcesMeetTheirIdentities) {
  const abreast::SimulationResults& r = run().r;
  const Eigen::Index nt = r.time.size();
  ASSERT_EQ(r.motion.size(), 1u);
  for (Eigen::Index t = 0; t < nt; ++t)
    for (int d = 0; d < 3; ++d) EXPECT_EQ(r.motion[0](t, d), r.position[0](t, d) - r.position[0](0, d));
  EXPECT_EQ(r.motion[0].row(0).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(r.motion[0].col(2).cwiseAbs().maxCoeff(), 1e-4);  // the wave moves it (heave amplitude ~ a)

  const double k = kOmega * kOmega / kG, beta = kHeadingDeg * std::numbers::pi / 180;
  ASSERT_EQ(r.points.rows(), 2);
  for (int p = 0; p < 2; ++p) {
    EXPECT_EQ(r.points(p, 0), kGauges[p][0]);
    EXPECT_EQ(r.points(p, 1), kGauges[p][1]);
    for (Eigen::Index n = 0; n < nt; ++n) {
      const double t = r.time[n];
      const double ramp = t >= kRamp ? 1.0 : 0.5 * (1 - std::cos(std::numbers::pi * t / kRamp));
      const double expected =
          ramp * kAmplitude * std::cos(kOmega * t - k * (kGauges[p][0] * std::cos(beta) + kGauges[p][1] * std::sin(beta)));
      EXPECT_NEAR(r.wave_elevation(n, p), expected, 1e-15) << "gauge " << p << " t " << t;
    }
  }

  const double mg = kRho * kG * kLength * kBeam * kDraft;
  EXPECT_NEAR(r.hydrostatic_force[0](0, 2), mg, 1e-12 * mg);
  for (int d = 0; d < 6; ++d) {
    EXPECT_EQ(r.excitation_force[0](0, d), 0.0) << d;
    EXPECT_EQ(r.radiation_force[0](0, d), 0.0) << d;
  }
  // After the ramp the excitation is a Re{F(ω, β) e^{−iωt}} with F = Froude–Krylov +
  // diffraction of the database (read through the public API) at its node ω = 6 rad/s,
  // β = 45° (the barge's COG at the origin: the phase reference changes nothing).
  const abreast::FrequencyResults db = abreast::read_results(fs::path(ABREAST_TD_DATABASES) / "td_barge.nc");
  std::size_t w = 0, h = 0;
  for (std::size_t i = 0; i < db.omegas.size(); ++i)
    if (std::abs(db.omegas[i] - kOmega) < std::abs(db.omegas[w] - kOmega)) w = i;
  for (std::size_t i = 0; i < db.headings.size(); ++i)
    if (std::abs(db.headings[i] - beta) < std::abs(db.headings[h] - beta)) h = i;
  ASSERT_NEAR(db.omegas[w], kOmega, 1e-12);
  ASSERT_NEAR(db.headings[h], beta, 1e-12);
  const Eigen::VectorXcd F = (db.froude_krylov[w].row(static_cast<Eigen::Index>(h)) +
                              db.diffraction[w].row(static_cast<Eigen::Index>(h))).transpose();
  ASSERT_EQ(F.size(), 6);
  const double f_scale = kAmplitude * F.cwiseAbs().maxCoeff();
  int after_ramp = 0;
  for (Eigen::Index n = 0; n < nt; ++n) {
    const double t = r.time[n];
    if (t < kRamp) continue;
    ++after_ramp;
    for (int d = 0; d < 6; ++d)
      EXPECT_NEAR(r.excitation_force[0](n, d), kAmplitude * (F[d] * std::polar(1.0, -kOmega * t)).real(), 1e-12 * f_scale)
          << "dof " << d << " t " << t;
  }
  EXPECT_EQ(after_ramp, 31);  // 0.5 ... 2 s every 0.05 s
  EXPECT_GT(r.radiation_force[0].col(2).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(r.viscous_force[0].col(3).cwiseAbs().maxCoeff(), 0.0);  // roll damping acts

  ASSERT_EQ(r.power_conservative.size(), nt);
  const double scale = std::max(r.element_power_conservative.cwiseAbs().maxCoeff(), 1e-300);
  for (Eigen::Index n = 0; n < nt; ++n) {
    EXPECT_NEAR(r.power_conservative[n], r.element_power_conservative.row(n).sum(), 1e-12 * scale);
    EXPECT_NEAR(r.power_non_conservative[n], r.element_power_non_conservative.row(n).sum(),
                1e-12 * std::max(r.element_power_non_conservative.cwiseAbs().maxCoeff(), 1e-300));
  }
}

std::string invalid_argument_of(const abreast::SimulationResults& r, const fs::path& p) {
  try {
    abreast::write_simulation(r, p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

TEST(ApiFloating, WriteRefusesAFloatingPartGivenInPart) {
  const FloatingRun& x = run();
  const fs::path out = x.dir / "bad.nc";
  abreast::SimulationResults r = x.r;
  r.motion.clear();
  EXPECT_NE(invalid_argument_of(r, out).find("excitation_force given without motion"), std::string::npos);
  r = x.r;
  r.wave_elevation.conservativeResize(r.wave_elevation.rows(), 1);
  EXPECT_NE(invalid_argument_of(r, out).find("wave_elevation is 41 × 1 for 41 times × 2 items"), std::string::npos);
  r = x.r;
  r.floating.kernel_time[3] += 1e-6;
  EXPECT_NE(invalid_argument_of(r, out).find("floating.kernel_time[3]"), std::string::npos);
  r = x.r;
  r.floating.added_mass_infinite.resize(5, 5);
  EXPECT_NE(invalid_argument_of(r, out).find("floating.added_mass_infinite is 5 × 5 for 6 DOFs"), std::string::npos);
  r = x.r;
  r.element_energy.resize(0, 0);
  EXPECT_NE(invalid_argument_of(r, out).find("element_energy is 0 × 0"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
