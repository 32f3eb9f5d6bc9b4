// libabreast public API, multibody scenarios (include/abreast/mbd.hpp): Scenario holds the
// parsed io::Scenario behind a shared immutable pointer; SimulationResults ↔ the NetCDF
// record of io/simulation_output (write_simulation refills an io::SimulationRecord, the
// floating set-up as a timedomain::FloatingReport holding what the file writes of it).
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "abreast/mbd.hpp"
#include "api/scenario_impl.hpp"
#include "core/error.hpp"
#include "io/simulation_output.hpp"

namespace abreast {

Scenario::Scenario(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

const Scenario::Impl& Scenario::impl() const {
  if (!impl_) throw std::invalid_argument("Scenario: empty (build it with load_scenario or parse_scenario)");
  return *impl_;
}

const std::string& Scenario::file() const { return impl().scenario.file; }
const std::string& Scenario::text() const { return impl().text; }

std::vector<std::string> Scenario::body_names() const {
  std::vector<std::string> out;
  for (const auto& b : impl().scenario.model.bodies) out.push_back(b.name);
  return out;
}

std::vector<std::string> Scenario::joint_names() const {
  std::vector<std::string> out;
  for (const auto& j : impl().scenario.model.joints) out.push_back(j.name);
  return out;
}

std::vector<std::string> Scenario::force_names() const {
  return impl().scenario.model.force_element_names();  // built-in kinds, then the others (`linear`)
}

double Scenario::time_step() const { return impl().scenario.options.time_step; }
double Scenario::duration() const { return impl().scenario.duration; }
double Scenario::output_step() const { return impl().scenario.output_step; }

Scenario parse_scenario(const std::string& text, const std::string& name) {
  auto impl = std::make_shared<Scenario::Impl>();
  impl->scenario = io::parse_scenario(text, name);
  impl->text = text;
  return Scenario(std::move(impl));
}

Scenario load_scenario(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  // The message of io::read_scenario, which `abreast simulate` prints.
  if (!in) throw InputError(path.string(), "cannot read the scenario file", "a readable YAML file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path.string());
}

void write_simulation(const SimulationResults& r, const std::filesystem::path& path) {
  const std::size_t nt = static_cast<std::size_t>(r.time.size()), nb = r.bodies.size(), nj = r.joints.size();
  auto fail = [](const std::string& what) { throw std::invalid_argument("write_simulation: " + what); };
  auto rows_ok = [&](const auto& per, std::size_t count, const char* name) {
    if (per.size() != count) fail(fmt::format("{} has {} entries for {} names", name, per.size(), count));
    for (const auto& m : per)
      if (static_cast<std::size_t>(m.rows()) != nt) fail(fmt::format("{} has {} rows for {} times", name, m.rows(), nt));
  };
  rows_ok(r.position, nb, "position");
  rows_ok(r.orientation, nb, "orientation");
  rows_ok(r.velocity, nb, "velocity");
  rows_ok(r.angular_velocity, nb, "angular_velocity");
  rows_ok(r.joint_force, nj, "joint_force");
  rows_ok(r.joint_torque, nj, "joint_torque");
  for (const Eigen::VectorXd* v : {&r.kinetic_energy, &r.potential_energy, &r.constraint_violation})
    if (static_cast<std::size_t>(v->size()) != nt) fail("energies and constraint_violation need one value per time");

  mbd::Model names;  // SimulationRecord takes the names from a model
  for (const auto& b : r.bodies) names.bodies.push_back(mbd::Body{.name = b});
  for (const auto& j : r.joints) names.joints.push_back(mbd::Joint{.name = j});
  io::SimulationRecord rec(names);
  rec.time.assign(r.time.data(), r.time.data() + nt);
  // (time, body, 3) and (time, body, 4), the last index fastest.
  auto pack = [nt](const auto& per, int width, std::vector<double>& out) {
    out.clear();
    for (std::size_t t = 0; t < nt; ++t)
      for (const auto& m : per)
        for (int k = 0; k < width; ++k) out.push_back(m(static_cast<Eigen::Index>(t), k));
  };
  pack(r.position, 3, rec.position);
  pack(r.velocity, 3, rec.velocity);
  pack(r.angular_velocity, 3, rec.angular_velocity);
  pack(r.orientation, 4, rec.orientation);
  pack(r.joint_force, 3, rec.joint_force);
  pack(r.joint_torque, 3, rec.joint_torque);
  rec.kinetic_energy.assign(r.kinetic_energy.data(), r.kinetic_energy.data() + nt);
  rec.potential_energy.assign(r.potential_energy.data(), r.potential_energy.data() + nt);
  rec.constraint_violation.assign(r.constraint_violation.data(), r.constraint_violation.data() + nt);

  // The element budget: all of it or none (a result filled by hand with the histories only).
  const std::size_t ne = r.force_elements.size();
  const bool budget = ne > 0 || r.power_conservative.size() > 0 || r.power_non_conservative.size() > 0 ||
                      r.element_force.size() > 0 || r.element_energy.size() > 0 ||
                      r.element_power_conservative.size() > 0 || r.element_power_non_conservative.size() > 0;
  // (time, item) row-major from an n_times × items matrix.
  auto pack_matrix = [nt, &fail](const Eigen::MatrixXd& m, std::size_t items, const char* name, std::vector<double>& out) {
    const bool empty_ok = items == 0 && m.size() == 0;
    if (!empty_ok && (static_cast<std::size_t>(m.rows()) != nt || static_cast<std::size_t>(m.cols()) != items))
      fail(fmt::format("{} is {} × {} for {} times × {} items", name, m.rows(), m.cols(), nt, items));
    out.clear();
    for (std::size_t t = 0; t < nt && items > 0; ++t)
      for (std::size_t i = 0; i < items; ++i) out.push_back(m(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(i)));
  };
  if (budget) {
    rec.force_elements = r.force_elements;
    pack_matrix(r.element_force, ne, "element_force", rec.element_force);
    pack_matrix(r.element_energy, ne, "element_energy", rec.element_energy);
    pack_matrix(r.element_power_conservative, ne, "element_power_conservative", rec.element_power_conservative);
    pack_matrix(r.element_power_non_conservative, ne, "element_power_non_conservative",
                rec.element_power_non_conservative);
    for (const Eigen::VectorXd* v : {&r.power_conservative, &r.power_non_conservative})
      if (static_cast<std::size_t>(v->size()) != nt) fail("power_conservative and power_non_conservative need one value per time");
    rec.power_conservative.assign(r.power_conservative.data(), r.power_conservative.data() + nt);
    rec.power_non_conservative.assign(r.power_non_conservative.data(), r.power_non_conservative.data() + nt);
  }

  // Floating bodies: the motion and force components per body, all or none.
  const std::vector<SimulationResults::Dof6>* components[] = {&r.motion, &r.excitation_force, &r.radiation_force,
                                                            &r.hydrostatic_force, &r.drift_force, &r.viscous_force};
  const char* component_names[] = {"motion", "excitation_force", "radiation_force", "hydrostatic_force",
                                   "drift_force", "viscous_force"};
  rec.floating = !r.motion.empty();
  if (rec.floating) {
    std::vector<double>* packed[] = {&rec.motion, &rec.excitation_force, &rec.radiation_force,
                                     &rec.hydrostatic_force, &rec.drift_force, &rec.viscous_force};
    for (int c = 0; c < 6; ++c) {
      rows_ok(*components[c], nb, component_names[c]);
      pack(*components[c], 6, *packed[c]);
    }
  } else {
    for (int c = 1; c < 6; ++c)
      if (!components[c]->empty()) fail(fmt::format("{} given without motion", component_names[c]));
  }
  const std::size_t np = static_cast<std::size_t>(r.points.rows());
  if (np > 0 || r.wave_elevation.size() > 0) {
    pack_matrix(r.wave_elevation, np, "wave_elevation", rec.wave_elevation);
    for (std::size_t p = 0; p < np; ++p) rec.points.push_back(r.points.row(static_cast<Eigen::Index>(p)).transpose());
  }
  const FloatingSetup& f = r.floating;
  if (f.n_bodies > 0) {
    auto report = std::make_shared<timedomain::FloatingReport>();
    const auto n = static_cast<Eigen::Index>(f.dofs.size());
    if (f.added_mass_infinite.rows() != n || f.added_mass_infinite.cols() != n)
      fail(fmt::format("floating.added_mass_infinite is {} × {} for {} DOFs", f.added_mass_infinite.rows(),
                       f.added_mass_infinite.cols(), n));
    if (f.added_mass_infinite_source != "bem" && f.added_mass_infinite_source != "ogilvie")
      fail("floating.added_mass_infinite_source is '" + f.added_mass_infinite_source + "' (expected bem or ogilvie)");
    report->n_bodies = f.n_bodies;
    report->n_dofs = static_cast<int>(n);
    report->added_mass_infinite = f.added_mass_infinite;
    report->added_mass_infinite_from_bem = f.added_mass_infinite_source == "bem";
    report->ogilvie_relative_spread = f.ogilvie_relative_spread;
    const Eigen::Index nk = f.kernel_time.size();
    if (static_cast<std::size_t>(nk) != f.retardation_kernel.size())
      fail(fmt::format("floating: {} kernel times for {} kernels", nk, f.retardation_kernel.size()));
    // The file's kernel_time is k·Δt (io::write_simulation): the given times must be those.
    const double dt = nk > 1 ? f.kernel_time[1] : 0.0;
    for (Eigen::Index k = 0; k < nk; ++k) {
      if (!(std::abs(f.kernel_time[k] - static_cast<double>(k) * dt) <= 1e-9 * static_cast<double>(k) * dt))
        fail(fmt::format("floating.kernel_time[{}] = {} is not {}·{} s (expected t_k = k Δt from 0)", k,
                         f.kernel_time[k], k, dt));
      const Eigen::MatrixXd& K = f.retardation_kernel[static_cast<std::size_t>(k)];
      if (K.rows() != n || K.cols() != n)
        fail(fmt::format("floating.retardation_kernel[{}] is {} × {} for {} DOFs", k, K.rows(), K.cols(), n));
    }
    report->kernels.time_step = dt;
    report->kernels.memory = f.kernel_memory;
    report->kernels.K = f.retardation_kernel;
    if (f.radiation == "state_space") {
      timedomain::StateSpaceFit fit;
      fit.n_dofs = static_cast<int>(n);
      fit.states = f.state_space_states;
      fit.max_error = f.state_space_max_error;
      fit.passivity_margin = f.state_space_passivity_margin;
      fit.band_error = f.state_space_band_error;
      report->fit = std::move(fit);
    }
    report->n_components = f.wave_components;
    report->wave_variance = f.wave_variance;
    report->drift_used = f.drift;
    rec.floating_report = std::move(report);
    rec.floating_dofs = f.dofs;
  }
  io::OutputAttributes attr;
  attr.scenario_file = r.scenario_file;
  attr.time_step = r.time_step;
  attr.summary = r.summary_json;
  attr.termination = r.termination;
  attr.wall_time_s = r.wall_time_s;
  attr.constraint_violation_max = r.constraint_violation_max;
  attr.energy_drift_max = r.energy_drift_max;
  attr.warnings = r.warnings;
  attr.answers.start_time = r.answers_start_time;
  attr.answers.end_time = r.answers_end_time;
  for (const auto& a : r.statistics)
    attr.answers.statistics.push_back(
        {a.quantity, a.item, a.component, a.unit,
         {a.mean, a.std, a.min, a.max, a.mpm, a.mean_standard_error, a.std_standard_error}, a.up_crossings, a.up_crossing_rate});
  for (const auto& q : r.rated)
    attr.answers.rated.push_back({q.quantity, q.item, q.kind, q.basis, q.rated, q.allowed, q.max, q.mpm, q.design,
                                  q.utilisation, q.safety_factor, q.pass});
  for (const auto& f : r.fatigue)
    attr.answers.fatigue.push_back({f.quantity, f.item, f.tn_curve, f.mbl, f.M, f.K, f.mean_ratio, f.cycles, f.damage,
                                    f.damage_per_hour});
  attr.scenario_identity = r.scenario_identity;
  io::write_simulation(path, rec, attr);
}

}  // namespace abreast
