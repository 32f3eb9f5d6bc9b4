// See simulation_study.hpp. The stepping and recording are those `abreast simulate` ran
// before the study moved into the library (same calls in the same order: bit-identical
// histories); the summary's statistics only read the simulator's state.
#include "study/simulation_study.hpp"
#include "core/stopwatch.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <future>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "mbd/simulator.hpp"
#include "study/run_answers.hpp"
#include "study/transfer_stability.hpp"
#include "study/arm_envelope.hpp"
#include "study/equilibrium.hpp"

namespace abreast::study {
namespace {

using abreast::Clock;
using abreast::seconds_since;

bool state_is_finite(const mbd::Simulator& sim, double energy) {
  if (!std::isfinite(energy)) return false;
  for (const auto& s : sim.state()) {
    if (!s.position.allFinite() || !s.velocity.allFinite() || !s.angular_velocity.allFinite() ||
        !s.orientation.coeffs().allFinite())
      return false;
  }
  return true;
}

}  // namespace

bool SimulationOptions::is_valid(std::string* why) const {
  if (!(max_wall_time_s > 0)) {
    if (why) *why = fmt::format("max_wall_time_s = {} (expected > 0 s, or inf for no limit)", max_wall_time_s);
    return false;
  }
  if (progress_updates < 1) {
    if (why) *why = fmt::format("progress_updates = {} (expected >= 1)", progress_updates);
    return false;
  }
  if (!(checkpoint_every > 0)) {
    if (why) *why = fmt::format("checkpoint_every = {} (expected > 0 s, or inf for none but at a wall-time stop)", checkpoint_every);
    return false;
  }
  if (std::isfinite(checkpoint_every) && checkpoint_path.empty()) {
    if (why) *why = "checkpoint_every without checkpoint_path (expected a path to write the checkpoints to)";
    return false;
  }
  return true;
}

SimulationResult run_simulation(const io::Scenario& sc, const SimulationOptions& options,
                                const ProgressCallback& progress) {
  if (std::string why; !options.is_valid(&why)) throw std::invalid_argument("study::run_simulation: " + why);
  const Clock::time_point t0 = Clock::now();
  std::unique_ptr<mbd::Simulator> sim;
  try {
    sim = std::make_unique<mbd::Simulator>(sc.model, sc.options);
  } catch (const std::invalid_argument& e) {
    throw InputError(sc.file, e.what(), "a consistent scenario");
  }
  SimulationResult result{io::SimulationRecord(sc.model), {}, {}, {}, {}, {}};
  // The stability along the transfer (bodies with `loading:`) does not depend on the run: on a
  // thread of its own beside the single-threaded stepping (study/transfer_stability.hpp).
  std::vector<std::string> stability_warnings;
  std::future<io::RunStability> stability;
  if (has_transfer_stability(sc))
    stability = std::async(std::launch::async, [&sc, &stability_warnings] { return transfer_stability_table(sc, stability_warnings); });
  Summary& s = result.summary;
  SimulationSummary& m = s.simulation;
  s.study = "simulation";
  s.abreast_version = ABREAST_VERSION;
  s.input_file = sc.file;
  m.n_bodies = static_cast<int>(sc.model.bodies.size());
  m.n_joints = static_cast<int>(sc.model.joints.size());
  m.time_step = sc.options.time_step;
  m.duration_requested = sc.duration;

  if (sc.floating) {
    const io::FloatingScenario& f = *sc.floating;
    const timedomain::FloatingReport& r = f.report;
    result.record.points = f.output_points;
    result.record.floating_report = std::shared_ptr<const timedomain::FloatingReport>(sc.floating, &f.report);
    for (const auto& b : f.bodies)
      for (int k = 0; k < 6; ++k)
        result.record.floating_dofs.push_back(f.database.dof_names[static_cast<std::size_t>(6 * b.database_body + k)]);
    m.n_floating_bodies = r.n_bodies;
    m.radiation = timedomain::to_string(f.options.radiation);
    m.added_mass_infinite = r.added_mass_infinite_from_bem ? "bem" : "ogilvie";
    m.ogilvie_relative_spread = r.ogilvie_relative_spread;
    m.added_mass_asymmetry = r.added_mass_asymmetry;
    m.ogilvie_relative_difference = r.database_has_infinite ? r.ogilvie_relative_difference : std::nan("");
    m.kernel_memory = r.kernels.memory;
    m.convolution_block = r.convolution_block;
    if (r.fit) {
      m.state_space_states = r.fit->states;
      m.state_space_max_error = r.fit->max_error;
      m.state_space_passivity_margin = r.fit->passivity_margin;
    }
    m.wave_components = r.n_components;
    m.wave_variance = r.wave_variance;
    m.drift = r.drift_used;
    s.warnings.insert(s.warnings.end(), r.warnings.begin(), r.warnings.end());
  }
  for (const auto& ms : sc.model.mass_schedules)  // follow_transfer (mbd/mass_schedule.hpp)
    for (int b : ms->bodies()) m.follow_transfer.push_back(sc.model.bodies[static_cast<std::size_t>(b)].name + ": " + ms->name());
  if (sc.mooring) {
    m.n_lines = static_cast<int>(sc.mooring->lines.size());
    for (const auto& l : sc.mooring->lines) {
      result.record.line_initial.push_back(l.initial);
      if (l.settled && !l.settle_converged)
        s.warnings.push_back(fmt::format("line '{}' had not settled after line_settle.max_time = {} s (node speeds above "
                                         "{} m/s): its initial shape is not at rest",
                                         l.name, sc.mooring->settle_max_time, sc.mooring->settle_speed_tolerance));
    }
  }
  if (sc.arms) set_up_arms(*sc.arms, result.record);
  // Static equilibrium in calm water before the run (study/equilibrium.hpp).
  // (Its warnings are kept apart: a resumed run does not relax again, its checkpoint carries them.)
  std::vector<std::string> equilibrium_warnings;
  if (sc.equilibrium && options.resume_from.empty()) {
    std::shared_ptr<const RestState> rest = options.rest_state;
    try {
      if (!rest) rest = std::make_shared<const RestState>(relax(sc));
      apply_rest_state(*rest, *sim);
    } catch (const std::invalid_argument& e) {
      throw InputError(sc.file, e.what(), "a system that comes to rest in calm water");
    }
    result.rest_state = rest;
    const EquilibriumReport& eq = rest->report;
    m.equilibrium = true;
    m.equilibrium_steps = eq.steps;
    m.equilibrium_time = eq.time;
    m.equilibrium_speed = eq.speed;
    m.equilibrium_acceleration = eq.acceleration;
    m.equilibrium_pretension_iterations = eq.pretension_iterations;
    m.equilibrium_pretension_error = eq.pretension_error;
    if (!eq.pretension_converged)
      equilibrium_warnings.push_back(fmt::format("the hawsers' pretension at rest is {:.3g} off their set value after {} re-settles "
                                       "(pretension_tolerance {:.3g})",
                                       eq.pretension_error, eq.pretension_iterations, sc.equilibrium->pretension_tolerance));
    if (!eq.converged)
      equilibrium_warnings.push_back(fmt::format("the equilibrium had not settled after max_time = {} s in all (body speed {:.3g} m/s, "
                                       "tolerance {} m/s): the run starts from a state not at rest",
                                       sc.equilibrium->max_time, eq.speed, sc.equilibrium->tolerance));
    // The connections linearised at rest (study/linearise.hpp), on the floating DOFs of the record.
    if (sc.floating) {
      try {
        result.connection_stiffness = connection_stiffness(sc, *sim);
      } catch (const std::exception& e) {
        equilibrium_warnings.push_back(std::string("the connections' stiffness at rest is not written: ") + e.what());
      }
      if (result.connection_stiffness) {
        const ConnectionStiffness& cs = *result.connection_stiffness;
        const auto& fb = sc.floating->bodies;
        for (const auto& bj : fb)
          for (int kj = 0; kj < 6; ++kj)
            for (const auto& bi : fb)
              for (int ki = 0; ki < 6; ++ki)
                result.record.connection_stiffness.push_back(cs.stiffness(6 * bi.database_body + ki, 6 * bj.database_body + kj));
      }
    }
    // The record at t = 0 takes the relaxed lines' outputs.
    if (sc.mooring)
      for (std::size_t l = 0; l < sc.mooring->lines.size(); ++l) {
        const int e = static_cast<int>(sc.model.forces.size()) + sc.mooring->lines[l].element;
        result.record.line_initial[l] = dynamic_cast<const mooring::MooringLine&>(sim->element(e)).output();
      }
  }
  if (sc.relative_motion) {
    result.record.relative_body1 = sc.model.bodies[static_cast<std::size_t>(sc.relative_motion->body1)].name;
    result.record.relative_body2 = sc.model.bodies[static_cast<std::size_t>(sc.relative_motion->body2)].name;
    for (const auto& g : sc.relative_motion->gaps) result.record.gaps.push_back(g.name);
  }
  // One record: the simulator's state plus the wave gauges, the loading arms' angles and the relative motion.
  const auto append = [&] {
    result.record.append(*sim);
    if (sc.arms) record_arm_angles(*sc.arms, *sim, result.record);
    if (sc.floating)
      for (const auto& p : sc.floating->output_points)
        result.record.wave_elevation.push_back(sc.floating->elevation(p.x(), p.y(), sim->time()));
    if (sc.relative_motion) {
      const io::RelativeMotion& rm = *sc.relative_motion;
      io::SimulationRecord& r = result.record;
      const mbd::BodyState& s1 = sim->state()[static_cast<std::size_t>(rm.body1)];
      const mbd::BodyState& s2 = sim->state()[static_cast<std::size_t>(rm.body2)];
      // (From the states, as `motion` is: also for bodies without water.)
      const auto m1 = r.body_motion(s1, static_cast<std::size_t>(rm.body1));
      const auto m2 = r.body_motion(s2, static_cast<std::size_t>(rm.body2));
      for (int d = 0; d < 6; ++d) r.relative_motion.push_back(m2[static_cast<std::size_t>(d)] - m1[static_cast<std::size_t>(d)]);
      const mbd::Mat3 R1 = s1.orientation.toRotationMatrix(), R2 = s2.orientation.toRotationMatrix();
      for (const auto& g : rm.gaps)
        r.gap_width.push_back((R1 * g.direction).dot((s2.position + R2 * g.point2) - (s1.position + R1 * g.point1)));
    }
  };
  const long n_steps = std::lround(sc.duration / sc.options.time_step);
  const long every = std::max(1L, std::lround(sc.output_step / sc.options.time_step));
  m.n_steps_requested = n_steps;
  io::SimulationRecord& record = result.record;
  const std::size_t setup_warnings = s.warnings.size();  // recomputed by a resumed run; what follows is checkpointed
  s.warnings.insert(s.warnings.end(), equilibrium_warnings.begin(), equilibrium_warnings.end());
  double step_time_sum = 0;

  // Checkpoints: the simulator's data, the record so far and the statistics below.
  const bool checkpointing = !options.checkpoint_path.empty();
  if (checkpointing) {
    const auto dir = std::filesystem::path(options.checkpoint_path).parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir))
      throw InputError(options.checkpoint_path, "directory '" + dir.string() + "' does not exist",
                       "an existing directory for the checkpoint");
  }
  const long checkpoint_steps =
      std::isfinite(options.checkpoint_every)
          ? std::max(1L, std::lround(options.checkpoint_every / sc.options.time_step))
          : 0;
  const std::string inputs_digest =
      checkpointing || !options.resume_from.empty() ? io::scenario_inputs_digest(sc) : std::string();
  const auto write_checkpoint = [&] {
    io::Checkpoint c;
    c.scenario_file = sc.file;
    c.scenario_text = sc.text;
    c.inputs_digest = inputs_digest;
    c.time_step = sc.options.time_step;
    c.steps = sim->data().steps;
    c.time = sim->time();
    c.simulator = mbd::save_data(sim->data());
    c.statistics = {{"energy_initial", m.energy_initial},
                    {"energy_drift_max", m.energy_drift_max},
                    {"constraint_violation_max", m.constraint_violation_max},
                    {"nan_time", m.nan_time},
                    {"step_time_sum", step_time_sum},
                    {"step_time_max", m.step_time_max}};
    if (m.equilibrium)
      c.statistics.insert(c.statistics.end(), {{"equilibrium_steps", static_cast<double>(m.equilibrium_steps)},
                                               {"equilibrium_time", m.equilibrium_time},
                                               {"equilibrium_speed", m.equilibrium_speed},
                                               {"equilibrium_acceleration", m.equilibrium_acceleration},
                                               {"equilibrium_pretension_iterations",
                                                static_cast<double>(m.equilibrium_pretension_iterations)},
                                               {"equilibrium_pretension_error", m.equilibrium_pretension_error}});
    c.warnings.assign(s.warnings.begin() + static_cast<std::ptrdiff_t>(setup_warnings), s.warnings.end());
    io::write_checkpoint(options.checkpoint_path, c, record);
  };

  long k0 = 0;  // steps already taken (by the run a checkpoint resumes)
  if (options.resume_from.empty()) {
    append();
    m.energy_initial = sim->kinetic_energy() + sim->potential_energy();
    m.energy_final = m.energy_initial;
    m.constraint_violation_max = sim->constraint_violation();
  } else {
    const io::Checkpoint c = io::read_checkpoint(options.resume_from, record);
    io::check_checkpoint(c, sc, options.resume_from);
    const auto bad = [&](const std::string& what) {
      return InputError(options.resume_from, what, "a checkpoint of this scenario written by abreast simulate");
    };
    if (c.steps > n_steps) throw bad(fmt::format("at step {}, after the scenario's last step {}", c.steps, n_steps));
    if (record.time.empty() || record.time.back() > c.time) throw bad("its record does not end before its time");
    try {
      mbd::SimulationData d = sim->data();
      mbd::load_data(c.simulator, d);
      sim->set_data(d);
    } catch (const std::invalid_argument& e) {
      throw bad(e.what());
    }
    if (sim->data().steps != c.steps || sim->time() != c.time) throw bad("its simulator data is of another step");
    const auto statistic = [&](const char* name) {
      for (const auto& [n, v] : c.statistics)
        if (n == name) return v;
      throw bad(fmt::format("no statistic '{}'", name));
    };
    m.energy_initial = statistic("energy_initial");
    m.energy_drift_max = statistic("energy_drift_max");
    m.constraint_violation_max = statistic("constraint_violation_max");
    m.nan_time = statistic("nan_time");
    step_time_sum = statistic("step_time_sum");
    m.step_time_max = statistic("step_time_max");
    // The equilibrium the checkpointed run started from (its warnings are among c.warnings).
    if (sc.equilibrium) {
      m.equilibrium = true;
      m.equilibrium_steps = std::lround(statistic("equilibrium_steps"));
      m.equilibrium_time = statistic("equilibrium_time");
      m.equilibrium_speed = statistic("equilibrium_speed");
      m.equilibrium_acceleration = statistic("equilibrium_acceleration");
      m.equilibrium_pretension_iterations = static_cast<int>(std::lround(statistic("equilibrium_pretension_iterations")));
      m.equilibrium_pretension_error = statistic("equilibrium_pretension_error");
    }
    m.energy_final = sim->kinetic_energy() + sim->potential_energy();
    m.n_steps = c.steps;
    m.duration = sim->time();
    s.warnings.insert(s.warnings.end(), c.warnings.begin(), c.warnings.end());
    k0 = c.steps;
  }
  // The floating bodies were set up when the scenario was read (kernels, state-space fit).
  const double floating_setup = (sc.floating ? sc.floating->report.setup_time_s : 0.0) +
                                (sc.mooring ? sc.mooring->setup_time_s : 0.0);  // and the lines' settle
  s.setup_time = seconds_since(t0) + floating_setup;

  const int total = static_cast<int>(std::min<long>(std::max(n_steps, 1L), options.progress_updates));
  int reported = 0;
  if (progress) {
    progress(0, total, fmt::format("{} bodies, {} joints, {} steps of {} s", m.n_bodies, m.n_joints, n_steps,
                                   sc.options.time_step));
    const int batch = static_cast<int>(static_cast<double>(k0) * total / std::max(n_steps, 1L));
    if (batch > 0) {
      reported = batch;
      progress(reported, total, fmt::format("resumed at t = {:.3f} s (step {})", sim->time(), k0));
    }
  }
  for (long k = k0 + 1; k <= n_steps; ++k) {
    const Clock::time_point ts = Clock::now();
    sim->step();
    const bool last = k == n_steps;
    bool recorded = false;
    if (k % every == 0 || last) {
      append();
      recorded = true;
    }
    const double energy = sim->kinetic_energy() + sim->potential_energy();
    const double violation = sim->constraint_violation();
    m.energy_final = energy;
    m.energy_drift_max = std::max(m.energy_drift_max, std::abs(energy - m.energy_initial));
    m.constraint_violation_max = std::max(m.constraint_violation_max, violation);
    m.n_steps = k;
    m.duration = sim->time();
    const double tw = seconds_since(ts);
    step_time_sum += tw;
    m.step_time_max = std::max(m.step_time_max, tw);
    if (std::isnan(m.nan_time) && !(state_is_finite(*sim, energy) && std::isfinite(violation))) {
      m.nan_time = sim->time();
      s.warnings.push_back(fmt::format("the state became NaN or Inf at t = {} s (step {})", sim->time(), k));
      if (options.stop_on_non_finite) {
        s.termination = Termination::diverged;
        if (!recorded) append();
      }
    }
    bool checkpointed = false;
    if (checkpointing && s.termination == Termination::completed && !last && checkpoint_steps > 0 &&
        k % checkpoint_steps == 0) {
      write_checkpoint();
      checkpointed = true;
    }
    if (s.termination == Termination::completed && !last && seconds_since(t0) > options.max_wall_time_s) {
      s.termination = Termination::wall_time_limit;
      // The checkpoint before the stop's extra record: a resumed run records as if unbroken.
      if (checkpointing && !checkpointed) write_checkpoint();
      if (!recorded) append();
    }
    const int batch = static_cast<int>(static_cast<double>(k) * total / std::max(n_steps, 1L));
    if (progress && (batch > reported || (s.termination != Termination::completed && reported < total))) {
      reported = s.termination == Termination::completed ? batch : total;
      progress(reported, total, fmt::format("t = {:.3f} s", sim->time()));
    }
    if (s.termination != Termination::completed) break;
  }
  if (progress && n_steps == 0) progress(total, total, "t = 0 s");
  m.n_records = static_cast<int>(record.time.size());
  if (sc.arms) arm_envelope(*sc.arms, record, m);
  m.active_set_failures = sim->active_set_failures();
  if (sc.mooring)
    for (const auto& l : sc.mooring->lines) {
      const int e = static_cast<int>(sc.model.forces.size()) + l.element;
      const auto& line = dynamic_cast<const mooring::MooringLine&>(sim->element(e));
      const long f = line.output().contact_failures;
      m.line_contact_failures += f;
      if (f > 0)
        s.warnings.push_back(fmt::format("line '{}': the seabed contact set had not settled after {} passes in {} of {} "
                                         "steps (the last pass was kept)",
                                         l.name, line.spec().max_contact_passes, f, m.n_steps));
    }
  if (m.active_set_failures > 0)
    s.warnings.push_back(fmt::format("the one-sided rows' active set had not settled after {} solves in {} of {} steps "
                                     "(the last solve was kept)",
                                     sc.options.max_active_set_iterations, m.active_set_failures, m.n_steps));
  m.step_time_mean = m.n_steps > 0 ? step_time_sum / static_cast<double>(m.n_steps) : 0.0;
  switch (s.termination) {
    case Termination::completed:
      s.message = fmt::format("{} steps to t = {:.6g} s", m.n_steps, m.duration);
      if (k0 > 0) s.message += fmt::format(" (resumed at step {})", k0);
      break;
    case Termination::diverged: s.message = fmt::format("diverged at t = {:.6g} s (step {} of {})", m.nan_time, m.n_steps, n_steps); break;
    case Termination::wall_time_limit:
      s.message = fmt::format("stopped at t = {:.6g} s (step {} of {}): wall time above max_wall_time_s = {} s", m.duration,
                              m.n_steps, n_steps, options.max_wall_time_s);
      break;
  }
  result.answers = run_answers(sc, record);  // study/run_answers.hpp
  if (stability.valid()) {  // study/transfer_stability.hpp, run beside the stepping
    result.stability = stability.get();
    set_run_coverage(result.stability, m.duration);
    s.warnings.insert(s.warnings.end(), stability_warnings.begin(), stability_warnings.end());
  }
  s.answers_json = io::run_answers_json(result.answers);
  s.total_time = seconds_since(t0) + floating_setup;
  s.peak_memory_mb = peak_memory_mb();
  return result;
}

io::OutputAttributes output_attributes(const std::string& scenario_file, const Summary& s) {
  io::OutputAttributes a;
  a.scenario_file = scenario_file;
  a.time_step = s.simulation.time_step;
  a.summary = s.to_json();
  a.termination = to_string(s.termination);
  a.wall_time_s = s.total_time;
  a.constraint_violation_max = s.simulation.constraint_violation_max;
  a.energy_drift_max = s.simulation.energy_drift_max;
  a.warnings = s.warnings;
  return a;
}

io::OutputAttributes output_attributes(const std::string& scenario_file, const SimulationResult& r) {
  io::OutputAttributes a = output_attributes(scenario_file, r.summary);
  a.answers = r.answers;
  a.stability = r.stability;
  return a;
}

}  // namespace abreast::study
