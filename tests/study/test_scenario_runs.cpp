// Runs of a scenario file (issue 14, the reference job; src/study/scenario_runs.hpp,
// io/yaml_util.hpp overrides):
//  - --set: a dotted key replaces a value or adds a leaf to an existing map, list items by
//    index; a path that is not in the file is refused naming the argument; a bad overridden
//    value is located at "--set KEY"; the overrides are part of the scenario text a checkpoint
//    checks; `abreast solve --set` on a case likewise.
//  - hydrodynamics.case: the first run builds the database (the same coefficients as
//    `abreast solve` on the case), the second reuses it (the file is untouched and the log says
//    so), one frequency more rebuilds it; a damaged or unrelated file is refused and left alone.
//  - --sweep: a 2 × 2 sweep writes four runs, each bit for bit the single run with the same
//    --set, and a table whose rows are the statistics of those files (max compared exactly with
//    the file's series, std with a two-pass sum to 1e-12); deleting a run file and running the
//    sweep again recomputes that run only and writes the same table, byte for byte.
//  - a sweep over the waves of a scenario with simulation.equilibrium relaxes once: the runs
//    after the first start from its rest state (the log says so), and each run file is bit for
//    bit the single run that relaxes itself; equilibrium_identity ignores the waves section
//    and nothing else (a changed force is another identity).
// The case is the examples' barge at a 0.2 m panel size (66 panels) and 13 frequencies (the
// frequency study takes about 0.2 s); the runs are 4 s of 0.01 s steps.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli/run_command.hpp"
#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "io/dataset.hpp"
#include "io/netcdf_file.hpp"
#include "io/scenario_yaml.hpp"
#include "io/simulation_output.hpp"
#include "io/yaml_util.hpp"
#include "study/scenario_runs.hpp"

using abreast::InputError;
using abreast::test::run_abreast;
using abreast::test::ScratchDir;
using abreast::test::slurp;
using ::testing::HasSubstr;
namespace io = abreast::io;
namespace study = abreast::study;

namespace {

const char* kCase = R"(environment: {rho: 1000.0, g: 9.81, depth: inf}
bodies:
  - name: barge
    mesh: {box: {length: 2.4, beam: 0.6, draft: 0.1, panel_size: 0.2}}
    position: [0.0, 0.0, 0.0]
    center_of_gravity: [0.0, 0.0, 0.0]
    mass: displaced
    radii_of_gyration: [0.2, 0.7, 0.7]
frequencies: {start: 1.0, stop: 12.0, step: 1.0, include: [inf]}
headings_deg: [0, 45, 90, 135, 180]
irregular_frequency_lid: off
)";

const char* kScenario = R"(simulation: {duration: 4.0, time_step: 0.01, output_step: 0.05}
hydrodynamics: {case: case.yaml, database: cache.nc, radiation: convolution}
bodies:
  - name: barge
    hydrodynamic_body: barge
forces:
  - {type: linear, name: soft_mooring, bodies: [barge],
     stiffness: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
                 [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 75]]}
waves:
  type: irregular
  spectrum: {type: jonswap, hs: 0.03, tp: 1.0, gamma: 3.3}
  components: 30
  seed: 1
  heading_deg: 45
  ramp: 1.0
)";

// A rigid pendulum (no water): the override and identity tests need no database.
const char* kPendulum = R"(simulation: {duration: 0.5, time_step: 0.001, output_step: 0.01}
bodies:
  - name: rod
    mass: 2.0
    inertia: [0.1667, 0.1667, 0.001]
    position: [-0.4330127, 0.0, -0.25]
    euler_deg: [0, 60, 0]
joints:
  - {name: pivot, type: hinge, body1: ground, body2: rod, point: [0, 0, 0], axis: [0, 1, 0]}
)";

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// `abreast simulate scen.yaml` in dir as the single run `single_I.nc` of a heading and seed.
std::string single_run(const std::filesystem::path& dir, int i, const char* heading, const char* seed) {
  const std::string single = "single_" + std::to_string(i) + ".nc";
  EXPECT_EQ(run_abreast(fmt::format("simulate scen.yaml -o {} --quiet --set waves.heading_deg={} --set waves.seed={}",
                                    single, heading, seed),
                        dir)
                .exit_code,
            0);
  return single;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

io::YamlOverride set(const std::string& arg) { return io::parse_override(arg); }

}  // namespace

