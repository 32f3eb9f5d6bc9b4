// `abreast report RUN.nc -o report.html` rendered in headless Chromium (Debian's `chromium`,
// scripts/setup.sh): two short runs of the examples (the loading arm: joints and a spring; the
// mooring chain: a line with its fatigue) are reported, the pages loaded with
// `chromium --headless --no-sandbox --disable-gpu --dump-dom`, and the DOM after the page's
// own script ran is checked: every <img class="figure"> decoded (data-rendered = its natural
// size, > 0), #render-check counts them all decoded, and the sections' tables are there.
// The page is self-contained: no src= or href= other than data: URIs and #anchors.
// Skipped, saying so, only when chromium is not installed (ctest label `chromium`).
// Also: a file that is not a simulation is one line and exit 2, and nothing is written.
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
