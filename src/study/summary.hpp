// What a study used and how it ended (the Summary of Ceres' Solve(options, problem,
// &summary)): returned by study::run_frequency_study and study::run_simulation, printed by
// `abreast solve|simulate --json` and stored in the results' NetCDF global attributes
// (`summary` holds to_json(); docs/interfaces.md lists the keys).
// Times are wall-clock seconds (std::chrono::steady_clock); peak memory is the process's
// maximum resident set (getrusage ru_maxrss), so it includes whatever ran before the study.
// Depends on: nothing (io/json_writer for to_json in the implementation).
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace abreast::study {

/// How a run ended. A run that cannot start or meets bad input throws instead
/// (abreast::InputError); a returned summary is one of these.
enum class Termination {
  completed,        ///< every frequency / every time step done
  wall_time_limit,  ///< stopped after the item that passed Options::max_wall_time_s
  diverged,         ///< simulation: the state became NaN or Inf; stopped there
};
/// "completed", "wall_time_limit", "diverged".
const char* to_string(Termination t);

/// What `irregular_frequency_lid` gave one body.
struct LidChoice {
  std::string body;
  bool lid = false;    ///< an interior waterplane lid is in the problem
  int n_panels = 0;    ///< its panels (without the waterline ring, mesh/lid.hpp)
  /// Why: "surface-piercing: lid meshed on the waterplane", "lid mesh given with the body",
  /// "no waterline (submerged): no waterplane to close", "irregular_frequency_lid: off".
  std::string reason;
};

/// The frequency-domain part of a Summary (study = "frequency").
struct FrequencySummary {
  std::string formulation;           ///< source | direct
  std::string precision;             ///< double | single
  std::string irregular_frequency_lid;  ///< the case's setting: auto | on | off
  bool symmetry_x0 = false;          ///< the solver used the plane x = 0
  bool symmetry_y0 = false;          ///< ... y = 0
  std::string symmetry;              ///< "none", "x = 0", "y = 0" or "x = 0 and y = 0"
  std::vector<LidChoice> lids;       ///< per body, in body order
  int n_damping_lids = 0;            ///< damping_lid patches
  int n_damping_lid_panels = 0;
  int n_bodies = 0;
  int n_panels = 0;                  ///< hull panels, all bodies, meshes expanded
  int n_lid_panels = 0;              ///< waterplane and damping lid panels
  /// Unknowns of the boundary problem: hull + lid panels (source: σ on each), hull panels
  /// (direct: φ; its lid panels add collocation rows, not unknowns).
  int n_unknowns = 0;
  int n_symmetry_blocks = 1;         ///< independent systems per frequency (1, 2 or 4)
  int block_rows = 0;                ///< rows of each block's system (LU of rows × unknowns)
  int block_unknowns = 0;            ///< unknowns of each block
  int n_frequencies = 0;             ///< solved (fewer than asked when stopped early)
  int n_frequencies_requested = 0;
  int n_headings = 0;
  int n_radiating_dofs = 0;          ///< radiation problems per frequency
  int n_gauges = 0;                  ///< free-surface points
  bool free_surface_grid = false;    ///< the grid was computed
  bool drift = false;                ///< mean drift forces computed
  // Timings, s.
  double frequency_time_mean = 0.0;  ///< one frequency: BEM, motions, elevation, drift
  double frequency_time_max = 0.0;
  double assembly_time = 0.0;        ///< summed over frequencies (bem::SolveTimings)
  double factorisation_time = 0.0;   ///< LU, summed
  double solution_time = 0.0;        ///< right-hand sides, solves, forces, summed
  double motion_time = 0.0;          ///< equation of motion (RAO), summed
  double elevation_time = 0.0;       ///< free-surface elevation at the gauges, summed
  double drift_time = 0.0;           ///< mean drift forces, summed
  double grid_time = 0.0;            ///< the free-surface grid's extra frequency
  // Memory (study/solve_memory.hpp), per process.
  double memory_estimate_mb = 0.0;   ///< estimated peak resident set, MiB
  std::string memory_estimate;       ///< the estimate's terms
  double memory_limit_mb = 0.0;      ///< what the process could use, MiB (0: unknown)
  std::string memory_limit;          ///< where that limit came from
  // The linear solve (bem::SolverOptions::linear_solver, bem/fast_solve.hpp); in the JSON
  // only for a fast method (mixed | reuse).
  std::string linear_solver = "dense";  ///< dense | mixed | reuse
  double linear_solver_tolerance = 0.0; ///< relative residual target ×10 (fast methods)
  int linear_solver_max_iterations = 0; ///< Krylov basis size of reuse (the memory estimate; not in the JSON)
  int factorisations = 0;               ///< LU factorisations (single or double), all frequencies and blocks
  int linear_iterations = 0;            ///< refinement steps (mixed) or GMRES iterations (reuse), summed
  int linear_iterations_max = 0;        ///< the most at one frequency
  double linear_residual_max = 0.0;     ///< largest ‖b − A x‖₂/‖b‖₂ of a column at any frequency
  int linear_fallbacks = 0;             ///< blocks solved by the double LU because the fast path failed
  int reused_factorisations = 0;        ///< frequencies preconditioned by an earlier frequency's LU (reuse)
  /// One line per frequency: "omega = 0.5 rad/s: 1 LU, 2 iterations, residual 1.2e-08[, fallback]".
  std::vector<std::string> linear_solver_log;
};

/// The time-domain part of a Summary (study = "simulation").
struct SimulationSummary {
  int n_bodies = 0, n_joints = 0;
  long n_steps = 0;                  ///< steps taken
  long n_steps_requested = 0;        ///< round(duration / time_step)
  double time_step = 0.0;            ///< s
  double duration = 0.0;             ///< s, simulated (t at the last step)
  double duration_requested = 0.0;   ///< s
  int n_records = 0;                 ///< time records in the output
  /// max over every step of max |g| over the hard joint rows (m or rad).
  double constraint_violation_max = 0.0;
  /// Total energy E = kinetic + potential (J) at t = 0 and at the end, and max |E − E(0)|
  /// over every step. Conserved only without dampers, drag or imposed motion.
  double energy_initial = 0.0, energy_final = 0.0, energy_drift_max = 0.0;
  double step_time_mean = 0.0;       ///< s per step (stepping and recording)
  double step_time_max = 0.0;
  double nan_time = std::numeric_limits<double>::quiet_NaN();  ///< s: first non-finite state (diverged)
  /// Steps whose active set of one-sided rows had not settled (mbd::StepOptions::max_active_set_iterations).
  long active_set_failures = 0;
  // Floating bodies (with `hydrodynamics`; n_floating_bodies = 0 otherwise).
  int n_floating_bodies = 0;
  std::string radiation;               ///< convolution | state_space | none
  std::string added_mass_infinite;     ///< bem | ogilvie
  double ogilvie_relative_spread = 0.0;
  double ogilvie_relative_difference = 0.0;  ///< vs the database's A(∞); NaN without one
  double added_mass_asymmetry = 0.0;         ///< ρ(M_s⁻¹ A_a) of the A∞ used
  double kernel_memory = 0.0;          ///< s
  int convolution_block = 0;           ///< the partitioned convolution's block L (steps); 0: direct
  int state_space_states = 0;
  double state_space_max_error = 0.0, state_space_passivity_margin = 0.0;
  int wave_components = 0;
  double wave_variance = 0.0;          ///< m²
  bool drift = false;
  /// Bodies whose mass follows a cargo transfer (`loading: {follow_transfer: true}`), one
  /// "BODY: what it follows" each (empty: none).
  std::vector<std::string> follow_transfer;
  // Mooring lines (with `lines`; n_lines = 0 otherwise).
  int n_lines = 0;
  long line_contact_failures = 0;      ///< line steps whose seabed contact set had not settled (all lines)
  // Loading arms (with `loading_arms`; n_arms = 0 otherwise; docs/loading_arms.md).
  int n_arms = 0;
  double arm_alarm_time_max = 0.0;       ///< s, the longest time one angle of one arm spent beyond its alarm band
  double arm_disconnect_time_max = 0.0;  ///< s, ... beyond its disconnection band
  double arm_first_disconnect_time = std::numeric_limits<double>::quiet_NaN();  ///< s, NaN: none
  std::string arm_envelope;              ///< one line on the above (the worst arm and angle named)
  // Static equilibrium before the run (`simulation.equilibrium`, study/equilibrium.hpp).
  bool equilibrium = false;
  long equilibrium_steps = 0;          ///< relaxation steps
  double equilibrium_time = 0.0;       ///< s of relaxation
  double equilibrium_speed = 0.0;      ///< m/s, the largest body speed at its end
  double equilibrium_acceleration = 0.0;  ///< m/s², the static residual at the rest state
  int equilibrium_pretension_iterations = 0;  ///< re-settles for the hawsers' pretension at rest
  double equilibrium_pretension_error = 0.0;  ///< max |T/T_set − 1| of those hawsers at rest
};

struct Summary {
  std::string study;                 ///< "frequency" | "simulation"
  std::string abreast_version;
  std::string input_file;            ///< the case or scenario file, as given
  Termination termination = Termination::completed;
  std::string message;               ///< one line: how it ended
  std::vector<std::string> warnings; ///< every physics warning of the run, each once, in order
  double setup_time = 0.0;           ///< s: meshes, hydrostatics, solver or simulator set-up
  double total_time = 0.0;           ///< s: the whole study (not the file output)
  double peak_memory_mb = 0.0;       ///< MiB, process maximum resident set so far (several ranks: the largest)
  int n_ranks = 1;                   ///< processes that shared the study (study/work_group.hpp)
  std::string parallel = "1 process";  ///< WorkGroup::description() of those
  /// Simulation: the run's answers as one JSON object (io::run_answers_json), key `answers`; empty: none.
  std::string answers_json;
  FrequencySummary frequency;        ///< meaningful when study == "frequency"
  SimulationSummary simulation;      ///< meaningful when study == "simulation"

  /// One JSON object (keys in docs/interfaces.md, "Run summary"); numbers with 17
  /// significant digits, NaN/Inf as null.
  std::string to_json() const;
};

/// Process peak resident set size, MiB (getrusage ru_maxrss).
double peak_memory_mb();

}  // namespace abreast::study
