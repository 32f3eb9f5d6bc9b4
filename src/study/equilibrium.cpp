// See equilibrium.hpp.
#include "study/equilibrium.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <vector>

#include "mbd/forces.hpp"
#include "mbd/linear_force.hpp"

namespace abreast::study {
namespace {

bool wave_driven(const std::string& type) { return type == "wave_excitation" || type == "wave_drift"; }

// The largest |v| + r_g |ω| over the bodies.
double max_speed(const std::vector<mbd::BodyState>& b, const std::vector<double>& rg) {
  double s = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) s = std::max(s, b[i].velocity.norm() + rg[i] * b[i].angular_velocity.norm());
  return s;
}

// The bodies at rest in data d: velocities and angular momenta zero.
void at_rest(mbd::SimulationData& d) {
  for (auto& b : d.bodies) b.velocity = b.angular_velocity = mbd::Vec3::Zero();
  for (auto& L : d.angular_momentum) L = mbd::Vec3::Zero();
}

}  // namespace

RestState relax(const io::Scenario& s) {
  if (!s.equilibrium) throw std::invalid_argument("relax_to_equilibrium: the scenario has no equilibrium options");
  const io::EquilibriumOptions& o = *s.equilibrium;
  const mbd::Model& model = s.model;
  const int nb = static_cast<int>(model.bodies.size());
  RestState out;
  EquilibriumReport& r = out.report;
  if (nb == 0) {
    r.converged = true;
    return out;
  }
  // The calm model: without the wave-driven elements, with the relaxation damping.
  mbd::Model calm = model;
  // Masses held at their t = 0 values (a followed cargo transfer would otherwise run on at the
  // relaxation's own clock and the system never settle): the model's masses are those at t = 0.
  calm.mass_schedules.clear();
  calm.elements.clear();
  for (const auto& e : model.elements)  // (in order: apply_rest_state matches them by position)
    if (!wave_driven(e->type())) calm.elements.push_back(e);
  // A load given as a time table is held at its t = 0 value: the statics are those of the
  // run's start, not of the relaxation's own clock (which runs on to max_time).
  for (mbd::ForceElement& fe : calm.forces)
    if (fe.type == mbd::ForceType::tabulated) {
      const auto table = mbd::make_force(fe);
      dynamic_cast<const mbd::AppliedForce&>(*table).load(0.0, fe.force, fe.moment);
      fe.type = mbd::ForceType::constant;
    }
  std::vector<int> bodies(static_cast<std::size_t>(nb));
  std::vector<double> rg(static_cast<std::size_t>(nb));
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(6 * nb, 6 * nb);
  for (int b = 0; b < nb; ++b) {
    const mbd::Body& body = model.bodies[static_cast<std::size_t>(b)];
    bodies[static_cast<std::size_t>(b)] = b;
    rg[static_cast<std::size_t>(b)] = std::sqrt(body.inertia.diagonal().maxCoeff() / body.mass);
    for (int k = 0; k < 3; ++k) {
      D(6 * b + k, 6 * b + k) = body.mass / o.damping_time;
      D(6 * b + 3 + k, 6 * b + 3 + k) = body.inertia(k, k) / o.damping_time;
    }
  }
  calm.elements.push_back(std::make_shared<mbd::LinearForce>("equilibrium_damping", bodies,
                                                             Eigen::MatrixXd::Zero(6 * nb, 6 * nb), D));
  mbd::Simulator relax(calm, s.options);
  const double h = s.options.time_step;
  const long max_steps = std::max(1L, std::lround(o.max_time / h));
  const long hold_steps = std::max(1L, std::lround(o.hold_time / h));
  // Steps until every body has stayed below the tolerance for hold_time (or max_time in all).
  const auto settle = [&] {
    long below = 0;
    while (r.steps < max_steps) {
      relax.step();
      ++r.steps;
      r.speed = max_speed(relax.state(), rg);
      if (!std::isfinite(r.speed)) throw std::invalid_argument("the equilibrium's relaxation diverged (NaN speeds)");
      below = r.speed < o.tolerance ? below + 1 : 0;
      if (below >= hold_steps) return true;
    }
    return false;
  };
  r.converged = settle();
  // Hawsers with a pretension carry it at rest (as mooring packages' statics set target
  // tensions): their rest lengths are moved to give the set tension at the settled length
  // (HawserForce::retarget_rest_length) and the system settles again, until every such hawser
  // is within pretension_tolerance of its set tension.
  std::vector<mbd::HawserForce*> targets;
  // (The relaxation's own elements, live: ForceElements hands out mutable elements.)
  const mbd::ForceElements& live = relax.data().elements;
  for (std::size_t e = 0; e < live.size(); ++e)
    if (auto* hw = dynamic_cast<mbd::HawserForce*>(live[e]); hw && !std::isnan(hw->pretension())) targets.push_back(hw);
  const auto pretension_error = [&] {
    double worst = 0.0;
    for (const auto* hw : targets) worst = std::max(worst, std::abs(hw->magnitude() / hw->pretension() - 1.0));
    return worst;
  };
  r.pretension_error = pretension_error();
  while (r.converged && !targets.empty() && r.pretension_error > o.pretension_tolerance &&
         r.pretension_iterations < o.pretension_iterations) {
    for (auto* hw : targets) hw->retarget_rest_length();
    ++r.pretension_iterations;
    r.converged = settle();
    r.pretension_error = pretension_error();
  }
  r.pretension_converged = targets.empty() || r.pretension_error <= o.pretension_tolerance;
  r.time = relax.time();

  // The rest state, and its residual: one more step from rest.
  out.data = relax.data();
  at_rest(out.data);
  {
    mbd::Simulator check(calm, s.options);
    mbd::SimulationData c = out.data;
    check.set_data(c);
    check.step();
    r.acceleration = max_speed(check.state(), rg) / h;
  }
  return out;
}

