// The stability along the transfer in the run's file (issue 14, "the stability table along the
// transfer"; study/transfer_stability.hpp, io/stability_output.hpp "In a simulation file"): a
// barge of the fixture's database (td_barge.nc, 148.2 kg) whose `loading:` names ship `a` of a
// stability case with a transfer (8 kg of water into it from ship `b` in 20 s, 4 steps), from
// time_h = 5 s into the transfer, following it. Asserted:
//  1. Identity through the file: every stability_* variable of the written RUN.nc equals
//     study::stability_table(study::run_stability(case)) of the same case — the table
//     `abreast stability` writes — bit for bit (the same doubles; the writer only copies them),
//     and the names, units and first failure likewise; the run's coverage is
//     time_h … time_h + duration/3600 h with the body's follow_transfer flag.
//  2. A run whose body has no `loading:` has no stability (the result's table empty, no
//     stability_ variable or dimension in the file).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "floating_support.hpp"
#include "io/netcdf_file.hpp"
#include "io/simulation_output.hpp"
#include "io/stability_case.hpp"
#include "study/simulation_study.hpp"
#include "study/stability_study.hpp"

namespace {

namespace fs = std::filesystem;
using abreast::test::floating_scenario;

constexpr double kTransferSeconds = 20.0, kTimeH = 5.0 / 3600.0, kDuration = 0.5;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("abreast_run_stability_" + name);
  fs::create_directories(d);
  return d;
}

// Ship a: the barge, 146.2 kg of lightship at the waterline and a tank off the centreline, so
// that at time_h (2 kg received) it has the database's 148.2 kg; ship b the donor.
std::string stability_case() {
  const double h = kTransferSeconds / 3600.0;
  return fmt::format(R"(environment: {{rho: 1000.0, g: 9.81}}
ships:
  - name: a
    hull: {{box: {{length: 2.47, beam: 0.6, depth: 0.3}}}}
    lightship: {{mass: 146.2, center_of_gravity: [0.0, 0.0, 0.1], radii_of_gyration: [0.2, 0.7, 0.7]}}
    tanks:
      - {{name: T1, box: {{min: [-0.3, 0.05, 0.02], max: [0.3, 0.25, 0.12]}}, density: 1000.0, fill: 0.0}}
  - name: b
    hull: {{box: {{length: 2.47, beam: 0.6, depth: 0.3}}}}
    lightship: {{mass: 140.2, center_of_gravity: [0.0, 0.0, 0.1], radii_of_gyration: [0.2, 0.7, 0.7]}}
    tanks:
      - {{name: D1, box: {{min: [-0.3, -0.1, 0.02], max: [0.3, 0.1, 0.12]}}, density: 1000.0, fill: 0.9}}
gz: {{heel_deg: {{start: 0, stop: 60, step: 5}}, free_trim: true}}
transfer: {{from: b, to: a, rate_m3_per_h: 1.44, density: 1000.0, duration_h: {}, step_h: {},
           from_tanks: [D1], to_tanks: [T1]}}
)",
                     h, h / 4.0);
}

abreast::io::Scenario scenario(const fs::path& d, bool loading) {
  const std::string key =
      fmt::format("loading: {{file: '{}', ship: a, time_h: {}, follow_transfer: true}}", (d / "stab.yaml").string(), kTimeH);
  return abreast::io::parse_scenario(
      floating_scenario("td_barge.nc", {"barge"}, "convolution", 0.01, kDuration, "", {loading ? key : ""}),
      (d / "scenario.yaml").string());
}

// Bitwise equality of two double columns (NaN equals NaN of the same bits).
void expect_same(const std::vector<double>& file, const std::vector<double>& want, const std::string& what) {
  ASSERT_EQ(file.size(), want.size()) << what;
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_EQ(std::memcmp(&file[i], &want[i], sizeof(double)), 0) << what << "[" << i << "]: " << file[i] << " vs " << want[i];
}

std::vector<double> joined(const std::vector<abreast::io::StabilityBlock>& blocks, std::vector<double> abreast::io::StabilityBlock::*m) {
  std::vector<double> out;
  for (const auto& b : blocks) out.insert(out.end(), (b.*m).begin(), (b.*m).end());
  return out;
}

