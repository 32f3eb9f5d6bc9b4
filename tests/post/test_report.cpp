// `abreast report RUN.nc -o report.html` rendered in headless Chromium (Debian's `chromium`,
// scripts/setup.sh): two short runs of the examples (the loading arm: joints and a spring; the
// mooring chain: a line with its fatigue) are reported, the pages loaded with
// `chromium --headless --no-sandbox --disable-gpu --dump-dom`, and the DOM after the page's
// own script ran is checked: every <img class="figure"> decoded (data-rendered = its natural
// size, > 0), #render-check counts them all decoded, and the sections' tables are there.
// The page is self-contained: no src= or href= other than data: URIs and #anchors.
// Skipped, saying so, only when chromium is not installed (ctest label `chromium`).
// A third run has the stability along the transfer (a barge with `loading:`): its table and
// GZ figure are there. Also: a file that is not a simulation is one line and exit 2, and
// nothing is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <vector>
#include <string>

#include "cli/run_command.hpp"

namespace {

using abreast::test::run_abreast;
using abreast::test::ScratchDir;
using abreast::test::slurp;

std::string chromium() {
#ifdef ABREAST_CHROMIUM
  if (std::filesystem::exists(ABREAST_CHROMIUM)) return ABREAST_CHROMIUM;
#endif
  return "";
}

// The DOM of `page` after load, from headless Chromium.
std::string dump_dom(const std::filesystem::path& page, const std::filesystem::path& dir) {
  const auto out = dir / "dom.html";
  std::string cmd = "'";
  cmd += chromium();
  cmd += "' --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir='";
  cmd += (dir / "chromium-profile").string();
  cmd += "' --dump-dom 'file://";
  cmd += page.string();
  cmd += "' > '";
  cmd += out.string();
  cmd += "' 2> /dev/null < /dev/null";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;
  return slurp(out);
}

// Every value of `attribute="…"` in `text`, in order (std::regex recurses per character and
// overflows the stack on the pages' base64 images: a plain scan).
std::vector<std::string> attribute_values(const std::string& text, const std::string& attribute) {
  std::vector<std::string> out;
  const std::string key = attribute + "=\"";
  for (std::size_t p = text.find(key); p != std::string::npos; p = text.find(key, p + 1)) {
    const std::size_t b = p + key.size(), e = text.find('"', b);
    if (e == std::string::npos) break;
    out.push_back(text.substr(b, e - b));
  }
  return out;
}

void check_rendered(const std::string& dom, int min_figures) {
  const std::size_t at = dom.find("<div id=\"render-check\"");
  ASSERT_NE(at, std::string::npos) << "no #render-check";
  const std::string div = dom.substr(at, dom.find('>', at) - at);
  const auto figures_v = attribute_values(div, "data-figures"), decoded_v = attribute_values(div, "data-decoded");
  ASSERT_EQ(figures_v.size(), 1u) << "the page's script did not run (no counts in #render-check): " << div;
  const int figures = std::stoi(figures_v[0]), decoded = std::stoi(decoded_v.at(0));
  EXPECT_GE(figures, min_figures);
  EXPECT_EQ(decoded, figures) << "every figure decoded";
  const auto sizes = attribute_values(dom, "data-rendered");
  EXPECT_EQ(static_cast<int>(sizes.size()), figures);
  for (std::size_t n = 0; n < sizes.size(); ++n) {
    int w = 0, h = 0;
    ASSERT_EQ(std::sscanf(sizes[n].c_str(), "%d x %d", &w, &h), 2) << sizes[n];
    EXPECT_GT(w, 100) << "figure " << n << " width";
    EXPECT_GT(h, 100) << "figure " << n << " height";
  }
}

void check_self_contained(const std::string& page) {
  for (const char* a : {"src", "href"})
    for (const std::string& v : attribute_values(page, a))
      EXPECT_TRUE(v.rfind("data:image/png;base64,", 0) == 0 || v.rfind("#", 0) == 0) << "external reference " << v.substr(0, 80);
}

std::string shortened(const std::string& example, const std::string& from, const std::string& to) {
  std::string text = slurp(std::string(ABREAST_SOURCE_DIR) + "/examples/" + example);
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from << " in " << example;
  return p == std::string::npos ? text : text.substr(0, p) + to + text.substr(p + from.size());
}

TEST(CliReport, LoadingArmAndMooringChainRenderInHeadlessChromium) {
  if (chromium().empty()) GTEST_SKIP() << "chromium is not installed (apt-get install chromium; scripts/setup.sh installs it)";
  ScratchDir d("report");
  {
    std::ofstream(d.path / "arm.yaml") << shortened("loading_arm.yaml", "duration: 4.0", "duration: 0.5");
    std::ofstream(d.path / "chain.yaml") << shortened("mooring_chain.yaml", "duration: 30.0", "duration: 10.0");
  }
  for (const char* name : {"arm", "chain"}) {
    const auto s = run_abreast(std::string("simulate ") + name + ".yaml -o " + name + ".nc --quiet", d.path);
    ASSERT_EQ(s.exit_code, 0) << s.err;
    const auto r = run_abreast(std::string("report ") + name + ".nc -o " + name + ".html", d.path);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string arm = slurp(d.path / "arm.html"), chain = slurp(d.path / "chain.html");
  check_self_contained(arm);
  check_self_contained(chain);
  const std::string arm_dom = dump_dom(d.path / "arm.html", d.path);
  check_rendered(arm_dom, 3);  // displacements, joint loads, spring force
  for (const char* id : {"run-table", "statistics-joint_force", "statistics-joint_torque", "statistics-element_force"})
    EXPECT_NE(arm_dom.find(std::string("<table id=\"") + id + "\""), std::string::npos) << id;
  EXPECT_NE(arm_dom.find("<td>coupler</td>"), std::string::npos);
  EXPECT_NE(arm_dom.find("No mooring lines in this run."), std::string::npos) << "a section without data says so";
  const std::string chain_dom = dump_dom(d.path / "chain.html", d.path);
  check_rendered(chain_dom, 1);  // line tensions
  for (const char* id : {"statistics-fairlead_tension", "statistics-anchor_tension", "fatigue-table", "rated-table"})
    EXPECT_NE(chain_dom.find(std::string("<table id=\"") + id + "\""), std::string::npos) << id;
  EXPECT_NE(chain_dom.find("<td>chain_studless</td>"), std::string::npos);
}

// The stability along the transfer (issue 14): a barge whose mass properties come from ship
// `a` of a stability case with a transfer — in the BEM case (`loading:`, the database built by
// `abreast simulate` from it) and in the scenario (following the transfer) — so RUN.nc has the
// stability_* table; the report's "Stability along the transfer" section has its table (a row
// per transfer time and ship: 6 times x 2 ships) and the GZ figure, rendered.
TEST(CliReport, StabilityAlongTheTransferTableAndGzFigureRenderInHeadlessChromium) {
  if (chromium().empty()) GTEST_SKIP() << "chromium is not installed (apt-get install chromium; scripts/setup.sh installs it)";
  ScratchDir d("report_stability");
  std::ofstream(d.path / "stab.yaml") << R"(environment: {rho: 1000.0, g: 9.81}
ships:
  - name: a
    hull: {box: {length: 2.47, beam: 0.6, depth: 0.3}}
    lightship: {mass: 148.2, center_of_gravity: [0.0, 0.0, 0.1], radii_of_gyration: [0.2, 0.7, 0.7]}
    tanks:
      - {name: T1, box: {min: [-0.3, 0.05, 0.02], max: [0.3, 0.25, 0.12]}, density: 1000.0, fill: 0.0}
  - name: b
    hull: {box: {length: 2.47, beam: 0.6, depth: 0.3}}
    lightship: {mass: 140.2, center_of_gravity: [0.0, 0.0, 0.1], radii_of_gyration: [0.2, 0.7, 0.7]}
    tanks:
      - {name: D1, box: {min: [-0.3, -0.1, 0.02], max: [0.3, 0.1, 0.12]}, density: 1000.0, fill: 0.9}
gz: {heel_deg: {start: 0, stop: 60, step: 5}, free_trim: true}
transfer: {from: b, to: a, rate_m3_per_h: 1.44, density: 1000.0, duration_h: 0.005, step_h: 0.001,
           from_tanks: [D1], to_tanks: [T1]}
)";
  std::ofstream(d.path / "bem.yaml") << R"(environment: {rho: 1000.0, g: 9.81, depth: inf}
bodies:
  - name: barge
    mesh: {box: {length: 2.47, beam: 0.6, draft: 0.1, panel_size: 0.2}}
    loading: {file: stab.yaml, ship: a}
frequencies: {start: 2.0, stop: 8.0, step: 2.0, include: [inf]}
headings_deg: [0]
)";
  std::ofstream(d.path / "run.yaml") << R"(simulation: {duration: 1.0, time_step: 0.01, output_step: 0.1}
hydrodynamics: {case: bem.yaml, database: bem.nc, radiation: none}
bodies:
  - {name: barge, hydrodynamic_body: barge, loading: {file: stab.yaml, ship: a, follow_transfer: true}}
)";
  const auto s = run_abreast("simulate run.yaml -o run.nc --quiet", d.path);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto r = run_abreast("report run.nc -o run.html", d.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = slurp(d.path / "run.html");
  check_self_contained(page);
  const std::string dom = dump_dom(d.path / "run.html", d.path);
  check_rendered(dom, 2);  // displacements or motions, the body mass, the GZ figure
  const std::size_t section = dom.find("<h2 id=\"transfer\">Stability along the transfer</h2>");
  ASSERT_NE(section, std::string::npos);
  const std::size_t table = dom.find("<table id=\"stability-table\"", section);
  ASSERT_NE(table, std::string::npos) << "the stability table";
  const std::string rows = dom.substr(table, dom.find("</table>", table) - table);
  std::size_t n = 0;
  for (std::size_t p = rows.find("<tr>"); p != std::string::npos; p = rows.find("<tr>", p + 1)) ++n;
  EXPECT_EQ(n, 1u + 6u * 2u) << "a header and a row per transfer time (0 ... 0.005 h by 0.001 h) and ship";
  EXPECT_NE(rows.find("<td>yes</td>"), std::string::npos) << "the run's part of the transfer is marked";
  EXPECT_NE(dom.find("alt=\"GZ along the transfer: curves at several transfer times, per ship\"", section), std::string::npos);
}

TEST(CliReport, NotASimulationFileIsOneLineAndExit2) {
  ScratchDir d("report_bad");
  std::ofstream(d.path / "x.nc") << "not netcdf";
  const auto r = run_abreast("report x.nc -o r.html", d.path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("abreast: error: x.nc:"), std::string::npos) << r.err;
  // A checkpoint is NetCDF with a `time`-less record, and not a simulation file.
  const std::string example = std::string(ABREAST_SOURCE_DIR) + "/examples/mooring_chain.yaml";
  ASSERT_EQ(run_abreast("simulate " + example + " -o run.nc --checkpoint ck.nc --checkpoint-every 10 --quiet", d.path).exit_code, 0);
  const auto c = run_abreast("report ck.nc -o r.html", d.path);
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_EQ(c.err, "abreast: error: ck.nc: not a simulation file (no global attribute title = \"abreast multibody "
                   "simulation\") (expected a simulation file of abreast simulate (RUN.nc))\n");
  EXPECT_FALSE(std::filesystem::exists(d.path / "r.html"));
}

}  // namespace
