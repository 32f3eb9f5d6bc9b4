// Checkpoints of a simulation run (issue 11, "Long runs": a run can be checkpointed and
// resumed, giving the same record bit for bit as an unbroken run; a run killed mid-way leaves
// no corrupt output). The reference is the same scenario run straight through: every series
// of the record (io::record_series(): all the output file's per-time variables) and the
// summary's running maxima must be equal bit for bit — the tolerance is zero because the
// stepper is deterministic and a checkpoint stores doubles as doubles.
//  - the loading arm of examples/ (3 bodies, 4 joints: the rows' memory of the last step, a
//    spring and an applied load) interrupted after its second checkpoint (an exception from
//    the progress callback: the steps after the checkpoint are lost, as in a killed job) and
//    resumed; the resumed run's progress continues from the checkpoint's step;
//  - the pendulum stopped by the wall-time limit (a checkpoint at the stop, before the
//    stop's extra record) and resumed;
//  - the command line: `abreast simulate --checkpoint --resume` writes the whole output
//    file equal, variable by variable, to the unbroken run's; a process killed (SIGKILL) at
//    random moments while it checkpoints every 50 steps leaves no output file and always a
//    whole checkpoint, and resuming each killed run in turn ends at the unbroken run's state;
//  - refusals: a modified scenario (file:line of the first difference, exit 2), a file that is
//    not a checkpoint, a truncated one, bad options.
// Floating bodies: test_checkpoint_floating.cpp.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli/run_command.hpp"
#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "io/netcdf_file.hpp"
#include "io/scenario_yaml.hpp"
#include "mbd/simulator.hpp"
#include "study/checkpoint_support.hpp"
#include "study/simulation_study.hpp"

extern char** environ;