TEST(Overrides, ReplaceAddAndIndexAndAreLocatedAtTheArgument) {
  const std::string text = "a: {b: 1, c: [10, 20, {d: 3}]}\ne: x\n";
  const io::YamlReader y(text, "f.yaml",
                         {set("a.b=2.5"), set("a.new=[1, 2]"), set("a.c.1=21"), set("a.c.2.d=4"), set("e={k: v}")});
  EXPECT_EQ(y.root()["a"]["b"].as<double>(), 2.5);
  EXPECT_EQ(y.root()["a"]["new"].size(), 2u);
  EXPECT_EQ(y.root()["a"]["c"][0].as<int>(), 10);  // untouched
  EXPECT_EQ(y.root()["a"]["c"][1].as<int>(), 21);
  EXPECT_EQ(y.root()["a"]["c"][2]["d"].as<int>(), 4);
  EXPECT_EQ(y.root()["e"]["k"].as<std::string>(), "v");
  EXPECT_EQ(y.where(y.root()["a"]["b"]), "--set a.b");
  EXPECT_EQ(y.where(y.root()["a"]["new"][1]), "--set a.new");  // inside a flow value
  EXPECT_EQ(y.where(y.root()["a"]["c"][0]), "f.yaml:1");         // not overridden: the file's line
  EXPECT_EQ(y.where(y.root()["e"]["k"]), "--set e");
}

TEST(Overrides, PathsNotInTheFileAreRefusedNamingTheArgument) {
  const std::string text = "a: {b: 1, c: [10, 20]}\n";
  const auto refused = [&](const std::string& arg) {
    return message_of([&] { io::YamlReader(text, "f.yaml", {set(arg)}); });
  };
  EXPECT_THAT(refused("x.b=1"), HasSubstr("--set x.b: no key 'x' in f.yaml"));
  EXPECT_THAT(refused("a.x.y=1"), HasSubstr("--set a.x.y: no key 'x' in a"));
  EXPECT_THAT(refused("a.c.2=1"), HasSubstr("--set a.c.2: '2' is not an item of a.c (a list of 2)"));
  EXPECT_THAT(refused("a.c.one=1"), HasSubstr("--set a.c.one: 'one' is not an item of a.c"));
  EXPECT_THAT(refused("a.b.z=1"), HasSubstr("--set a.b.z: a.b is a value, not a map or a list"));
  EXPECT_THAT(refused("a..b=1"), HasSubstr("--set a..b: empty key"));
  EXPECT_THAT(refused("a.b=[1, 2"), HasSubstr("--set a.b: YAML syntax error"));
  EXPECT_THAT(message_of([] { io::parse_override("a.b"); }), HasSubstr("--set a.b: no KEY=VALUE"));
}

TEST(Overrides, ScenarioErrorsPointAtTheSetArgumentAndTheTextCarriesThem) {
  EXPECT_EQ(message_of([] { io::parse_scenario(kPendulum, "p.yaml", {set("simulation.duration=-1")}); }),
            "--set simulation.duration: key 'duration' in simulation is negative (expected a duration ≥ 0 s)");
  EXPECT_THAT(message_of([] { io::parse_scenario(kPendulum, "p.yaml", {set("bodies.0.mass=heavy")}); }),
              HasSubstr("--set bodies.0.mass: "));
  const io::Scenario plain = io::parse_scenario(kPendulum, "p.yaml");
  const io::Scenario longer = io::parse_scenario(kPendulum, "p.yaml", {set("simulation.duration=0.25")});
  EXPECT_EQ(plain.text, kPendulum);  // no overrides: the file's text (checkpoints written before stay valid)
  EXPECT_EQ(plain.duration, 0.5);
  EXPECT_EQ(longer.duration, 0.25);
  EXPECT_EQ(longer.text, std::string(kPendulum) + "\n# override simulation.duration=0.25\n");
  // A checkpoint of the scenario without the override is not one of the overridden scenario.
  io::Checkpoint c;
  c.scenario_text = plain.text;
  c.time_step = plain.options.time_step;
  EXPECT_NO_THROW(io::check_checkpoint(c, plain, "p.ckpt.nc"));
  EXPECT_THAT(message_of([&] { io::check_checkpoint(c, longer, "p.ckpt.nc"); }), HasSubstr("the scenario differs"));
  EXPECT_NE(study::scenario_identity(plain), study::scenario_identity(longer));
}