TEST(FloatingRunStability, RunFileHoldsRunStabilitysTableBitForBitAndTheRunsPartOfTheTransfer) {
  const fs::path d = scratch("identity");
  std::ofstream(d / "stab.yaml") << stability_case();
  const abreast::io::Scenario sc = scenario(d, true);
  const abreast::study::SimulationResult r = abreast::study::run_simulation(sc);
  ASSERT_FALSE(r.stability.empty());
  const fs::path out = d / "run.nc";
  abreast::io::write_simulation(out, r.record, abreast::study::output_attributes(sc.file, r));

  const abreast::io::StabilityCase c = abreast::io::read_stability_case((d / "stab.yaml").string());
  const abreast::io::StabilityTable t = abreast::study::stability_table(abreast::study::run_stability(c), c);
  ASSERT_EQ(t.time.size(), 5u);  // 0, 5, 10, 15, 20 s of the schedule

  const abreast::io::NetcdfReader f(out);
  expect_same(f.doubles("stability_time"), t.time, "stability_time");
  EXPECT_EQ(f.strings("stability_ship"), t.ships);
  expect_same(f.doubles("stability_heel"), t.heels, "stability_heel");
  EXPECT_EQ(f.strings("stability_criterion"), t.criteria);
  EXPECT_EQ(f.strings("stability_criterion_unit"), t.criterion_units);
  using B = abreast::io::StabilityBlock;
  expect_same(f.doubles("stability_displacement"), joined(t.transfer, &B::displacement), "displacement");
  expect_same(f.doubles("stability_draft"), joined(t.transfer, &B::draft), "draft");
  expect_same(f.doubles("stability_equilibrium_heel"), joined(t.transfer, &B::heel), "heel");
  expect_same(f.doubles("stability_equilibrium_trim"), joined(t.transfer, &B::trim), "trim");
  expect_same(f.doubles("stability_KG"), joined(t.transfer, &B::kg), "KG");
  expect_same(f.doubles("stability_GM"), joined(t.transfer, &B::gm), "GM");
  expect_same(f.doubles("stability_GM_fluid"), joined(t.transfer, &B::gm_fluid), "GM_fluid");
  expect_same(f.doubles("stability_gz"), joined(t.transfer, &B::gz), "gz");
  expect_same(f.doubles("stability_criterion_value"), joined(t.transfer, &B::criterion_value), "criterion_value");
  expect_same(f.doubles("stability_criterion_required"), joined(t.transfer, &B::criterion_required), "criterion_required");
  std::vector<double> pass, margin;
  for (const auto& b : t.transfer) {
    for (int p : b.criterion_pass) pass.push_back(p);
    for (std::size_t s = 0; s < t.ships.size(); ++s)
      for (std::size_t k = 0; k < t.criteria.size(); ++k) margin.push_back(t.margin(b, s, k));
  }
  expect_same(f.doubles("stability_criterion_pass"), pass, "criterion_pass");
  expect_same(f.doubles("stability_criterion_margin"), margin, "criterion_margin");
  EXPECT_EQ(f.text_attribute("stability_first_failure"), t.first_failure);
  EXPECT_EQ(f.text_attribute("stability_case_file"), (d / "stab.yaml").string());
  // The transfer moves the donor's mass: a table that changes along it (not one condition copied).
  const auto disp = f.doubles("stability_displacement");
  EXPECT_NEAR(disp[2 * 4] - disp[0], 1000.0 * 1.44 * kTransferSeconds / 3600.0, 1e-9);  // ship a gains 8 kg

  EXPECT_EQ(f.strings("stability_body"), std::vector<std::string>{"barge"});
  EXPECT_EQ(f.strings("stability_body_ship"), std::vector<std::string>{"a"});
  expect_same(f.doubles("stability_run_start_h"), {kTimeH}, "run_start_h");
  const double end = kTimeH + r.summary.simulation.duration / 3600.0;
  EXPECT_NEAR(r.summary.simulation.duration, kDuration, 1e-12);
  expect_same(f.doubles("stability_run_end_h"), {end}, "run_end_h");
  expect_same(f.doubles("stability_follow_transfer"), {1.0}, "follow_transfer");
}

TEST(FloatingRunStability, RunWithoutLoadingHasNoStability) {
  const fs::path d = scratch("none");
  const abreast::io::Scenario sc = scenario(d, false);
  const abreast::study::SimulationResult r = abreast::study::run_simulation(sc);
  EXPECT_TRUE(r.stability.empty());
  const fs::path out = d / "run.nc";
  abreast::io::write_simulation(out, r.record, abreast::study::output_attributes(sc.file, r));
  const abreast::io::NetcdfReader f(out);
  for (const char* v : {"stability_time", "stability_gz", "stability_displacement", "stability_body"})
    EXPECT_FALSE(f.has_variable(v)) << v;
  EXPECT_FALSE(f.has_attribute("stability_case_file"));
}

}  // namespace
