// `abreast report RUN.nc -o report.html` (docs/design/INTERFACES.md "Command line"; docs/
// post_processing.md): a self-contained HTML page of a simulation file — motions, joint loads
// per arm, line / hawser / fender tensions, the statistics and fatigue tables the run wrote
// (study/run_answers.hpp), and, when the file has them, the loading arms' envelope and the
// bodies' mass along a cargo transfer. Drawn by scripts/abreast_report.py with /usr/bin/python3
// and matplotlib, as `abreast plot` draws its PNGs: the figures need a plotting library, and
// matplotlib is already the project's (scripts/setup.sh); the page embeds them as base64 PNGs.
// This command only checks its input and runs the script: a file that is not a simulation of
// abreast simulate (global attribute title "abreast multibody simulation") or an output whose
// directory does not exist is one line and exit 2; a missing python3 or matplotlib is exit 1
// with the package to install. The script writes the page to a temporary file beside the
// destination and renames it over it (nothing partial is left).
// The script is found at $ABREAST_REPORT_SCRIPT, next to the installed command
// (PREFIX/share/abreast/abreast_report.py), then in the source tree the command was built from.

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "cli/python_script.hpp"
#include "core/error.hpp"
#include "io/netcdf_file.hpp"
#include "io/simulation_info.hpp"

namespace abreast::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSimulationTitle = "abreast multibody simulation";  // io/simulation_output.cpp
constexpr int kScriptBadInput = 2, kScriptMissingModule = 3;            // scripts/abreast_report.py

struct Args {
  std::string file, output;
};

fs::path find_script() {
#ifdef ABREAST_REPORT_SCRIPT_BUILD
  return find_python_script("abreast_report.py", "ABREAST_REPORT_SCRIPT", ABREAST_REPORT_SCRIPT_BUILD);
#else
  return find_python_script("abreast_report.py", "ABREAST_REPORT_SCRIPT", "");
#endif
}

void run(const Args& a) {
  const std::string expected = "a simulation file of abreast simulate (RUN.nc)";
  if (!fs::exists(a.file)) throw InputError(a.file, "no such file", expected);
  const io::SimulationFileInfo info = io::read_simulation_info(a.file);  // InputError when not NetCDF
  bool titled = false;
  if (info.simulation) {
    const io::NetcdfReader nc(a.file);
    titled = nc.has_attribute("title") && nc.text_attribute("title") == kSimulationTitle;
  }
  if (!titled)
    throw InputError(a.file, fmt::format("not a simulation file (no global attribute title = \"{}\")", kSimulationTitle), expected);
  const fs::path out = fs::absolute(a.output);
  if (!fs::is_directory(out.parent_path()))
    throw InputError("-o " + a.output, "directory '" + out.parent_path().string() + "' does not exist", "an existing directory");
  require_python();
  const fs::path script = find_script();
  const int rc = run_script({kPython, script.string(), a.file, "-o", out.string()});
  if (rc == 0) return;
  if (rc == kScriptMissingModule)
    fail_environment("python3 lacks matplotlib or netCDF4: install python3-matplotlib python3-netcdf4 (scripts/setup.sh)");
  if (rc == kScriptBadInput) throw InputError(a.file, "abreast_report.py could not read it (see its message above)", expected);
  fail_environment(fmt::format("{} {} failed (exit {})", kPython, script.string(), rc));
}

const CommandRegistration kReport(42, [](CLI::App& app) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("report", "Self-contained HTML report of a simulation: motions, joint loads, tensions, "
                                           "statistics, fatigue (python3-matplotlib)");
  cmd->add_option("run", a->file, "Simulation file of abreast simulate (NetCDF)")->required();
  cmd->add_option("-o,--output", a->output, "The HTML file to write")->required();
  cmd->callback([a] { run(*a); });
});

}  // namespace
}  // namespace abreast::cli
