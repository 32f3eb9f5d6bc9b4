// Checkpoints of a floating body (issue 11, "Long runs"): the barge of the timedomain
// fixture (td_barge.nc, tests/timedomain/data/td_barge.yaml) free in an irregular JONSWAP sea
// (40 components, 2-10 rad/s, heading 45°), with linear and quadratic viscous damping, an
// external spring and a wave gauge, run 500 steps of 20 ms straight and interrupted after
// its checkpoint at step 300 (the steps after it lost, as in a killed job) then resumed:
// every series of the record — motion, each hydrodynamic force component, wave elevation,
// energies — equal bit for bit (tolerance zero: see test_checkpoint.cpp), with the radiation
// memory by direct convolution (its circular history) and by state space (its states). The
// element state that matters is then exercised: the memory's history, the velocities the
// radiation, viscous and antisymmetric-added-mass elements keep from the last step.
// Also: an in-memory restart (Simulator::data / set_data, which copies the elements) and a
// round trip through mbd::save_data / load_data continue bit for bit; a changed database
// file (same scenario text) is refused.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "io/dataset.hpp"
#include "io/scenario_yaml.hpp"
#include "mbd/simulator.hpp"
#include "study/checkpoint_support.hpp"
#include "study/simulation_study.hpp"
#include "cli/run_command.hpp"

