// See summary.hpp. The JSON mirrors the structs: top-level Summary fields, then the
// `frequency` or `simulation` object with the fields of that part (docs/interfaces.md).
#include "study/summary.hpp"

#include <sys/resource.h>

#include <utility>

#include "io/json_writer.hpp"

namespace abreast::study {
namespace {

// A JSON object under construction: members in insertion order, values already JSON.
class Object {
 public:
  Object& raw(const std::string& key, std::string json) {
    members_.emplace_back(key, std::move(json));
    return *this;
  }
  Object& text(const std::string& key, const std::string& v) { return raw(key, io::json_string(v)); }
  Object& number(const std::string& key, double v) { return raw(key, io::json_number(v)); }
  Object& integer(const std::string& key, long v) { return raw(key, std::to_string(v)); }
  Object& boolean(const std::string& key, bool v) { return raw(key, v ? "true" : "false"); }
  Object& texts(const std::string& key, const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + io::json_string(v[i]);
    return raw(key, s + "]");
  }
  /// Pretty-printed, members on their own lines indented by `indent` + 2 spaces.
  std::string str(int indent = 0) const {
    const std::string pad(std::size_t(indent + 2), ' ');
    std::string s = "{";
    for (std::size_t i = 0; i < members_.size(); ++i)
      s += (i ? ",\n" : "\n") + pad + io::json_string(members_[i].first) + ": " + members_[i].second;
    return s + "\n" + std::string(std::size_t(indent), ' ') + "}";
  }

