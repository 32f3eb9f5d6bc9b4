// `abreast plot OUT.nc [--reference OTHER.nc] -o DIR [--omega W]`: PNG figures of a
// results file (diagonal A and B, |F| per DOF and heading, RAOs, |η| per gauge, the |η| map
// when the file has one) drawn by scripts/abreast_plot.py with /usr/bin/python3 and
// matplotlib. `abreast plot RUN.nc -o DIR [--kernel RADIATING,INFLUENCED]` on a simulation
// file of floating bodies: the retardation kernels K_ii(t) (one panel per DOF, a curve per
// body; --kernel adds one pair, DOF names of the file's radiating_dof), the motion and each
// force component against time. A simulation without floating-body output (no motion, no
// kernels), --kernel on a file without kernels or with a name it lacks, and --reference or
// --omega with a simulation file are bad input. `abreast plot STAB.nc -o DIR` on a stability
// file of `abreast stability -o` (global attribute title "abreast stability"): GZ curves (per
// ship, or per transfer step), draft/heel/trim/GM and the criteria margins against time;
// --reference, --omega and --kernel do not apply. The files are checked here first (bad input:
// exit 2); a missing python3 or matplotlib is exit 1 with the package to install.
// The script is found, in order, at $ABREAST_PLOT_SCRIPT, next to the installed command
// (PREFIX/share/abreast/abreast_plot.py), then in the source tree the command was built from.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "cli/python_script.hpp"
#include "cli/options.hpp"
#include "core/error.hpp"
#include "io/dataset.hpp"
#include "io/simulation_info.hpp"
#include "io/stability_output.hpp"

