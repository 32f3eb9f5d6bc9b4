// The multibody time-domain study (`abreast simulate`, the Python module): from a parsed
// scenario to the recorded time histories, with no parsing, printing or file output. It
// builds one mbd::Simulator (SPOOK stepper, docs/multibody.md), takes
// round(duration / time_step) steps and records the state at t = 0, every output_step and
// at the last step (io/simulation_output.hpp). Along the way it tracks what the summary
// reports: the largest constraint violation and the total-energy drift over every step.
// Checkpoints (io/checkpoint.hpp): with checkpoint_path it saves the simulator's data, the
// record so far and these statistics every checkpoint_every simulated seconds (and when the
// wall-time limit stops the run, before the extra record of that stop); resume_from
// continues such a run from its checkpoint, refusing another scenario, and the record it
// returns is bit for bit that of the run never stopped (tests/study/test_checkpoint.cpp).
// Mooring lines: the record at t = 0 takes the settled lines' outputs from the scenario
// (io::MooringScenario); the summary counts the lines and their contact-set failures, and warns
// for a line that had not settled.
// Depends on: io (scenario, simulation record, checkpoint), mbd, mooring (the line's outputs).
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "io/scenario_yaml.hpp"
#include "io/simulation_output.hpp"
#include "study/linearise.hpp"
#include "study/progress.hpp"
#include "study/summary.hpp"

namespace abreast::study {

struct RestState;  // study/equilibrium.hpp

struct SimulationOptions {
  /// Stop at the first step whose state (positions, velocities, energy) is NaN or Inf,
  /// after recording it (termination diverged). false: run to the end regardless.
  bool stop_on_non_finite = true;
  /// Wall-clock budget, s: the run stops after the step that passes it (recorded;
  /// termination wall_time_limit). +inf: none.
  double max_wall_time_s = std::numeric_limits<double>::infinity();
  /// The progress callback is called at most this many times after done = 0 (≥ 1):
  /// total = min(steps, progress_updates), one call per batch of steps.
  int progress_updates = 1000;
  /// Where to write checkpoints (io/checkpoint.hpp); empty: none.
  std::string checkpoint_path;
  /// Simulated seconds between checkpoints (rounded to whole steps, at least one; > 0);
  /// +inf: only when the wall-time limit stops the run. No checkpoint after the last step.
  double checkpoint_every = std::numeric_limits<double>::infinity();
  /// A checkpoint of the same scenario (text, database, abreast version) to continue from;
  /// empty: start at t = 0. May be checkpoint_path itself.
  std::string resume_from;
  /// The static equilibrium to start from instead of relaxing (a scenario with
  /// `simulation.equilibrium`): the rest_state of an earlier run of the same scenario but its
  /// `waves` (study/equilibrium.hpp "Reuse"; the caller vouches for that, as run_sweep does by
  /// a digest). The summary reports its relaxation. Null: relax.
  std::shared_ptr<const RestState> rest_state;

  /// True when the options can be used; otherwise false and, if `why` is given, the reason.
  bool is_valid(std::string* why = nullptr) const;
};

struct SimulationResult {
  io::SimulationRecord record;
  Summary summary;
  /// Statistics and fatigue of the run (study/run_answers.hpp); also summary.answers_json.
  io::RunAnswers answers;
  /// The stability along the transfer when the bodies have `loading:` with a transfer
  /// (study/transfer_stability.hpp); empty otherwise.
  io::RunStability stability;
  /// The connections linearised at the static equilibrium (study/linearise.hpp): with floating
  /// bodies and `simulation.equilibrium`; not on a resumed run, whose record.connection_stiffness
  /// (the matrix on the record's floating DOFs) comes from the checkpoint.
  std::optional<ConnectionStiffness> connection_stiffness;
  /// The static equilibrium the run started from (relaxed or given); null without one.
  std::shared_ptr<const RestState> rest_state;
};

/// Runs scenario `s` (io::read_scenario). Throws abreast::InputError for a model the
/// simulator rejects (naming the scenario file), for a checkpoint that is not one of this
/// scenario or a checkpoint directory that does not exist, std::invalid_argument for
/// invalid options. Resumed, the progress callback gets done = 0, then at once the batches
/// the checkpoint had done, with detail "resumed at t = … s (step …)" (study/progress.hpp).
SimulationResult run_simulation(const io::Scenario& s, const SimulationOptions& options = {},
                                const ProgressCallback& progress = {});

/// The output file's attributes for a run of scenario file `scenario_file` with summary
/// `s` (time step, summary JSON, flat summary attributes, warnings), for io::write_simulation.
io::OutputAttributes output_attributes(const std::string& scenario_file, const Summary& s);
/// The same with the run's answers (written into the file).
io::OutputAttributes output_attributes(const std::string& scenario_file, const SimulationResult& r);

}  // namespace abreast::study