 private:
  std::vector<std::pair<std::string, std::string>> members_;
};

std::string frequency_json(const FrequencySummary& f) {
  Object o;
  o.text("formulation", f.formulation).text("precision", f.precision);
  o.text("irregular_frequency_lid", f.irregular_frequency_lid);
  o.boolean("symmetry_x0", f.symmetry_x0).boolean("symmetry_y0", f.symmetry_y0).text("symmetry", f.symmetry);
  std::string lids = "[";
  for (std::size_t i = 0; i < f.lids.size(); ++i) {
    Object l;
    l.text("body", f.lids[i].body).boolean("lid", f.lids[i].lid).integer("n_panels", f.lids[i].n_panels);
    l.text("reason", f.lids[i].reason);
    lids += (i ? ",\n      " : "\n      ") + l.str(6);
  }
  o.raw("lids", lids + (f.lids.empty() ? "]" : "\n    ]"));
  o.integer("n_damping_lids", f.n_damping_lids).integer("n_damping_lid_panels", f.n_damping_lid_panels);
  o.integer("n_bodies", f.n_bodies).integer("n_panels", f.n_panels).integer("n_lid_panels", f.n_lid_panels);
  o.integer("n_unknowns", f.n_unknowns).integer("n_symmetry_blocks", f.n_symmetry_blocks);
  o.integer("block_rows", f.block_rows).integer("block_unknowns", f.block_unknowns);
  o.integer("n_frequencies", f.n_frequencies).integer("n_frequencies_requested", f.n_frequencies_requested);
  o.integer("n_headings", f.n_headings).integer("n_radiating_dofs", f.n_radiating_dofs);
  o.integer("n_gauges", f.n_gauges).boolean("free_surface_grid", f.free_surface_grid).boolean("drift", f.drift);
  o.number("frequency_time_mean", f.frequency_time_mean).number("frequency_time_max", f.frequency_time_max);
  o.number("assembly_time", f.assembly_time).number("factorisation_time", f.factorisation_time);
  o.number("solution_time", f.solution_time).number("motion_time", f.motion_time);
  o.number("elevation_time", f.elevation_time).number("drift_time", f.drift_time).number("grid_time", f.grid_time);
  o.number("memory_estimate_mb", f.memory_estimate_mb).text("memory_estimate", f.memory_estimate);
  o.number("memory_limit_mb", f.memory_limit_mb).text("memory_limit", f.memory_limit);
  if (f.linear_solver != "dense") {
    o.text("linear_solver", f.linear_solver).number("linear_solver_tolerance", f.linear_solver_tolerance);
    o.integer("factorisations", f.factorisations).integer("linear_iterations", f.linear_iterations);
    o.integer("linear_iterations_max", f.linear_iterations_max).number("linear_residual_max", f.linear_residual_max);
    o.integer("linear_fallbacks", f.linear_fallbacks).integer("reused_factorisations", f.reused_factorisations);
    o.texts("linear_solver_log", f.linear_solver_log);
  }
  return o.str(2);
}

std::string simulation_json(const SimulationSummary& m) {
  Object o;
  o.integer("n_bodies", m.n_bodies).integer("n_joints", m.n_joints);
  o.integer("n_steps", m.n_steps).integer("n_steps_requested", m.n_steps_requested);
  o.number("time_step", m.time_step).number("duration", m.duration).number("duration_requested", m.duration_requested);
  o.integer("n_records", m.n_records);
  o.number("constraint_violation_max", m.constraint_violation_max);
  o.number("energy_initial", m.energy_initial).number("energy_final", m.energy_final);
  o.number("energy_drift_max", m.energy_drift_max);
  o.number("step_time_mean", m.step_time_mean).number("step_time_max", m.step_time_max);
  o.number("nan_time", m.nan_time);
  o.integer("active_set_failures", m.active_set_failures);
  if (m.n_floating_bodies > 0) {
    o.integer("n_floating_bodies", m.n_floating_bodies).text("radiation", m.radiation);
    o.text("added_mass_infinite", m.added_mass_infinite).number("ogilvie_relative_spread", m.ogilvie_relative_spread);
    o.number("ogilvie_relative_difference", m.ogilvie_relative_difference);
    o.number("added_mass_asymmetry", m.added_mass_asymmetry);
    o.number("kernel_memory", m.kernel_memory).integer("convolution_block", m.convolution_block);
    o.integer("state_space_states", m.state_space_states);
    o.number("state_space_max_error", m.state_space_max_error);
    o.number("state_space_passivity_margin", m.state_space_passivity_margin);
    o.integer("wave_components", m.wave_components).number("wave_variance", m.wave_variance).boolean("drift", m.drift);
  }
  if (!m.follow_transfer.empty()) o.texts("follow_transfer", m.follow_transfer);
  if (m.n_lines > 0) o.integer("n_lines", m.n_lines).integer("line_contact_failures", m.line_contact_failures);
  if (m.n_arms > 0)
    o.integer("n_arms", m.n_arms)
        .number("arm_alarm_time_max", m.arm_alarm_time_max)
        .number("arm_disconnect_time_max", m.arm_disconnect_time_max)
        .number("arm_first_disconnect_time", m.arm_first_disconnect_time)
        .text("arm_envelope", m.arm_envelope);
  if (m.equilibrium) {
    o.integer("equilibrium_steps", m.equilibrium_steps).number("equilibrium_time", m.equilibrium_time);
    o.number("equilibrium_speed", m.equilibrium_speed).number("equilibrium_acceleration", m.equilibrium_acceleration);
    o.integer("equilibrium_pretension_iterations", m.equilibrium_pretension_iterations)
        .number("equilibrium_pretension_error", m.equilibrium_pretension_error);
  }
  return o.str(2);
}

}  // namespace

const char* to_string(Termination t) {
  switch (t) {
    case Termination::completed: return "completed";
    case Termination::wall_time_limit: return "wall_time_limit";
    case Termination::diverged: return "diverged";
  }
  return "unknown";
}

std::string Summary::to_json() const {
  Object o;
  o.text("study", study).text("abreast_version", abreast_version).text("input_file", input_file);
  o.text("termination", to_string(termination)).text("message", message).texts("warnings", warnings);
  o.number("setup_time", setup_time).number("total_time", total_time).number("peak_memory_mb", peak_memory_mb);
  o.integer("n_ranks", n_ranks).text("parallel", parallel);
  if (study == "frequency") o.raw("frequency", frequency_json(frequency));
  if (study == "simulation") o.raw("simulation", simulation_json(simulation));
  if (!answers_json.empty()) o.raw("answers", answers_json);
  return o.str();
}

double peak_memory_mb() {
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) != 0) return 0.0;
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

}  // namespace abreast::study