TEST(Overrides, SetOnTheCommandLine) {
  ScratchDir dir("runs_set_cli");
  write(dir.path / "p.yaml", kPendulum);
  const auto r = run_abreast("simulate p.yaml -o p.nc --quiet --set simulation.duration=0.2 --set bodies.0.mass=4", dir.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::NetcdfReader nc(dir.path / "p.nc");
  EXPECT_NEAR(nc.doubles("time").back(), 0.2, 1e-12);  // 200 steps of 0.001 s (summed: rounding only)
  const auto bad = run_abreast("simulate p.yaml -o q.nc --set simulation.time_stp=0.1", dir.path);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--set simulation.time_stp: unknown key 'time_stp' in simulation"));
  const auto missing = run_abreast("simulate p.yaml -o q.nc --set simulations.duration=1", dir.path);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("abreast: error: --set simulations.duration: no key 'simulations' in p.yaml"));
  EXPECT_FALSE(std::filesystem::exists(dir.path / "q.nc"));
}

TEST(Overrides, SolveTakesThemToo) {
  ScratchDir dir("runs_set_solve");
  write(dir.path / "case.yaml", kCase);
  const auto r = run_abreast("solve case.yaml -o one.nc --quiet --set headings_deg=[90] --set 'frequencies=[2.0, 3.0]'", dir.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::Dataset d = io::read_netcdf(dir.path / "one.nc");
  EXPECT_EQ(d.omegas, (std::vector<double>{2.0, 3.0}));
  ASSERT_EQ(d.headings.size(), 1u);
  EXPECT_EQ(d.headings[0], M_PI / 2);
  EXPECT_EQ(d.case_text, std::string(kCase) + "\n# override headings_deg=[90]\n# override frequencies=[2.0, 3.0]\n");
  const auto bad = run_abreast("solve case.yaml -o two.nc --set bodies.0.mesh.box.panel_size=-1", dir.path);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("abreast: error: --set bodies.0.mesh.box.panel_size: panel_size = -1 in bodies[0].mesh.box"));
}

TEST(RunQuantities, JointForceIsTheMagnitudeOfTheFilesJointForce) {
  ScratchDir dir("runs_quantities");
  write(dir.path / "p.yaml", kPendulum);
  ASSERT_EQ(run_abreast("simulate p.yaml -o p.nc --quiet", dir.path).exit_code, 0);
  const auto q = study::run_quantities(dir.path / "p.nc");
  ASSERT_EQ(q.size(), 1u);  // no water (no motion), no force elements or lines
  EXPECT_EQ(q[0].name, "joint_force.pivot");
  const std::vector<double> f = io::NetcdfReader(dir.path / "p.nc").doubles("joint_force");
  ASSERT_EQ(f.size(), 3 * q[0].values.size());
  for (std::size_t t = 0; t < q[0].values.size(); ++t)
    EXPECT_EQ(q[0].values[t], std::sqrt(f[3 * t] * f[3 * t] + f[3 * t + 1] * f[3 * t + 1] + f[3 * t + 2] * f[3 * t + 2]));
  // The rod (2 kg) swings: the pivot carries more than its weight at the bottom of the swing.
  EXPECT_GT(study::default_statistics()[1].compute(q[0].values), 2.0 * 9.81);
  EXPECT_THAT(message_of([&] { study::run_quantities(dir.path / "p.yaml"); }), HasSubstr("p.yaml: unreadable"));
}