void apply_rest_state(const RestState& rest_state, mbd::Simulator& sim) {
  const mbd::SimulationData& rest = rest_state.data;
  // The run's simulator: the relaxed poses, lines and rows; its other elements as at t = 0.
  mbd::SimulationData d = sim.data();
  if (rest.bodies.empty()) return;  // nothing relaxed (no bodies)
  if (rest.bodies.size() != d.bodies.size() || rest.row_lambda.size() != d.row_lambda.size())
    throw std::invalid_argument("apply_rest_state: the rest state is of another model (body or constraint row counts differ)");
  d.bodies = rest.bodies;
  d.angular_momentum = rest.angular_momentum;
  d.row_gdot = rest.row_gdot;
  d.row_lambda = rest.row_lambda;
  d.row_kin = rest.row_kin;
  d.step_poses = rest.step_poses;
  // Matched by position, not by name: a simulator's elements are the model's `forces` (the
  // calm model has the same ones), then its `elements`; element e of the model is element
  // calm_index[e] of the calm model (the same prototype, so the same state layout), the
  // model's elements without the wave-driven ones, in order.
  const mbd::Model& model = sim.model();
  const std::size_t nf = model.forces.size();
  std::vector<std::size_t> calm_index(model.elements.size(), std::size_t(-1));  // model element → calm element
  for (std::size_t e = 0, c = 0; e < model.elements.size(); ++e)
    if (!wave_driven(model.elements[e]->type())) calm_index[e] = c++;
  for (std::size_t i = 0; i < d.elements.size(); ++i) {
    mbd::Force* target = d.elements[i];
    const std::string type = target->type();
    if (type != "mooring_line" && type != "hawser" && type != "fender" && type != "spring") continue;
    const std::size_t c = i < nf ? 0 : calm_index[i - nf];
    const std::size_t k = i < nf ? i : nf + c;
    const mbd::Force* source = c != std::size_t(-1) && k < rest.elements.size() ? rest.elements[k] : nullptr;
    if (!source || source->type() != type || source->name() != target->name())
      throw std::invalid_argument("apply_rest_state: " + type + " '" + target->name() +
                                  "' is not matched in the rest state (it is of another model)");
    std::vector<double> state;
    source->save_state(state);
    std::span<const double> in(state);
    target->load_state(in);
  }
  sim.set_data(d);
}

EquilibriumReport relax_to_equilibrium(const io::Scenario& s, mbd::Simulator& sim) {
  const RestState r = relax(s);
  apply_rest_state(r, sim);
  return r.report;
}

}  // namespace abreast::study