namespace {

namespace io = abreast::io;
namespace study = abreast::study;
using abreast::test::expect_records_identical;
using abreast::test::files_in;
using abreast::test::run_abreast;
using abreast::test::run_until_killed;
using abreast::test::ScratchDir;
using ::testing::HasSubstr;

std::string example(const std::string& name) { return std::string(ABREAST_SOURCE_DIR) + "/examples/" + name; }

// The loading arm, 4000 steps of 1 ms, records every 10 steps; checkpoints every 1 s.
TEST(Checkpoint, LoadingArmKilledAndResumedEqualsUnbroken) {
  const io::Scenario sc = io::read_scenario(example("loading_arm.yaml"));
  const study::SimulationResult straight = study::run_simulation(sc);
  ASSERT_EQ(straight.summary.simulation.n_steps, 4000);

  ScratchDir dir("ckpt_arm");
  const std::string ckpt = (dir.path / "arm.ckpt.nc").string();
  study::SimulationOptions o;
  o.checkpoint_path = ckpt;
  o.checkpoint_every = 1.0;
  ASSERT_TRUE(run_until_killed(sc, o, 2500));  // checkpoints at steps 1000 and 2000, lost 2000-2500
  EXPECT_EQ(files_in(dir.path), std::vector<std::string>{"arm.ckpt.nc"});  // no temporary left
  {
    io::SimulationRecord rec(sc.model);
    const io::Checkpoint c = io::read_checkpoint(ckpt, rec);
    EXPECT_EQ(c.steps, 2000);
    EXPECT_EQ(rec.time.size(), 201u);  // t = 0 and every 10 steps to 2000
  }

  study::SimulationOptions r = o;
  r.resume_from = ckpt;
  r.progress_updates = 100;
  std::vector<int> done;
  std::vector<std::string> detail;
  const study::SimulationResult resumed = study::run_simulation(sc, r, [&](int d, int total, const std::string& s) {
    EXPECT_EQ(total, 100);
    done.push_back(d);
    detail.push_back(s);
  });
  expect_records_identical(straight.record, resumed.record, 401);
  const study::SimulationSummary &a = straight.summary.simulation, &b = resumed.summary.simulation;
  EXPECT_EQ(b.n_steps, a.n_steps);
  EXPECT_EQ(b.n_records, a.n_records);
  EXPECT_EQ(b.energy_initial, a.energy_initial);
  EXPECT_EQ(b.energy_final, a.energy_final);
  EXPECT_EQ(b.energy_drift_max, a.energy_drift_max);
  EXPECT_EQ(b.constraint_violation_max, a.constraint_violation_max);
  EXPECT_EQ(resumed.summary.termination, study::Termination::completed);
  EXPECT_THAT(resumed.summary.message, HasSubstr("resumed at step 2000"));
  // Progress: done = 0, then at once the 50 batches before the checkpoint, then 51 … 100.
  ASSERT_GE(done.size(), 3u);
  EXPECT_EQ(done[0], 0);
  EXPECT_EQ(done[1], 50);
  EXPECT_EQ(detail[1], "resumed at t = 2.000 s (step 2000)");
  std::vector<int> expected{0};
  for (int k = 50; k <= 100; ++k) expected.push_back(k);
  EXPECT_EQ(done, expected);
  // The resumed run went on checkpointing (step 3000; none after the last step).
  io::SimulationRecord rec(sc.model);
  EXPECT_EQ(io::read_checkpoint(ckpt, rec).steps, 3000);
}

// The wall-time limit stops the run after its first step: the checkpoint holds the record
// without the stop's extra record, so the resumed run records as if never stopped.
TEST(Checkpoint, WallTimeStopWritesACheckpointThatResumesToTheUnbrokenRecord) {
  const io::Scenario sc = io::read_scenario(example("pendulum.yaml"));
  const study::SimulationResult straight = study::run_simulation(sc);
  ScratchDir dir("ckpt_wall");
  study::SimulationOptions o;
  o.checkpoint_path = (dir.path / "p.ckpt.nc").string();
  o.max_wall_time_s = 1e-9;
  const study::SimulationResult stopped = study::run_simulation(sc, o);
  ASSERT_EQ(stopped.summary.termination, study::Termination::wall_time_limit);
  ASSERT_EQ(stopped.record.time.size(), 2u);  // t = 0 and the stop
  io::SimulationRecord rec(sc.model);
  EXPECT_EQ(io::read_checkpoint(o.checkpoint_path, rec).steps, 1);
  EXPECT_EQ(rec.time.size(), 1u);  // t = 0 only: step 1 is not a regular record
  study::SimulationOptions r;
  r.resume_from = o.checkpoint_path;
  const study::SimulationResult resumed = study::run_simulation(sc, r);
  expect_records_identical(straight.record, resumed.record, 501);
}

// Resuming with a scenario whose text differs is refused at the first differing line.
TEST(Checkpoint, ModifiedScenarioIsRefused) {
  ScratchDir dir("ckpt_modified");
  const std::string text = abreast::test::slurp(example("loading_arm.yaml"));
  const std::string arm = (dir.path / "arm.yaml").string();
  std::ofstream(arm) << text;
  const io::Scenario sc = io::read_scenario(arm);
  study::SimulationOptions o;
  o.checkpoint_path = (dir.path / "arm.ckpt.nc").string();
  o.max_wall_time_s = 1e-9;  // stops after one step, with a checkpoint
  ASSERT_EQ(study::run_simulation(sc, o).summary.termination, study::Termination::wall_time_limit);

  std::string changed = text;
  const std::size_t at = changed.find("stiffness: 2.0e4");
  ASSERT_NE(at, std::string::npos);
  changed.replace(at, 16, "stiffness: 2.1e4");
  const long line = 1 + std::count(changed.begin(), changed.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  std::ofstream(arm) << changed;
  study::SimulationOptions r;
  r.resume_from = o.checkpoint_path;
  try {
    study::run_simulation(io::read_scenario(arm), r);
    FAIL() << "a modified scenario was resumed";
  } catch (const abreast::InputError& e) {
    EXPECT_EQ(e.where(), arm + ":" + std::to_string(line));
    EXPECT_THAT(e.problem(), HasSubstr("the scenario differs from the one checkpoint"));
  }
  // The command line: exit 2, one line naming the file and line, no output written.
  const auto cli = run_abreast("simulate arm.yaml -o arm.nc --checkpoint arm.ckpt.nc --resume --quiet", dir.path);
  EXPECT_EQ(cli.exit_code, 2);
  EXPECT_THAT(cli.err, HasSubstr("abreast: error: arm.yaml:" + std::to_string(line) + ": the scenario differs"));
  EXPECT_EQ(std::count(cli.err.begin(), cli.err.end(), '\n'), 1);
  EXPECT_FALSE(std::filesystem::exists(dir.path / "arm.nc"));
  // The unchanged scenario still resumes.
  std::ofstream(arm) << text;
  EXPECT_EQ(run_abreast("simulate arm.yaml -o arm.nc --checkpoint arm.ckpt.nc --resume --quiet", dir.path).exit_code, 0);
}

TEST(Checkpoint, NotACheckpointIsRefused) {
  ScratchDir dir("ckpt_bad");
  const io::Scenario sc = io::read_scenario(example("pendulum.yaml"));
  const auto refused = [&](const std::filesystem::path& p) -> std::string {
    study::SimulationOptions r;
    r.resume_from = p.string();
    try {
      study::run_simulation(sc, r);
    } catch (const abreast::InputError& e) {
      EXPECT_EQ(e.where(), p.string());
      return e.problem();
    }
    ADD_FAILURE() << p << " was resumed";
    return {};
  };
  EXPECT_THAT(refused(dir.path / "none.ckpt.nc"), HasSubstr("no such file"));
  // An output file is NetCDF but no checkpoint.
  ASSERT_EQ(run_abreast("simulate '" + example("pendulum.yaml") + "' -o run.nc --quiet", dir.path).exit_code, 0);
  EXPECT_THAT(refused(dir.path / "run.nc"), HasSubstr("not a simulation checkpoint"));
  // The first half of a checkpoint (what a non-atomic write could leave).
  study::SimulationOptions o;
  o.checkpoint_path = (dir.path / "p.ckpt.nc").string();
  o.max_wall_time_s = 1e-9;
  study::run_simulation(sc, o);
  const std::string whole = abreast::test::slurp(o.checkpoint_path);
  std::ofstream(dir.path / "half.ckpt.nc", std::ios::binary) << whole.substr(0, whole.size() / 2);
  EXPECT_THAT(refused(dir.path / "half.ckpt.nc"), HasSubstr("unreadable"));
  // The checkpoint of another scenario (the loading arm's text).
  const io::Scenario arm = io::read_scenario(example("loading_arm.yaml"));
  study::SimulationOptions r;
  r.resume_from = o.checkpoint_path;
  EXPECT_THROW(study::run_simulation(arm, r), abreast::InputError);
}

TEST(Checkpoint, OptionsAreValidated) {
  const io::Scenario sc = io::read_scenario(example("pendulum.yaml"));
  study::SimulationOptions o;
  o.checkpoint_path = "x.ckpt.nc";
  o.checkpoint_every = 0.0;
  std::string why;
  EXPECT_FALSE(o.is_valid(&why));
  EXPECT_THAT(why, HasSubstr("checkpoint_every = 0"));
  EXPECT_THROW(study::run_simulation(sc, o), std::invalid_argument);
  o.checkpoint_every = std::nan("");
  EXPECT_FALSE(o.is_valid());
  o.checkpoint_every = 1.0;
  o.checkpoint_path.clear();
  EXPECT_FALSE(o.is_valid(&why));
  EXPECT_THAT(why, HasSubstr("without checkpoint_path"));
  o.checkpoint_path = "/nonexistent_abreast_dir/x.ckpt.nc";
  try {
    study::run_simulation(sc, o);
    FAIL() << "a checkpoint in a missing directory was accepted";
  } catch (const abreast::InputError& e) {
    EXPECT_EQ(e.where(), o.checkpoint_path);
    EXPECT_THAT(e.problem(), HasSubstr("does not exist"));
  }
  ScratchDir dir("ckpt_options");
  const auto cli = run_abreast("simulate '" + example("pendulum.yaml") + "' -o p.nc --resume --quiet", dir.path);
  EXPECT_EQ(cli.exit_code, 2);
  EXPECT_THAT(cli.err, HasSubstr("--resume requires --checkpoint"));
  EXPECT_EQ(run_abreast("simulate '" + example("pendulum.yaml") + "' --checkpoint c.nc --checkpoint-every -1", dir.path)
                .exit_code,
            2);
}

// Every variable of two NetCDF files, bit for bit (doubles; strings by value).
void expect_files_identical(const std::filesystem::path& a, const std::filesystem::path& b,
                            const std::vector<std::string>& variables) {
  const io::NetcdfReader x(a), y(b);
  for (const auto& v : variables) {
    ASSERT_TRUE(x.has_variable(v) && y.has_variable(v)) << v;
    const std::vector<double> p = x.doubles(v), q = y.doubles(v);
    EXPECT_FALSE(p.empty()) << v;
    EXPECT_EQ(abreast::test::bit_differences(p, q), 0) << v;
  }
}

// The command line: a run that checkpoints every 1.5 s (steps 1500, 3000) and a run resumed
// from its last checkpoint write the same file as the unbroken run, variable by variable.
TEST(CheckpointCli, ResumedRunWritesTheUnbrokenOutput) {
  ScratchDir dir("ckpt_cli");
  const std::string s = "'" + example("loading_arm.yaml") + "'";
  ASSERT_EQ(run_abreast("simulate " + s + " -o straight.nc --quiet", dir.path).exit_code, 0);
  ASSERT_EQ(run_abreast("simulate " + s + " -o first.nc --checkpoint arm.ckpt.nc --checkpoint-every 1.5 --quiet", dir.path)
                .exit_code,
            0);
  const auto r = run_abreast("simulate " + s + " -o resumed.nc --checkpoint arm.ckpt.nc --resume", dir.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("simulate: resumed at t = 3.000 s (step 3000) (750/1000)"));
  EXPECT_THAT(r.err, HasSubstr("(resumed at step 3000)"));
  const std::vector<std::string> vars = {"time",           "position",          "orientation",
                                         "velocity",       "angular_velocity",  "joint_force",
                                         "joint_torque",   "kinetic_energy",    "potential_energy",
                                         "element_force",  "element_energy",    "element_power_conservative",
                                         "power_conservative", "power_non_conservative",
                                         "element_power_non_conservative", "constraint_violation"};
  expect_files_identical(dir.path / "straight.nc", dir.path / "resumed.nc", vars);
  expect_files_identical(dir.path / "straight.nc", dir.path / "first.nc", vars);
}

// A process killed with SIGKILL at arbitrary moments (it checkpoints every 50 steps, so it
// spends most of its time writing checkpoints and the kills land in writes as well as in
// steps) never leaves an output file or a partial checkpoint: after every kill the
// checkpoint reads back whole and resumes; the only other files are hidden temporaries of
// the write the kill interrupted. Each run resumes the last one's checkpoint; the final
// checkpoint holds bit for bit the state of an unbroken run at its step.
TEST(CheckpointCli, KilledProcessLeavesAWholeCheckpointAndNoOutput) {
  ScratchDir dir("ckpt_kill");
  std::string text = abreast::test::slurp(example("pendulum.yaml"));
  const std::string sim = "simulation: {duration: 5.0, time_step: 0.001, output_step: 0.01,";
  ASSERT_NE(text.find(sim), std::string::npos);
  // Never finishes on its own (1e7 steps); one record per 100 s keeps the checkpoints small.
  text.replace(text.find(sim), sim.size(), "simulation: {duration: 10000.0, time_step: 0.001, output_step: 100.0,");
  std::ofstream(dir.path / "long.yaml") << text;
  const io::Scenario sc = io::parse_scenario(text, (dir.path / "long.yaml").string());
  const std::filesystem::path ckpt = dir.path / "long.ckpt.nc";
  const auto checkpoint_steps = [&]() -> long {
    io::SimulationRecord rec(sc.model);
    return io::read_checkpoint(ckpt, rec).steps;  // throws if not whole
  };
  long last = 0;
  int temporaries = 0;
  for (int run = 0; run < 6; ++run) {
    std::vector<std::string> args = {ABREAST_BINARY, "simulate", "long.yaml", "-o", "long.nc", "--checkpoint",
                                     "long.ckpt.nc", "--checkpoint-every", "0.05", "--quiet"};
    if (run > 0) args.push_back("--resume");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::filesystem::path cwd = std::filesystem::current_path();
    std::filesystem::current_path(dir.path);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, ABREAST_BINARY, nullptr, nullptr, argv.data(), environ);
    std::filesystem::current_path(cwd);
    ASSERT_EQ(spawned, 0);
    // Wait for a checkpoint newer than the last run's, then kill after 0-25 ms more.
    long seen = last;
    for (int poll = 0; poll < 30000 && seen <= last; ++poll) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      if (std::filesystem::exists(ckpt)) seen = checkpoint_steps();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5 * run));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "run " << run << " ended by itself (status " << status << ")";
    ASSERT_GT(seen, last) << "run " << run << " wrote no checkpoint";
    EXPECT_FALSE(std::filesystem::exists(dir.path / "long.nc"));
    long steps = 0;
    ASSERT_NO_THROW(steps = checkpoint_steps()) << "run " << run << " left a checkpoint that does not read back";
    EXPECT_GE(steps, seen);
    EXPECT_EQ(steps % 50, 0);
    last = steps;
    temporaries = 0;
    for (const auto& f : files_in(dir.path)) {
      EXPECT_TRUE(f == "long.yaml" || f == "long.ckpt.nc" || f.rfind(".long.ckpt.nc.tmp", 0) == 0) << f;
      temporaries += f.rfind(".long.ckpt.nc.tmp", 0) == 0;
    }
    std::printf("run %d killed: checkpoint at step %ld; %d interrupted temporaries beside it\n", run, steps, temporaries);
  }
  // The state after six killed and resumed runs is the unbroken run's at that step.
  io::SimulationRecord rec(sc.model);
  const io::Checkpoint c = io::read_checkpoint(ckpt, rec);
  abreast::mbd::Simulator unbroken(sc.model, sc.options);
  for (long k = 0; k < c.steps; ++k) unbroken.step();
  EXPECT_EQ(abreast::test::bit_differences(abreast::mbd::save_data(unbroken.data()), c.simulator), 0)
      << "at step " << c.steps;
}

}  // namespace
