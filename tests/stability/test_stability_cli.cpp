// `abreast stability CASE.yaml --json` (src/cli/stability.cpp, study/stability_study.*): a box
// ship without tanks floats at T = m/(ρLB) with GM = T/2 + B²/(12T) − KG (closed form, to
// 1e-9 m), its curves of form have TPC = ρLB/100 and KB = T/2, the JSON carries the keys of
// docs/design/INTERFACES.md, a transfer conserves mass;
// bad input (a fill outside 0-100 %, a tank outside the hull, a condition that sinks the ship,
// an unknown key) is one line naming file, line and key, exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <string>

#include "cli/run_command.hpp"

namespace {

using abreast::test::run_abreast;
using abreast::test::ScratchDir;

const std::string kCase = R"(environment: {rho: 1025.0, g: 9.81}
ships:
  - name: barge
    hull: {box: {length: 100.0, beam: 20.0, depth: 12.0}}
    lightship: {mass: 1.025e7, center_of_gravity: [0.0, 0.0, 4.0]}
  - name: tanker
    hull: {box: {length: 120.0, beam: 24.0, depth: 15.0}}
    lightship: {mass: 1.5e7, center_of_gravity: [0.0, 0.0, 6.0]}
    tanks:
      - {name: T1, box: {min: [-40, -8, 1], max: [0, 8, 11]}, density: 470.0, fill: 0.5}
      - {name: T2, box: {min: [0, -8, 1], max: [40, 8, 11]}, density: 470.0, fill: 0.1}
gz: {heel_deg: {start: 0, stop: 60, step: 2}}
transfer: {from: tanker, to: barge, rate_m3_per_h: 0.001, density: 470.0, duration_h: 1.0, step_h: 1.0,
           from_tanks: [T1], to_tanks: []}
)";

double number_after(const std::string& json, const std::string& key, std::size_t from = 0) {
  const std::size_t at = json.find("\"" + key + "\": ", from);
  if (at == std::string::npos) return std::nan("");
  return std::stod(json.substr(at + key.size() + 4));
}

std::string write(const ScratchDir& d, const std::string& text) {
  std::ofstream(d.path / "case.yaml") << text;
  return "stability case.yaml";
}

TEST(StabilityCli, BoxShipFloatsAtTheClosedFormDraftAndGM) {
  ScratchDir d("stability_cli");
  // The transfer's receiver takes no tank here: use a case without the transfer.
  std::string text = kCase.substr(0, kCase.find("transfer:")) + "curves_of_form: {start: 2.0, stop: 6.0, step: 2.0}\n";
  const auto r = run_abreast(write(d, text) + " --json", d.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double T = 1.025e7 / (1025.0 * 100.0 * 20.0), gm = T / 2 + 400.0 / (12 * T) - 4.0;
  // Curves of form of the box barge: TPC = ρLB/100 at every draft, KB = T/2.
  const std::size_t tpc = r.out.find("\"TPC\": [");
  ASSERT_NE(tpc, std::string::npos) << r.out.substr(0, 400);
  EXPECT_NEAR(std::stod(r.out.substr(tpc + 8)), 1025.0 * 100.0 * 20.0 / 100.0, 1e-6);
  const std::size_t kb = r.out.find("\"KB\": [");
  ASSERT_NE(kb, std::string::npos);
  EXPECT_NEAR(std::stod(r.out.substr(kb + 7)), 1.0, 1e-12) << "KB = T/2 at T = 2 m";
  EXPECT_NEAR(number_after(r.out, "draft"), T, 1e-9);
  EXPECT_NEAR(number_after(r.out, "GM"), gm, 1e-9);
  EXPECT_NEAR(number_after(r.out, "GM_fluid"), gm, 1e-9) << "no tanks, no free surface";
  for (const char* key : {"\"displacement\"", "\"heel_deg\"", "\"trim_deg\"", "\"KG\"", "\"gz\"", "\"GZ\"", "\"criteria\"",
                          "\"required\"", "\"pass\"", "\"transfer\""})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  // The tanker's free surfaces cost it GM.
  const std::size_t tanker = r.out.find("\"name\": \"tanker\"");
  ASSERT_NE(tanker, std::string::npos);
  EXPECT_LT(number_after(r.out, "GM_fluid", tanker), number_after(r.out, "GM", tanker));
}

TEST(StabilityCli, TransferConservesMass) {
  ScratchDir d("stability_transfer");
  std::string text = kCase;
  text.replace(text.find("to_tanks: []"), 12, "to_tanks: []");
  // A receiver tank for the cargo: give the barge one.
  text.replace(text.find("    lightship: {mass: 1.025e7"), 0,
               "    tanks: [{name: B1, box: {min: [-10, -5, 1], max: [10, 5, 9]}, density: 470.0, fill: 0.0}]\n");
  text.replace(text.find("to_tanks: []"), 12, "to_tanks: [B1]");
  text.replace(text.find("rate_m3_per_h: 0.001"), 20, "rate_m3_per_h: 400.0");
  const auto r = run_abreast(write(d, text) + " --json", d.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::size_t tr = r.out.find("\"transfer\": [");
  ASSERT_NE(tr, std::string::npos);
  const std::size_t t1 = r.out.find("\"time_h\": 1", tr);
  ASSERT_NE(t1, std::string::npos);
  const double m0 = number_after(r.out, "displacement", tr) + number_after(r.out, "displacement", r.out.find("\"tanker\"", tr));
  const double m1 = number_after(r.out, "displacement", t1) + number_after(r.out, "displacement", r.out.find("\"tanker\"", t1));
  EXPECT_NEAR(m1, m0, 1e-9 * m0);
  EXPECT_NEAR(number_after(r.out, "displacement", t1) - number_after(r.out, "displacement", tr), 400.0 * 470.0, 1e-6)
      << "the barge gains what the tanker loses";
}

TEST(StabilityCli, BadInputIsOneLineWithFileLineAndKey) {
  ScratchDir d("stability_bad");
  const auto error_of = [&](const std::string& from, const std::string& to) {
    std::string text = kCase.substr(0, kCase.find("transfer:"));
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const auto r = run_abreast(write(d, text), d.path);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    return r.err;
  };
  EXPECT_NE(error_of("fill: 0.5", "fill: 1.5").find("case.yaml:10: key 'fill' in ships[1].tanks[0] is 1.5 (expected a "
                                                  "fraction 0-1 of the tank's volume)"),
            std::string::npos);
  EXPECT_NE(error_of("max: [0, 8, 11]", "max: [0, 30, 11]").find("case.yaml:10: tank 'T1' of ships[1] reaches outside the hull"),
            std::string::npos);
  EXPECT_NE(error_of("mass: 1.025e7", "mass: 1.025e9").find("case.yaml:3: the loading condition of ships[0]"),
            std::string::npos);
  EXPECT_NE(error_of("gz:", "gx:").find("case.yaml:12: unknown key 'gx' in the case"), std::string::npos);
}

}  // namespace