namespace abreast::cli {
namespace {

namespace fs = std::filesystem;

// Exit codes of abreast_plot.py: 2 bad input file, 3 a Python module is missing.
constexpr int kScriptBadInput = 2;
constexpr int kScriptMissingModule = 3;

struct Args {
  std::string file, reference, output, kernel;
  double omega = std::numeric_limits<double>::quiet_NaN();
};

fs::path find_script() {
#ifdef ABREAST_PLOT_SCRIPT_BUILD
  return find_python_script("abreast_plot.py", "ABREAST_PLOT_SCRIPT", ABREAST_PLOT_SCRIPT_BUILD);
#else
  return find_python_script("abreast_plot.py", "ABREAST_PLOT_SCRIPT", "");
#endif
}

void check_results(const std::string& file, const std::string& where) {
  if (!fs::exists(file)) throw InputError(where, "no such file", "a results file written by abreast solve");
  (void)io::read_netcdf(file);  // InputError naming the file and what is missing
}

// A simulation file: what it must hold for the figures asked (file header).
void check_simulation(const Args& a, const io::SimulationFileInfo& info) {
  const std::string kind =
      "a simulation file of floating bodies (abreast simulate with hydrodynamics) or with mooring lines";
  if (!info.motion && info.kernel_dofs.empty() && !info.lines)
    throw InputError(a.file,
                     "a simulation without floating bodies or mooring lines: no 'motion', 'retardation_kernel' or "
                     "'node_position' to plot",
                     kind);
  if (!a.reference.empty()) throw InputError("--reference", "applies to results files of abreast solve, not to a simulation", "no --reference");
  if (!std::isnan(a.omega)) throw InputError("--omega", "applies to results files of abreast solve, not to a simulation", "no --omega");
  if (a.kernel.empty()) return;
  if (info.kernel_dofs.empty())
    throw InputError(a.file, "no variable 'retardation_kernel' for --kernel (a run with radiation: none)",
                     "a simulation with radiation convolution or state_space");
  const auto comma = a.kernel.find(',');
  std::string list;
  for (const auto& d : info.kernel_dofs) list += (list.empty() ? "" : ", ") + d;
  if (comma == std::string::npos || a.kernel.find(',', comma + 1) != std::string::npos)
    throw InputError("--kernel " + a.kernel, "not a pair of DOF names", "RADIATING,INFLUENCED, e.g. " + info.kernel_dofs.front() + "," + info.kernel_dofs.back());
  for (const std::string& name : {a.kernel.substr(0, comma), a.kernel.substr(comma + 1)}) {
    bool found = false;
    for (const auto& d : info.kernel_dofs) found = found || d == name;
    if (!found) throw InputError("--kernel " + a.kernel, "the file's kernels have no DOF '" + name + "'", "one of: " + list);
  }
}

void run(const Args& a) {
  if (!fs::exists(a.file))
    throw InputError(a.file, "no such file",
                     "a results file of abreast solve, a simulation file of abreast simulate or a stability file of abreast "
                     "stability");
  const bool stability = io::is_stability_file(a.file);
  const io::SimulationFileInfo info = stability ? io::SimulationFileInfo{} : io::read_simulation_info(a.file);
  if (stability) {
    for (const auto& [option, given] : {std::pair{"--reference", !a.reference.empty()}, {"--omega", !std::isnan(a.omega)},
                                        {"--kernel", !a.kernel.empty()}})
      if (given) throw InputError(option, "does not apply to a stability file of abreast stability", std::string("no ") + option);
  } else if (info.simulation) {
    check_simulation(a, info);
  } else {
    if (!a.kernel.empty()) throw InputError("--kernel", "applies to simulation files of abreast simulate", "a simulation file, or no --kernel");
    check_results(a.file, a.file);
  }
  if (!a.reference.empty()) check_results(a.reference, "--reference " + a.reference);
  std::error_code ec;
  fs::create_directories(a.output, ec);
  if (ec || !fs::is_directory(a.output)) throw InputError("-o " + a.output, "cannot create the directory", "a writable directory");
  require_python();
  const fs::path script = find_script();
  std::vector<std::string> args = {kPython, script.string(), a.file, "-o", a.output};
  if (!a.reference.empty()) args.insert(args.end(), {"--reference", a.reference});
  if (!std::isnan(a.omega)) args.insert(args.end(), {"--omega", fmt::format("{:.17g}", a.omega)});
  if (!a.kernel.empty()) args.insert(args.end(), {"--kernel", a.kernel});
  const int rc = run_script(args);
  if (rc == 0) return;
  if (rc == kScriptMissingModule) fail_environment("python3 lacks matplotlib or netCDF4: install python3-matplotlib python3-netcdf4 (scripts/setup.sh)");
  if (rc == kScriptBadInput)
    throw InputError(a.file, "abreast_plot.py could not plot it (see its message above)",
                     stability         ? "a stability file of abreast stability"
                     : info.simulation ? "a simulation file of abreast simulate"
                                       : "a results file written by abreast solve");
  fail_environment(fmt::format("{} {} failed (exit {})", kPython, script.string(), rc));
}

void setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("plot", "PNG figures of A, B, |F|, RAO and free-surface elevation, of a simulation's "
                                         "K(t), motion and forces, or of a stability file's GZ curves and transfer "
                                         "(python3-matplotlib)");
  cmd->add_option("results", a->file,
                  "Results file of abreast solve, simulation file of abreast simulate or stability file of abreast "
                  "stability (NetCDF)")
      ->required();
  cmd->add_option("--reference", a->reference, "Results file drawn dashed for comparison (e.g. one body alone)");
  cmd->add_option("-o,--output", a->output, "Directory for the PNG files")->required();
  cmd->add_option("--omega", a->omega, "Frequency of the elevation map, rad/s (files hold one: a warning when it differs)")
      ->check(positive_finite());
  cmd->add_option("--kernel", a->kernel,
                  "Simulation files: also draw K(t) of one pair, RADIATING,INFLUENCED DOF names (e.g. flng__Heave,lngc__Heave)");
  cmd->callback([a] { run(*a); });
}

const CommandRegistration kPlot(41, setup);

}  // namespace
}  // namespace abreast::cli
