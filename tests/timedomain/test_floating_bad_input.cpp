// Bad input to floating-body scenarios (issue 11, "Done when" 7), through the built
// `abreast simulate` (as tests/cli): a missing results file, a body the file lacks, NaN in a
// key, a time step too long for the highest wave component (regular and irregular seas),
// an unknown key in `waves`, `environment.rho` different from the database's, a state-space
// order out of its range. Each: exit code 2 (abreast::InputError), exactly one line on stderr,
// `abreast: error: FILE:LINE: what (expected ...)` with the file and line of the offending
// key (the messages of src/io/scenario_floating.cpp and src/timedomain/floating.cpp, compared
// in full), and no output file (nor anything else) left in the run's directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/run_command.hpp"
#include "timedomain/floating_support.hpp"

namespace {

using abreast::test::database_dir;

struct Outcome {
  abreast::test::CommandResult r;
  std::vector<std::string> left;  // files in the directory after the run, the scenario apart
};

// Writes s.yaml (lines joined by '\n') in a fresh directory and runs `abreast simulate s.yaml -o out.nc`.
Outcome simulate(const std::vector<std::string>& lines) {
  abreast::test::ScratchDir dir("td_bad_input");
  {
    std::ofstream out(dir.path / "s.yaml");
    for (const auto& l : lines) out << l << '\n';
  }
  Outcome o;
  o.r = abreast::test::run_abreast("simulate s.yaml -o out.nc --quiet", dir.path);
  for (const auto& e : std::filesystem::directory_iterator(dir.path))
    if (e.path().filename() != "s.yaml") o.left.push_back(e.path().filename().string());
  return o;
}

std::string db() { return fmt::format("'{}'", (database_dir() / "td_barge.nc").string()); }

// The scenario's first lines: simulation (time_step on line 3), hydrodynamics (database on
// line 5), the body (hydrodynamic_body on line 7).
std::vector<std::string> head(const std::string& database, const std::string& body = "barge",
                              const std::string& time_step = "0.01") {
  return {"simulation:",
          "  duration: 1.0",
          "  time_step: " + time_step,
          "hydrodynamics:",
          "  database: " + database,
          "bodies:",
          "  - {name: b, hydrodynamic_body: " + body + "}"};
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

void expect_refused(const Outcome& o, const std::string& message) {
  EXPECT_EQ(o.r.exit_code, 2) << o.r.err;
  EXPECT_EQ(o.r.err, "abreast: error: s.yaml:" + message + "\n");
  EXPECT_TRUE(o.left.empty()) << "left behind: " << (o.left.empty() ? "" : o.left.front());
}

TEST(FloatingBadInput, MissingResultsFile) {
  expect_refused(simulate(head("no_such_file.nc")),
                 "5: key 'database' in hydrodynamics: no file 'no_such_file.nc' (expected a results file of `abreast "
                 "solve` (path relative to the scenario))");
}

TEST(FloatingBadInput, BodyTheResultsFileLacks) {
  expect_refused(simulate(head(db(), "tanker")),
                 "7: the database has no body 'tanker' (key 'hydrodynamic_body' in bodies[0]) (expected one of: barge)");
}

TEST(FloatingBadInput, NaNInAKey) {
  expect_refused(simulate(head(db()) + std::vector<std::string>{"waves:", "  type: regular", "  amplitude: .nan",
                                                                "  omega: 5.0", "  heading_deg: 45"}),
                 "10: key 'amplitude' in waves is NaN (expected a finite real number)");
  expect_refused(simulate(head(db()) + std::vector<std::string>{"waves:", "  type: irregular",
                                                                "  spectrum: {type: jonswap, hs: .nan, tp: 1.1}",
                                                                "  heading_deg: 45"}),
                 "10: key 'hs' in waves.spectrum is NaN (expected a finite real number)");
}

// The state-space order admits 1-128 states per kernel entry (the two barges' database needs
// 80 for its own RAO, test_floating.cpp); 129 and 0.5 are refused at the key's line.
TEST(FloatingBadInput, StateSpaceMaxOrderOutOfRange) {
  for (const std::string v : {"129", "0.5"}) {
    std::vector<std::string> lines = head(db());
    lines.insert(lines.begin() + 5, "  state_space_max_order: " + v);
    expect_refused(simulate(lines), "6: key 'state_space_max_order' in hydrodynamics is out of range (expected a whole "
                                    "number of states 1-128)");
  }
}

TEST(FloatingBadInput, TimeStepTooLongForTheHighestWaveComponent) {
  // 13.5 rad/s: period 0.4654 s, 9.31 steps of 0.05 s (10 required).
  expect_refused(simulate(head(db(), "barge", "0.05") +
                          std::vector<std::string>{"waves: {type: regular, amplitude: 0.01, omega: 13.5, heading_deg: 45}"}),
                 "3: time step 0.05 s is too long for the highest wave component (ω = 13.5 rad/s, period 0.4654 s: 9.31 "
                 "steps per period, fewer than the 10 required) (expected a time_step ≤ 0.04654 s (10 steps per period of "
                 "ω = 13.5 rad/s))");
  // Irregular: the highest of 200 components lies in the last bin below 14 rad/s.
  const Outcome o = simulate(head(db(), "barge", "0.05") +
                             std::vector<std::string>{"waves: {type: irregular, spectrum: {type: jonswap, hs: 0.01, tp: 1.1}, "
                                                      "heading_deg: 45, seed: 3}"});
  EXPECT_EQ(o.r.exit_code, 2);
  EXPECT_EQ(o.r.err.rfind("abreast: error: s.yaml:3: time step 0.05 s is too long for the highest wave component (ω = 13.9", 0),
            0u)
      << o.r.err;
  EXPECT_EQ(o.r.err.find('\n'), o.r.err.size() - 1) << "one line";
  EXPECT_TRUE(o.left.empty());
}

TEST(FloatingBadInput, UnknownKeyInWaves) {
  expect_refused(simulate(head(db()) + std::vector<std::string>{"waves:", "  type: regular", "  amplitude: 0.01",
                                                                "  omega: 5.0", "  heading_deg: 45", "  colour: blue"}),
                 "13: unknown key 'colour' in waves (expected one of: type, amplitude, omega, heading_deg, phase_deg, "
                 "ramp)");
}

TEST(FloatingBadInput, DensityOtherThanTheDatabases) {
  expect_refused(simulate(head(db()) + std::vector<std::string>{"environment:", "  rho: 1025"}),
                 "9: key 'rho' in environment is 1025 but the database was computed with 1000 (expected the database's "
                 "value (or leave the key out))");
}

}  // namespace
