// libabreast public API: the study calls — solve_case_file, solve_case_text, solve
// (include/abreast/bem.hpp) and run_simulation (include/abreast/mbd.hpp). Each is one call
// of the library's study (study/frequency_study.hpp, study/simulation_study.hpp), the
// same that `abreast solve` and `abreast simulate` make, with the public types converted
// at the boundary: the numbers are those of the command line (run_simulation: every
// variable of io::SimulationRecord, the floating set-up from its FloatingReport).
#include <stdexcept>

#include "abreast/bem.hpp"
#include "abreast/mbd.hpp"
#include "api/convert.hpp"
#include "api/scenario_impl.hpp"
#include "io/frequency_case.hpp"
#include "study/frequency_study.hpp"
#include "study/scenario_runs.hpp"
#include "study/simulation_study.hpp"

namespace abreast {
namespace {

FrequencyResults run(const io::FrequencyCase& c, const RunOptions& options) {
  study::FrequencyStudyOptions o;
  o.use_symmetry = options.use_symmetry;
  o.max_wall_time_s = options.max_wall_time_s;
  const study::FrequencyStudyResult r = study::run_frequency_study(c, o, options.progress);
  return api::to_public(r.dataset);
}

// (time, item, width) row-major → one n_times × width matrix per item.
template <int Width>
std::vector<Eigen::Matrix<double, Eigen::Dynamic, Width>> unpack(const std::vector<double>& v, std::size_t nt,
                                                                  std::size_t items) {
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, Width>> out(items);
  for (std::size_t i = 0; i < items; ++i) {
    out[i].resize(static_cast<Eigen::Index>(nt), Width);
    for (std::size_t t = 0; t < nt; ++t)
      for (int k = 0; k < Width; ++k)
        out[i](static_cast<Eigen::Index>(t), k) = v[(t * items + i) * Width + static_cast<std::size_t>(k)];
  }
  return out;
}

Eigen::VectorXd vector_of(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// (time, item) row-major → n_times × items.
Eigen::MatrixXd matrix_of(const std::vector<double>& v, std::size_t nt, std::size_t items) {
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  if (v.size() != nt * items) return {};  // not recorded
  return Eigen::Map<const RowMajor>(v.data(), static_cast<Eigen::Index>(nt), static_cast<Eigen::Index>(items));
}

// The floating bodies' set-up: the record's report (what the file writes) and the summary's fields.
FloatingSetup floating_setup(const io::SimulationRecord& rec, const study::SimulationSummary& m) {
  FloatingSetup f;
  const timedomain::FloatingReport* rep = rec.floating_report.get();
  if (!rep) return f;
  f.n_bodies = rep->n_bodies;
  f.dofs = rec.floating_dofs;
  f.radiation = m.radiation;
  f.added_mass_infinite_source = rep->added_mass_infinite_from_bem ? "bem" : "ogilvie";
  f.added_mass_infinite = rep->added_mass_infinite;
  f.ogilvie_relative_spread = rep->ogilvie_relative_spread;
  f.ogilvie_relative_difference = m.ogilvie_relative_difference;
  const int nk = rep->kernels.n_samples();
  f.kernel_time.resize(nk);
  for (int k = 0; k < nk; ++k) f.kernel_time[k] = k * rep->kernels.time_step;  // as io::write_simulation
  f.retardation_kernel = rep->kernels.K;
  f.kernel_memory = rep->kernels.memory;
  if (rep->fit) {
    f.state_space_states = rep->fit->states;
    f.state_space_max_error = rep->fit->max_error;
    f.state_space_passivity_margin = rep->fit->passivity_margin;
    f.state_space_band_error = rep->fit->band_error;
  }
  f.wave_components = rep->n_components;
  f.wave_variance = rep->wave_variance;
  f.drift = rep->drift_used;
  return f;
}

}  // namespace

FrequencyResults solve_case_file(const std::filesystem::path& path, const RunOptions& options) {
  return run(io::read_frequency_case(path), options);
}

FrequencyResults solve_case_text(const std::string& text, const std::string& name, const RunOptions& options) {
  return run(io::parse_frequency_case(text, name), options);
}

FrequencyResults solve(const FrequencyCase& c, const RunOptions& options) { return run(api::to_internal(c), options); }

SimulationResults run_simulation(const Scenario& scenario, const RunOptions& options) {
  const io::Scenario& sc = scenario.impl().scenario;  // std::invalid_argument when empty
  study::SimulationOptions o;
  o.max_wall_time_s = options.max_wall_time_s;
  const study::SimulationResult r = study::run_simulation(sc, o, options.progress);
  const io::SimulationRecord& rec = r.record;
  const io::OutputAttributes attr = study::output_attributes(sc.file, r);
  SimulationResults out;
  out.answers_start_time = r.answers.start_time;
  out.answers_end_time = r.answers.end_time;
  for (const auto& a : r.answers.statistics)
    out.statistics.push_back({a.quantity, a.item, a.component, a.unit, a.values[0], a.values[1], a.values[2], a.values[3],
                              a.values[4], a.up_crossings, a.up_crossing_rate, a.values[5], a.values[6]});
  for (const auto& q : r.answers.rated)
    out.rated.push_back({q.quantity, q.item, q.kind, q.basis, q.rated, q.allowed, q.max, q.mpm, q.design, q.utilisation,
                         q.safety_factor, q.pass});
  for (const auto& f : r.answers.fatigue)
    out.fatigue.push_back({f.quantity, f.item, f.tn_curve, f.mbl, f.M, f.K, f.mean_ratio, f.cycles, f.damage, f.damage_per_hour});
  out.scenario_file = attr.scenario_file;
  out.time_step = attr.time_step;
  out.bodies = rec.bodies;
  out.joints = rec.joints;
  const std::size_t nt = rec.time.size(), nb = rec.bodies.size(), nj = rec.joints.size();
  out.time = vector_of(rec.time);
  out.position = unpack<3>(rec.position, nt, nb);
  out.orientation = unpack<4>(rec.orientation, nt, nb);
  out.velocity = unpack<3>(rec.velocity, nt, nb);
  out.angular_velocity = unpack<3>(rec.angular_velocity, nt, nb);
  out.joint_force = unpack<3>(rec.joint_force, nt, nj);
  out.joint_torque = unpack<3>(rec.joint_torque, nt, nj);
  out.kinetic_energy = vector_of(rec.kinetic_energy);
  out.potential_energy = vector_of(rec.potential_energy);
  out.constraint_violation = vector_of(rec.constraint_violation);
  const std::size_t ne = rec.force_elements.size();
  out.force_elements = rec.force_elements;
  out.element_force = matrix_of(rec.element_force, nt, ne);
  out.element_energy = matrix_of(rec.element_energy, nt, ne);
  out.element_power_conservative = matrix_of(rec.element_power_conservative, nt, ne);
  out.element_power_non_conservative = matrix_of(rec.element_power_non_conservative, nt, ne);
  out.power_conservative = vector_of(rec.power_conservative);
  out.power_non_conservative = vector_of(rec.power_non_conservative);
  if (rec.floating) {
    out.motion = unpack<6>(rec.motion, nt, nb);
    out.excitation_force = unpack<6>(rec.excitation_force, nt, nb);
    out.radiation_force = unpack<6>(rec.radiation_force, nt, nb);
    out.hydrostatic_force = unpack<6>(rec.hydrostatic_force, nt, nb);
    out.drift_force = unpack<6>(rec.drift_force, nt, nb);
    out.viscous_force = unpack<6>(rec.viscous_force, nt, nb);
  }
  const std::size_t np = rec.points.size();
  out.points.resize(static_cast<Eigen::Index>(np), 2);
  for (std::size_t p = 0; p < np; ++p) out.points.row(static_cast<Eigen::Index>(p)) = rec.points[p].transpose();
  out.wave_elevation = matrix_of(rec.wave_elevation, np ? nt : 0, np);
  out.floating = floating_setup(rec, r.summary.simulation);
  out.summary_json = attr.summary;
  out.termination = attr.termination;
  out.wall_time_s = attr.wall_time_s;
  out.constraint_violation_max = attr.constraint_violation_max;
  out.energy_drift_max = attr.energy_drift_max;
  out.scenario_identity = study::scenario_identity(sc);  // as `abreast simulate` writes it
  out.warnings = attr.warnings;
  return out;
}

}  // namespace abreast
