// The answers of a run (study/run_answers.hpp): the window (the t = 0 record and the wave ramp
// left out), statistics and fatigue of given series against closed forms, the fatigue keys of
// the scenario (io/scenario_fatigue.hpp) and their errors, and the table `abreast simulate`
// writes into RUN.nc recomputed from the file's own time series.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "cli/run_command.hpp"
#include "core/error.hpp"
#include "io/netcdf_file.hpp"
#include "io/scenario_yaml.hpp"
#include "post/statistics.hpp"
#include "study/run_answers.hpp"

namespace {

using abreast::study::AnswerSeries;

// x(t) = 5 + 2 cos(2π t / 10) sampled every 0.5 s on [0, 1000] s, with x(0) spoiled (the
// initial record) and the window from t = 100 s (a "ramp"): from t = 100 s (a peak) to 1000 s
// (a peak) it is 90 whole periods: mean 5 + 2/1801 (the extra peak sample), min 3, max 7,
// 90 up-crossings, and fatigue 90 (4/MBL)^M / K.
TEST(RunAnswers, WindowStatisticsAndFatigueOfAGivenSeries) {
  std::vector<double> t, x;
  for (int i = 0; i <= 2000; ++i) {
    t.push_back(0.5 * i);
    x.push_back(5.0 + 2.0 * std::cos(2.0 * std::numbers::pi * 0.5 * i / 10.0));
  }
  x[0] = 1e9;
  abreast::io::FatigueSpec f{"fairlead_tension", "l1", 100.0, {}};
  ASSERT_TRUE(abreast::post::TnCurve::preset("chain_stud", f.curve));
  const auto a = abreast::study::run_answers(t, {AnswerSeries{"fairlead_tension", "l1", "", "N", x}}, {f}, 100.0);
  EXPECT_EQ(a.start_time, 100.0);
  EXPECT_EQ(a.end_time, 1000.0);
  ASSERT_EQ(a.statistics.size(), 1u);
  const auto& s = a.statistics[0];
  EXPECT_NEAR(s.values[0], 5.0 + 2.0 / 1801.0, 1e-12);
  EXPECT_NEAR(s.values[2], 3.0, 1e-12);
  EXPECT_NEAR(s.values[3], 7.0, 1e-12);
  EXPECT_EQ(s.up_crossings, 90);
  EXPECT_NEAR(s.values[4], s.values[0] + s.values[1] * std::sqrt(2.0 * std::log(90.0)), 1e-12);
  // The standard errors are post::sampling_error's of the window's samples.
  const auto e = abreast::post::sampling_error(std::span<const double>(x).subspan(200));
  EXPECT_EQ(s.values[5], e.mean);
  EXPECT_EQ(s.values[6], e.std);
  ASSERT_EQ(a.fatigue.size(), 1u);
  const double expected = 90.0 * std::pow(4.0 / 100.0, 3.36) / 1000.0;
  EXPECT_NEAR(a.fatigue[0].damage, expected, 1e-9 * expected);
  EXPECT_NEAR(a.fatigue[0].damage_per_hour, expected * 3600.0 / 900.0, 1e-9 * expected);
  EXPECT_EQ(a.fatigue[0].tn_curve, "chain_stud");
}

std::string chain_scenario(const std::string& line_type_extra, const std::string& forces) {
  return "simulation: {duration: 1.0, time_step: 0.02, output_step: 0.1, gravity: [0, 0, -9.81]}\n"
         "environment: {rho: 1025.0, depth: 50.0}\n"
         "bodies:\n  - {name: b, mass: 1000.0, inertia: [1, 1, 1], position: [0, 0, -5]}\n" +
         forces +
         "line_types:\n  - {name: chain, diameter: 0.1, mass_per_length: 150.0, EA: 8.0e8, mbl: 6.0e6" + line_type_extra +
         "}\nline_settle: false\n"
         "lines:\n  - {name: c1, segments: [{type: chain, length: 420.0, elements: 10}], anchor: [-400.0, 0.0, -50.0],\n"
         "     fairlead: {body: ground, point: [0.0, 0.0, -5.0]}}\n";
}

std::string error_of(const std::string& text) {
  try {
    (void)abreast::io::parse_scenario(text, "s.yaml");
  } catch (const abreast::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RunAnswers, FatigueKeysOfLineTypesAndHawsers) {
  const std::string hawser =
      "forces:\n  - {type: hawser, name: h1, body1: ground, point1: [0, 0, 0], body2: b, point2: [0, 0, -5], "
      "curve: [[0, 0], [1, 1e6]], mbl: 2.0e6, fatigue: {tn_curve: {M: 4.0, K: 500}}}\n";
  const auto sc = abreast::io::parse_scenario(chain_scenario(", fatigue: {tn_curve: chain_stud}", hawser), "s.yaml");
  ASSERT_EQ(sc.fatigue.size(), 2u);
  EXPECT_EQ(sc.fatigue[0].quantity, "fairlead_tension");
  EXPECT_EQ(sc.fatigue[0].item, "c1");
  EXPECT_EQ(sc.fatigue[0].mbl, 6.0e6);
  EXPECT_EQ(sc.fatigue[0].curve.name, "chain_stud");
  EXPECT_EQ(sc.fatigue[1].quantity, "element_force");
  EXPECT_EQ(sc.fatigue[1].item, "h1");
  EXPECT_EQ(sc.fatigue[1].curve.M, 4.0);
  EXPECT_NEAR(sc.fatigue[1].curve.K(0.5), 500.0, 1e-9);
  // Default: studless chain.
  EXPECT_EQ(abreast::io::parse_scenario(chain_scenario("", ""), "s.yaml").fatigue.at(0).curve.name, "chain_studless");
  // Errors name the file and line.
  EXPECT_EQ(error_of(chain_scenario(", fatigue: {tn_curve: polyester}", "")),
            "s.yaml:6: unknown T-N curve 'polyester' in key 'tn_curve' in key 'fatigue' in line_types[0] (expected one of "
            "chain_studless, chain_stud, wire_six_strand, wire_spiral, or {M, K})");
  EXPECT_NE(error_of(chain_scenario(", fatigue: {tn_curve: {M: -1, K: 5}}", "")).find("s.yaml:6: key 'M'"), std::string::npos);
  const std::string no_mbl =
      "forces:\n  - {type: hawser, body1: ground, point1: [0, 0, 0], body2: b, point2: [0, 0, -5], "
      "curve: [[0, 0], [1, 1e6]], fatigue: {tn_curve: chain_stud}}\n";
  EXPECT_NE(error_of(chain_scenario("", no_mbl)).find("s.yaml:6: key 'fatigue' in forces[0] without 'mbl'"), std::string::npos)
      << error_of(chain_scenario("", no_mbl));  // line 6: the fatigue value, on the entry's second line
}

double mean_after_first(const std::vector<double>& v, std::size_t n, std::size_t k) {
  double s = 0.0;
  std::size_t c = 0;
  for (std::size_t i = 1; i < v.size() / n; ++i) s += v[i * n + k], ++c;
  return s / static_cast<double>(c);
}

// `abreast simulate examples/mooring_chain.yaml`: RUN.nc holds dim statistic (mean … mpm), the
// line's rows, and its fatigue; the file's own fairlead_tension gives the same mean and max.
TEST(RunAnswers, SimulateWritesTheTableIntoTheRunFile) {
  abreast::test::ScratchDir d("run_answers");
  const std::string example = std::string(ABREAST_SOURCE_DIR) + "/examples/mooring_chain.yaml";
  const auto r = abreast::test::run_abreast("simulate " + example + " -o run.nc --json", d.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("fairlead_tension chain1"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("\"answers\": {\"start_time\""), std::string::npos);
  const abreast::io::NetcdfReader nc(d.path / "run.nc");
  EXPECT_EQ(nc.strings("statistic"), (std::vector<std::string>{"mean", "std", "min", "max", "mpm", "mean_standard_error",
                                                                "std_standard_error"}));
  const auto names = nc.strings("answer");
  ASSERT_EQ(names, (std::vector<std::string>{"fairlead_tension:chain1:", "anchor_tension:chain1:"}));
  const auto s = nc.doubles("answer_statistics");
  const auto ft = nc.doubles("fairlead_tension");
  EXPECT_NEAR(s[0], mean_after_first(ft, 1, 0), 1e-9 * s[0]);
  double mx = 0.0;
  for (std::size_t i = 1; i < ft.size(); ++i) mx = std::max(mx, ft[i]);
  EXPECT_EQ(s[3], mx);
  EXPECT_EQ(nc.strings("fatigue_item"), (std::vector<std::string>{"fairlead_tension:chain1"}));
  EXPECT_GT(nc.doubles("fatigue_damage_per_hour").at(0), 0.0);
  // Rated loads (io/scenario_rated.hpp): the chain's fairlead and anchor tension against
  // MBL / 1.67, the design load the larger of the window's max and MPM.
  EXPECT_EQ(nc.strings("rated_item"), (std::vector<std::string>{"fairlead_tension:chain1", "anchor_tension:chain1"}));
  const double mbl = nc.doubles("line_mbl").at(0);
  EXPECT_EQ(nc.doubles("rated_load"), (std::vector<double>{mbl, mbl}));
  const auto design = nc.doubles("rated_design"), util = nc.doubles("rated_utilisation");
  EXPECT_EQ(design.at(0), std::max(s[3], s[4]));
  EXPECT_DOUBLE_EQ(util.at(0), design[0] / (mbl / 1.67));
  EXPECT_EQ(nc.doubles("rated_pass").at(0), util[0] <= 1.0 ? 1.0 : 0.0);  // (an int variable, read as doubles)
  EXPECT_NE(r.out.find("\"rated\": [{\"name\": \"fairlead_tension:chain1\""), std::string::npos);
  EXPECT_NE(r.err.find("rated load"), std::string::npos) << r.err;
}

}  // namespace