TEST(Database, BuiltOnceThenReusedAndRebuiltWhenTheCaseChanges) {
  ScratchDir dir("runs_database");
  write(dir.path / "case.yaml", kCase);
  write(dir.path / "scen.yaml", kScenario);
  const auto first = run_abreast("simulate scen.yaml -o a.nc", dir.path);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_THAT(first.err, HasSubstr("simulate: database: 1 bodies, 66 panels, 13 frequencies"));  // the study's progress
  EXPECT_THAT(first.err, HasSubstr("simulate: wrote hydrodynamic database cache.nc from case.yaml (no file)\n"));
  EXPECT_THAT(first.err, HasSubstr("simulate: wrote a.nc ("));
  const auto db = dir.path / "cache.nc";
  const std::string bytes = slurp(db);
  const auto mtime = std::filesystem::last_write_time(db);

  // The database is what `abreast solve` writes for the case (same study).
  ASSERT_EQ(run_abreast("solve case.yaml -o solved.nc --quiet", dir.path).exit_code, 0);
  const io::Dataset built = io::read_netcdf(db), solved = io::read_netcdf(dir.path / "solved.nc");
  EXPECT_EQ(built.omegas, solved.omegas);
  ASSERT_EQ(built.added_mass.size(), solved.added_mass.size());
  for (std::size_t w = 0; w < built.added_mass.size(); ++w)  // 1e-12: OpenMP summation order only
    EXPECT_LE((built.added_mass[w] - solved.added_mass[w]).norm(), 1e-12 * solved.added_mass[w].norm());
  EXPECT_THAT(built.inputs_digest, HasSubstr("case: "));
  EXPECT_EQ(solved.inputs_digest, "");

  const auto second = run_abreast("simulate scen.yaml -o b.nc", dir.path);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_THAT(second.err, HasSubstr("simulate: reusing hydrodynamic database cache.nc (inputs unchanged)\n"));
  EXPECT_THAT(second.err, ::testing::Not(HasSubstr("simulate: database:")));  // no frequency study
  EXPECT_EQ(std::filesystem::last_write_time(db), mtime);
  EXPECT_EQ(slurp(db), bytes);
  // Same database, same scenario: the same run.
  EXPECT_EQ(io::NetcdfReader(dir.path / "a.nc").doubles("motion"), io::NetcdfReader(dir.path / "b.nc").doubles("motion"));

  // One frequency more (the limit 0 added): rebuilt, with 14 frequencies.
  std::string more = kCase;
  more.replace(more.find("include: [inf]"), 14, "include: [0, inf]");
  write(dir.path / "case.yaml", more);
  study::DatabaseAction d = study::prepare_database((dir.path / "scen.yaml").string());
  EXPECT_EQ(d.kind, study::DatabaseAction::Kind::built);
  EXPECT_EQ(d.reason, "case differs");
  EXPECT_EQ(io::read_netcdf(db).omegas.size(), 14u);
  EXPECT_EQ(study::prepare_database((dir.path / "scen.yaml").string()).kind, study::DatabaseAction::Kind::reused);
  // A --set on the scenario's case path is honoured like the file's key.
  write(dir.path / "case2.yaml", kCase);
  d = study::prepare_database((dir.path / "scen.yaml").string(), {set("hydrodynamics.case=case2.yaml")});
  EXPECT_EQ(d.kind, study::DatabaseAction::Kind::built);
  EXPECT_EQ(io::read_netcdf(db).omegas.size(), 13u);

  // A database of `abreast solve` records no inputs: rebuilt over it.
  std::filesystem::copy_file(dir.path / "solved.nc", db, std::filesystem::copy_options::overwrite_existing);
  d = study::prepare_database((dir.path / "scen.yaml").string());
  EXPECT_EQ(d.kind, study::DatabaseAction::Kind::built);
  EXPECT_THAT(d.reason, HasSubstr("records no inputs"));
}

