// `abreast simulate SCENARIO.yaml [-o RUN.nc] [--checkpoint RUN.ckpt.nc [--checkpoint-every S]
// [--resume]] [--vtk DIR] [--quiet] [--json]` (docs/design/INTERFACES.md, "Multibody simulation"): runs
// the study (study/simulation_study.hpp: the SPOOK time stepper on the scenario) and writes
// the time histories and the run summary to NetCDF. --checkpoint saves the run every
// --checkpoint-every simulated seconds (default 60) to a file written atomically; --resume
// continues from it (the same scenario only) and writes the whole output, bit for bit that
// of an unbroken run. --vtk writes the mooring lines' shapes, one VTK file per record
// (io/line_vtk.hpp).
// Progress on stderr (cli/progress.hpp): a bar with ETA on a terminal, a line every 10 %
// otherwise, nothing with --quiet. --json prints the summary as one JSON object on stdout.
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "core/error.hpp"
#include "io/line_vtk.hpp"
#include "io/scenario_yaml.hpp"
#include "io/simulation_output.hpp"
#include "study/run_answers.hpp"
#include "study/simulation_study.hpp"

namespace abreast::cli {
namespace {

struct Args {
  std::string scenario, output, checkpoint, vtk;
  double checkpoint_every = 60.0;
  bool resume = false, quiet = false, json = false;
};

void run(const Args& a) {
  const io::Scenario sc = io::read_scenario(a.scenario);
  if (!a.vtk.empty() && !sc.mooring)
    throw InputError("--vtk", "scenario '" + a.scenario + "' has no mooring lines to draw", "a scenario with `lines`");
  const std::filesystem::path out =
      a.output.empty() ? std::filesystem::path(a.scenario).filename().replace_extension(".nc") : std::filesystem::path(a.output);
  Progress progress("simulate", a.quiet);
  study::SimulationOptions options;
  options.checkpoint_path = a.checkpoint;
  if (!a.checkpoint.empty()) options.checkpoint_every = a.checkpoint_every;
  if (a.resume) options.resume_from = a.checkpoint;
  const study::SimulationResult r = study::run_simulation(sc, options, progress.callback());
  progress.finish();
  if (!a.quiet)
    for (const auto& w : r.summary.warnings) std::cerr << "abreast: warning: " << w << "\n";
  const io::OutputAttributes attributes = study::output_attributes(a.scenario, r);
  io::write_simulation(out, r.record, attributes);
  if (!a.vtk.empty()) io::write_line_vtk(a.vtk, r.record);
  if (!a.quiet) {
    const study::SimulationSummary& m = r.summary.simulation;
    std::cerr << fmt::format("simulate: {}: {}; max constraint violation {:.3g}; max energy drift {:.3g} J; {:.1f} s\n",
                             study::to_string(r.summary.termination), r.summary.message, m.constraint_violation_max,
                             m.energy_drift_max, r.summary.total_time);
    if (m.n_arms > 0) std::cerr << "simulate: " << m.arm_envelope << "\n";
    std::cerr << fmt::format("simulate: wrote {} ({} records)\n", out.string(), r.record.time.size());
    if (!r.answers.empty()) std::cerr << "simulate: " << study::answers_table(r.answers);
    if (!a.vtk.empty())
      std::cerr << fmt::format("simulate: wrote {} VTK files of the lines and lines.vtk.series to {}\n",
                               r.record.time.size(), a.vtk);
  }
  if (a.json) std::cout << attributes.summary << std::endl;
}

const CommandRegistration kSimulate(400, [](CLI::App& app) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("simulate", "Multibody time simulation of a YAML scenario (SPOOK stepper)");
  cmd->add_option("scenario", a->scenario, "Scenario file (docs/design/INTERFACES.md, 'Multibody simulation')")->required();
  cmd->add_option("-o,--output", a->output, "NetCDF output (default: the scenario's name with .nc)");
  auto* ckpt = cmd->add_option("--checkpoint", a->checkpoint,
                               "Checkpoint file, rewritten atomically every --checkpoint-every simulated seconds");
  cmd->add_option("--checkpoint-every", a->checkpoint_every, "Simulated seconds between checkpoints (default 60)")
      ->check(positive_finite())
      ->needs(ckpt);
  cmd->add_flag("--resume", a->resume, "Continue from the --checkpoint file (written for the same scenario)")->needs(ckpt);
  cmd->add_option("--vtk", a->vtk, "Directory for the mooring lines' shapes: one VTK file per record and lines.vtk.series");
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->add_flag("--json", a->json, "Print the run summary (docs/interfaces.md) as one JSON object on stdout");
  cmd->callback([a] { run(*a); });
});

}  // namespace
}  // namespace abreast::cli