namespace {

namespace io = abreast::io;
namespace mbd = abreast::mbd;
namespace study = abreast::study;
using abreast::test::expect_records_identical;
using abreast::test::ScratchDir;
using ::testing::HasSubstr;

std::filesystem::path database() { return std::filesystem::path(ABREAST_TD_DATABASES) / "td_barge.nc"; }

std::string barge_scenario(const std::string& radiation, const std::filesystem::path& db) {
  return "simulation: {duration: 10.0, time_step: 0.02, output_step: 0.02}\n"
         "hydrodynamics: {database: '" + db.string() + "', radiation: " + radiation + "}\n"
         "bodies:\n"
         "  - name: barge\n"
         "    hydrodynamic_body: barge\n"
         "    viscous_damping:\n"
         "      linear: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],\n"
         "               [0, 0, 0, 10, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 70]]\n"
         "      quadratic: [[0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],\n"
         "                  [0, 0, 0, 2, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0]]\n"
         "forces:\n"
         "  - {type: linear, name: mooring, bodies: [barge],\n"
         "     stiffness: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],\n"
         "                 [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 75]]}\n"
         "waves: {type: irregular, spectrum: {type: jonswap, hs: 0.03, tp: 1.3, gamma: 3.3}, components: 40,\n"
         "        seed: 11, band: [2.0, 10.0], heading_deg: 45, ramp: 2.0}\n"
         "output_points: [[0.0, 0.0], [1.5, 0.5]]\n";
}

// Parsed once per radiation method (the state-space fit is the costly part of the set-up).
const io::Scenario& scenario(const std::string& radiation) {
  static std::map<std::string, io::Scenario> cache;
  auto it = cache.find(radiation);
  if (it == cache.end()) it = cache.emplace(radiation, io::parse_scenario(barge_scenario(radiation, database()), "barge.yaml")).first;
  return it->second;
}

class FloatingCheckpoint : public ::testing::TestWithParam<std::string> {};

TEST_P(FloatingCheckpoint, BargeInIrregularWavesResumedEqualsUnbroken) {
  ASSERT_TRUE(std::filesystem::exists(database())) << "fixture TimeDomain.SolveDatabases not run";
  ScratchDir dir("ckpt_floating_" + GetParam());
  const io::Scenario& sc = scenario(GetParam());
  // Every element whose state a step changes is in the model.
  std::set<std::string> types;
  for (const auto& e : sc.model.elements) types.insert(e->type());
  for (const char* t : {"radiation", "viscous_damping", "added_mass_antisymmetric", "wave_excitation", "hydrostatic"})
    EXPECT_EQ(types.count(t), 1u) << t;
  const study::SimulationResult straight = study::run_simulation(sc);
  ASSERT_EQ(straight.summary.simulation.n_steps, 500);

  study::SimulationOptions o;
  o.checkpoint_path = (dir.path / "barge.ckpt.nc").string();
  o.checkpoint_every = 2.0;  // steps 100, 200, 300
  ASSERT_TRUE(abreast::test::run_until_killed(sc, o, 350));
  io::SimulationRecord rec(sc.model);
  ASSERT_EQ(io::read_checkpoint(o.checkpoint_path, rec).steps, 300);

  study::SimulationOptions r;
  r.resume_from = o.checkpoint_path;
  const study::SimulationResult resumed = study::run_simulation(sc, r);
  expect_records_identical(straight.record, resumed.record, 501);
  EXPECT_EQ(resumed.summary.simulation.energy_drift_max, straight.summary.simulation.energy_drift_max);

  // The run is not trivial: the sea moves the barge and the memory force is not zero at the
  // checkpoint's time (so the history had to be carried over).
  const auto& x = straight.record;
  double heave = 0, radiation = 0, eta = 0;
  for (std::size_t k = 0; k < x.time.size(); ++k) {
    heave = std::max(heave, std::abs(x.motion[6 * k + 2]));
    eta = std::max(eta, std::abs(x.wave_elevation[2 * k]));
  }
  for (int d = 0; d < 6; ++d) radiation = std::max(radiation, std::abs(x.radiation_force[6 * 300 + d]));
  EXPECT_GT(heave, 1e-3);     // m, of a sea with Hs = 3 cm
  EXPECT_GT(eta, 5e-3);       // m
  EXPECT_GT(radiation, 1e-2);  // N at t = 6 s
}

INSTANTIATE_TEST_SUITE_P(Radiation, FloatingCheckpoint, ::testing::Values("convolution", "state_space"));

// A run that started from a static equilibrium and is resumed does not relax again: its
// summary still says how the equilibrium ended (the equilibrium_* keys) and keeps its
// warning — here a relaxation cut short by max_time (0.1 s, shorter than its hold_time), so
// it warns that the run starts from a state not at rest.
TEST(FloatingCheckpointEquilibrium, ResumedRunKeepsTheEquilibriumReportAndWarning) {
  ASSERT_TRUE(std::filesystem::exists(database())) << "fixture TimeDomain.SolveDatabases not run";
  ScratchDir dir("ckpt_floating_equilibrium");
  std::string text = barge_scenario("convolution", database());
  const std::string head = "simulation: {duration: 10.0, time_step: 0.02, output_step: 0.02}";
  ASSERT_EQ(text.rfind(head, 0), 0u);
  text.replace(0, head.size(),
               "simulation: {duration: 2.0, time_step: 0.02, output_step: 0.02,\n"
               "             equilibrium: {tolerance: 1.0e-12, hold_time: 1.0, max_time: 0.1, damping_time: 1.0}}");
  const io::Scenario sc = io::parse_scenario(text, "barge.yaml");
  const study::SimulationResult straight = study::run_simulation(sc);
  const auto has_warning = [](const study::SimulationResult& res) {
    for (const auto& w : res.summary.warnings)
      if (w.find("the equilibrium had not settled") != std::string::npos) return true;
    return false;
  };
  ASSERT_TRUE(straight.summary.simulation.equilibrium);
  ASSERT_TRUE(has_warning(straight));
  EXPECT_EQ(straight.summary.simulation.equilibrium_steps, 5);

  study::SimulationOptions o;
  o.checkpoint_path = (dir.path / "barge_eq.ckpt.nc").string();
  o.checkpoint_every = 1.0;  // step 50
  ASSERT_TRUE(abreast::test::run_until_killed(sc, o, 70));
  study::SimulationOptions r;
  r.resume_from = o.checkpoint_path;
  const study::SimulationResult resumed = study::run_simulation(sc, r);
  expect_records_identical(straight.record, resumed.record, 101);
  const auto& a = straight.summary.simulation;
  const auto& b = resumed.summary.simulation;
  EXPECT_TRUE(b.equilibrium);
  EXPECT_EQ(b.equilibrium_steps, a.equilibrium_steps);
  EXPECT_EQ(b.equilibrium_time, a.equilibrium_time);
  EXPECT_EQ(b.equilibrium_speed, a.equilibrium_speed);
  EXPECT_EQ(b.equilibrium_acceleration, a.equilibrium_acceleration);
  EXPECT_EQ(b.equilibrium_pretension_iterations, a.equilibrium_pretension_iterations);
  EXPECT_TRUE(has_warning(resumed));
  std::size_t n = 0;
  for (const auto& w : resumed.summary.warnings) n += w.find("the equilibrium had not settled") != std::string::npos;
  EXPECT_EQ(n, 1u);  // once, not repeated by the resume
}

// The simulator's data copied in memory (set_data clones the elements, their state with
// them) and through the flat form (save_data / load_data into a fresh simulator): 100 more
// steps equal those of the run never interrupted.
TEST(FloatingCheckpointData, InMemoryAndFlatRestartsContinueBitForBit) {
  ASSERT_TRUE(std::filesystem::exists(database())) << "fixture TimeDomain.SolveDatabases not run";
  for (const std::string radiation : {"convolution", "state_space"}) {
    SCOPED_TRACE(radiation);
    const io::Scenario& sc = scenario(radiation);
    mbd::Simulator sim(sc.model, sc.options);
    for (int k = 0; k < 200; ++k) sim.step();
    const mbd::SimulationData saved = sim.data();
    const std::vector<double> flat = mbd::save_data(saved);
    auto run = [](mbd::Simulator& s) {
      std::vector<double> out;
      for (int k = 0; k < 100; ++k) {
        s.step();
        const std::vector<double> d = mbd::save_data(s.data());
        out.insert(out.end(), d.begin(), d.end());
      }
      return out;
    };
    const std::vector<double> first = run(sim);
    sim.set_data(saved);
    const std::vector<double> again = run(sim);
    mbd::Simulator fresh(sc.model, sc.options);
    mbd::SimulationData d = fresh.data();
    mbd::load_data(flat, d);
    fresh.set_data(d);
    const std::vector<double> loaded = run(fresh);
    EXPECT_EQ(abreast::test::bit_differences(first, again), 0);
    EXPECT_EQ(abreast::test::bit_differences(first, loaded), 0);
    // Data of another model: the flat form is refused.
    mbd::Model other = sc.model;
    other.elements.pop_back();
    mbd::Simulator o(other, sc.options);
    mbd::SimulationData od = o.data();
    EXPECT_THROW(mbd::load_data(flat, od), std::invalid_argument);
  }
}

// The same scenario text on a database file whose contents changed is refused.
TEST(FloatingCheckpointData, ChangedDatabaseIsRefused) {
  ASSERT_TRUE(std::filesystem::exists(database())) << "fixture TimeDomain.SolveDatabases not run";
  ScratchDir dir("ckpt_floating_db");
  const auto db = dir.path / "barge.nc";
  std::filesystem::copy_file(database(), db);
  const std::string text = barge_scenario("convolution", db);
  const io::Scenario sc = io::parse_scenario(text, "barge.yaml");
  study::SimulationOptions o;
  o.checkpoint_path = (dir.path / "barge.ckpt.nc").string();
  o.max_wall_time_s = 1e-9;  // one step, then the checkpoint
  ASSERT_EQ(study::run_simulation(sc, o).summary.termination, study::Termination::wall_time_limit);
  io::Dataset d = io::read_netcdf(db);
  d.radiation_damping[3] *= 1.001;  // B at the 4th frequency, 0.1 % more
  io::write_netcdf(d, db);
  study::SimulationOptions r;
  r.resume_from = o.checkpoint_path;
  try {
    study::run_simulation(io::parse_scenario(text, "barge.yaml"), r);
    FAIL() << "resumed on a changed database";
  } catch (const abreast::InputError& e) {
    EXPECT_EQ(e.where(), "barge.yaml");
    EXPECT_THAT(e.problem(), HasSubstr("the hydrodynamic database"));
    EXPECT_THAT(e.problem(), HasSubstr("differs from the one checkpoint"));
  }
}

}  // namespace