TEST(Database, DamagedOrUnrelatedFilesAreRefusedAndLeftAlone) {
  ScratchDir dir("runs_database_bad");
  write(dir.path / "case.yaml", kCase);
  write(dir.path / "scen.yaml", kScenario);
  write(dir.path / "cache.nc", "not a NetCDF file\n");
  const auto r = run_abreast("simulate scen.yaml -o a.nc", dir.path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("abreast: error: scen.yaml:2: key 'database' in hydrodynamics: 'cache.nc' exists but is not "
                               "an abreast frequency-domain results file"));
  EXPECT_THAT(r.err, HasSubstr("move or remove the file to have it rebuilt"));
  EXPECT_EQ(slurp(dir.path / "cache.nc"), "not a NetCDF file\n");
  // A simulation file is NetCDF, but not a database.
  write(dir.path / "p.yaml", kPendulum);
  ASSERT_EQ(run_abreast("simulate p.yaml -o cache.nc --quiet", dir.path).exit_code, 0);
  const std::string run = slurp(dir.path / "cache.nc");
  EXPECT_THAT(message_of([&] { study::prepare_database((dir.path / "scen.yaml").string()); }),
              HasSubstr("is not an abreast frequency-domain results file"));
  EXPECT_EQ(slurp(dir.path / "cache.nc"), run);
  // `case` without `database`.
  std::string no_db = kScenario;
  no_db.replace(no_db.find(", database: cache.nc"), 20, "");
  write(dir.path / "scen2.yaml", no_db);
  EXPECT_THAT(message_of([&] { study::prepare_database((dir.path / "scen2.yaml").string()); }),
              HasSubstr("scen2.yaml:2: missing key 'database' in hydrodynamics"));
}

TEST(Sweep, RunsEqualSingleRunsAndAResumedSweepWritesTheSameTable) {
  ScratchDir dir("runs_sweep");
  write(dir.path / "case.yaml", kCase);
  write(dir.path / "scen.yaml", kScenario);
  const std::string sweep = "simulate scen.yaml --sweep waves.heading_deg=0,90 --sweep waves.seed=1,2 -o sw";
  const auto r = run_abreast(sweep, dir.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("simulate: wrote hydrodynamic database cache.nc from case.yaml (no file)\n"));
  EXPECT_THAT(r.err, HasSubstr("simulate: run 4/4 (waves.heading_deg=90, waves.seed=2)\n"));
  EXPECT_THAT(r.err, HasSubstr("simulate: wrote sw/sweep.csv (4 runs: 4 computed, 0 reused"));
  const std::string table = slurp(dir.path / "sw/sweep.csv");

  // Parse the table.
  std::vector<std::vector<std::string>> rows;
  {
    std::istringstream in(table);
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> f;
      std::istringstream ls(line);
      for (std::string cell; std::getline(ls, cell, ',');) f.push_back(cell);
      rows.push_back(f);
    }
  }
  ASSERT_EQ(rows.size(), 5u);
  const std::vector<std::string>& header = rows[0];
  ASSERT_GE(header.size(), 4u + 2 * 7);  // 6 DOFs and one force element, std and max each
  EXPECT_EQ(header[1], "waves.heading_deg");
  EXPECT_EQ(header[2], "waves.seed");
  EXPECT_EQ(header[4], "motion.barge__Surge.std");
  EXPECT_EQ(header[5], "motion.barge__Surge.max");

  const char* combos[4][2] = {{"0", "1"}, {"0", "2"}, {"90", "1"}, {"90", "2"}};  // the last axis fastest
  for (int i = 0; i < 4; ++i) {
    const std::vector<std::string>& row = rows[static_cast<std::size_t>(i + 1)];
    ASSERT_EQ(row.size(), header.size());
    EXPECT_EQ(row[1], combos[i][0]);
    EXPECT_EQ(row[2], combos[i][1]);
    EXPECT_EQ(row[3], "completed");
    const std::string single = single_run(dir.path, i, combos[i][0], combos[i][1]);
    // The run file is the single run, bit for bit, in every series.
    const io::NetcdfReader a(dir.path / "sw" / ("run_" + std::to_string(i) + ".nc")), b(dir.path / single);
    for (const char* v : {"time", "position", "orientation", "velocity", "motion", "excitation_force", "radiation_force",
                          "element_force"})
      EXPECT_EQ(a.doubles(v), b.doubles(v)) << v << " of run " << i;
    EXPECT_EQ(a.text_attribute("scenario_identity"), b.text_attribute("scenario_identity"));
    // The row's statistics are those of the single run's series: max exactly, std by a two-pass sum.
    for (const study::RunQuantity& q : study::run_quantities(dir.path / single)) {
      const auto col = [&](const std::string& stat) {
        const auto it = std::find(header.begin(), header.end(), q.name + "." + stat);
        EXPECT_NE(it, header.end()) << q.name;
        return std::stod(row[static_cast<std::size_t>(it - header.begin())]);
      };
      EXPECT_EQ(col("max"), *std::max_element(q.values.begin(), q.values.end())) << q.name;
      long double mean = 0, ss = 0;
      for (double v : q.values) mean += v;
      mean /= q.values.size();
      for (double v : q.values) ss += (v - mean) * (v - mean);
      const double sd = std::sqrt(static_cast<double>(ss / q.values.size()));
      EXPECT_NEAR(col("std"), sd, 1e-12 * sd + 1e-300) << q.name;
    }
  }
  // Headings 0 and 90: no sway at 0 deg (head seas on a symmetric barge) beside its surge.
  EXPECT_LT(std::stod(rows[1][6]), 1e-12 * std::stod(rows[1][4]));

  // Killed after three runs (one file missing): only that run is computed again, same table.
  const auto t0 = std::filesystem::last_write_time(dir.path / "sw/run_0.nc");
  std::filesystem::remove(dir.path / "sw/run_1.nc");
  const auto again = run_abreast(sweep, dir.path);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("simulate: reusing hydrodynamic database"));
  EXPECT_THAT(again.err, HasSubstr("simulate: run 1/4 (waves.heading_deg=0, waves.seed=1): reusing sw/run_0.nc (same scenario)"));
  EXPECT_THAT(again.err, HasSubstr("simulate: run 2/4: completed"));
  EXPECT_THAT(again.err, HasSubstr("(4 runs: 1 computed, 3 reused"));
  EXPECT_EQ(std::filesystem::last_write_time(dir.path / "sw/run_0.nc"), t0);
  EXPECT_EQ(slurp(dir.path / "sw/sweep.csv"), table);

  // Another base scenario (--set) is another identity: every run is computed again.
  const auto other = run_abreast(sweep + " --set simulation.duration=2 --quiet", dir.path);
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_NE(slurp(dir.path / "sw/sweep.csv"), table);
  EXPECT_NEAR(io::NetcdfReader(dir.path / "sw/run_0.nc").doubles("time").back(), 2.0, 1e-12);  // 200 steps summed
}

// The barge pushed 3 N in surge against its soft mooring and a spring to the ground: the
// equilibrium moves it ≈ 3/(150 + 50) m aft of the database's position before the waves.
const char* kScenarioCalm = R"(simulation:
  duration: 4.0
  time_step: 0.01
  output_step: 0.05
  equilibrium: {method: dynamic_relaxation, tolerance: 1.0e-6, hold_time: 1.0, max_time: 200.0, damping_time: 1.0}
hydrodynamics: {case: case.yaml, database: cache.nc, radiation: convolution}
bodies:
  - name: barge
    hydrodynamic_body: barge
forces:
  - {type: linear, name: soft_mooring, bodies: [barge],
     stiffness: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
                 [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 75]]}
  - {type: constant, name: push, body: barge, force: [3.0, 0.0, 0.0]}
  - {type: spring, name: tether, body1: ground, point1: [-2.0, 0.0, 0.0], body2: barge, point2: [-1.2, 0.0, 0.0],
     stiffness: 50.0, rest_length: 0.8}
waves:
  type: irregular
  spectrum: {type: jonswap, hs: 0.03, tp: 1.0, gamma: 3.3}
  components: 30
  seed: 1
  heading_deg: 45
  ramp: 1.0
)";

TEST(Sweep, RunsOfOneCalmSystemShareTheEquilibriumBitForBit) {
  ScratchDir dir("runs_sweep_equilibrium");
  write(dir.path / "case.yaml", kCase);
  write(dir.path / "scen.yaml", kScenarioCalm);
  const std::string file = (dir.path / "scen.yaml").string();
  const auto id = [&](const std::vector<io::YamlOverride>& o) { return study::equilibrium_identity(file, o); };
  EXPECT_EQ(id({}), id({{"waves.seed", "7", "--set"}, {"waves.heading_deg", "90", "--set"}}));
  EXPECT_NE(id({}), id({{"forces.1.force", "[4.0, 0.0, 0.0]", "--set"}}));
  const auto r = run_abreast("simulate scen.yaml --sweep waves.heading_deg=0,90 --sweep waves.seed=1,2 -o sw", dir.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int i = 2; i <= 4; ++i)
    EXPECT_THAT(r.err, HasSubstr(fmt::format("run {}/4: reusing the static equilibrium of run 1 (the same scenario but its waves)", i)));
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("run 1/4: reusing the static equilibrium")));
  const char* combos[4][2] = {{"0", "1"}, {"0", "2"}, {"90", "1"}, {"90", "2"}};
  for (int i = 0; i < 4; ++i) {
    const std::string single = single_run(dir.path, i, combos[i][0], combos[i][1]);
    const io::NetcdfReader a(dir.path / "sw" / ("run_" + std::to_string(i) + ".nc")), b(dir.path / single);
    // Bit for bit (memcmp: a NaN statistic, an mpm without up-crossings, equals itself).
    for (const char* v : {"time", "position", "orientation", "velocity", "motion", "excitation_force", "radiation_force",
                          "element_force", "answer_statistics"}) {
      const std::vector<double> va = a.doubles(v), vb = b.doubles(v);
      ASSERT_EQ(va.size(), vb.size()) << v;
      EXPECT_EQ(std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)), 0) << v << " of run " << i;
    }
    // The summary reports the relaxation it started from, the same in both.
    const std::string sa = a.text_attribute("summary"), sb = b.text_attribute("summary");
    const auto key = [](const std::string& json, const std::string& k) {
      const std::size_t p = json.find("\"" + k + "\": ");
      return p == std::string::npos ? std::string("missing") : json.substr(p, json.find_first_of(",}", p) - p);
    };
    for (const char* k : {"equilibrium_steps", "equilibrium_time", "equilibrium_acceleration"}) {
      EXPECT_NE(key(sa, k), "missing") << k;
      EXPECT_EQ(key(sa, k), key(sb, k)) << k << " of run " << i;
    }
    // The equilibrium moved the barge: surge ≈ 3 N / 200 N/m at t = 0 (the mooring's stiffness
    // and the spring's; the hydrostatics have no surge term).
    EXPECT_NEAR(a.doubles("motion").at(0), 3.0 / 200.0, 1e-3) << "run " << i;
  }
}

TEST(Sweep, BadArguments) {
  ScratchDir dir("runs_sweep_bad");
  write(dir.path / "p.yaml", kPendulum);
  const auto ckpt = run_abreast("simulate p.yaml --sweep bodies.0.mass=1,2 --checkpoint c.nc", dir.path);
  EXPECT_EQ(ckpt.exit_code, 2);
  EXPECT_THAT(ckpt.err, HasSubstr("abreast: error: --sweep: with --checkpoint"));
  const auto key = run_abreast("simulate p.yaml --sweep bodies.1.mass=1,2 -o sw", dir.path);
  EXPECT_EQ(key.exit_code, 2);
  EXPECT_THAT(key.err, HasSubstr("abreast: error: --sweep bodies.1.mass: '1' is not an item of bodies (a list of 1)"));
  EXPECT_THAT(message_of([] { study::parse_sweep("a.b="); }), HasSubstr("--sweep a.b: no values"));
  const study::SweepAxis lists = study::parse_sweep("simulation.gravity=[0, 0, -9.8],[0, 0, -9.81]");
  ASSERT_EQ(lists.values.size(), 2u);
  EXPECT_EQ(lists.values[1], "[0, 0, -9.81]");
}
