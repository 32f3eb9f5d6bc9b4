// libabreast public API: the multibody time-domain scenario (what `abreast simulate` runs):
// rigid bodies with hinge, spherical, fixed, prismatic and distance joints, springs,
// hawsers (tension only) and fenders (compression only), stepped with the SPOOK
// discretisation (docs/multibody.md), and its time histories.
//
// A scenario is read from YAML (docs/interfaces.md, "Multibody simulation"); the model it
// describes stays inside the library (Scenario holds it behind a shared, immutable
// pointer, so copies are cheap and internals can change). Conventions: SI units, z up,
// global frame; orientations are unit quaternions body → global with w first; a joint's
// load is the force and moment that its body1 exerts on its body2 at the joint point.
// Floating bodies (a scenario with `hydrodynamics`, the Cummins equation of
// docs/theory_timedomain.md §8): `motion` is the COG's displacement from t = 0 (global, m)
// and roll, pitch, yaw of R R₀ᵀ with R = Rz(yaw) Ry(pitch) Rx(roll) (rad); each force
// component is the force at the COG (N) and the moment about it (N·m), global axes, DOF
// order surge, sway, heave, roll, pitch, yaw; matrices over the floating DOFs (A∞, K(t))
// are indexed (influenced i, radiating j), as FrequencyResults' added_mass.
// Self-contained: includes Eigen, the standard library and abreast/bem.hpp (for
// RunOptions) only.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "abreast/bem.hpp"

namespace abreast {

/// A parsed, checked multibody scenario. Build it with load_scenario or parse_scenario.
/// The accessors throw std::invalid_argument on an empty (default-constructed) Scenario.
class Scenario {
 public:
  struct Impl;
  Scenario() = default;  ///< an empty scenario; run_simulation throws std::invalid_argument on it
  explicit Scenario(std::shared_ptr<const Impl> impl);

  bool empty() const { return !impl_; }
  const std::string& file() const;              ///< the file (or name) it came from
  const std::string& text() const;              ///< its YAML text
  std::vector<std::string> body_names() const;  ///< in file order
  std::vector<std::string> joint_names() const; ///< in file order
  std::vector<std::string> force_names() const; ///< force elements: the built-in kinds in file order, then the others (linear)
  double time_step() const;                     ///< h, s
  double duration() const;                      ///< s
  double output_step() const;                   ///< s, a multiple of h
  const Impl& impl() const;                     ///< for the library's implementation

 private:
  std::shared_ptr<const Impl> impl_;
};

/// Reads and checks a scenario file.
/// @throws InputError "FILE:LINE: what (expected what)" on an unknown key, a wrong type, a
///         missing key, an unknown body name, a non-unit axis, NaN, an inconsistent model.
Scenario load_scenario(const std::filesystem::path& path);

/// Parses and checks scenario text; `name` stands for the file in messages.
/// @throws InputError as load_scenario.
Scenario parse_scenario(const std::string& text, const std::string& name = "<scenario>");

/// What the set-up of the floating bodies used and found (timedomain::add_floating_bodies;
/// the file's added_mass_infinite, kernel_time, retardation_kernel and its attributes, the
/// run summary's fields). n_bodies = 0 and everything empty without floating bodies.
struct FloatingSetup {
  int n_bodies = 0;                         ///< floating bodies
  std::vector<std::string> dofs;            ///< BODY__Surge … of the floating bodies (6 per body): the matrices' order
  std::string radiation;                    ///< convolution | state_space | none
  std::string added_mass_infinite_source;   ///< bem (the database's ω = ∞ result) | ogilvie
  Eigen::MatrixXd added_mass_infinite;      ///< A∞ in the mass block, n × n (kg, kg·m, kg·m²)
  double ogilvie_relative_spread = 0.0;     ///< of Ogilvie's A∞ over the band
  double ogilvie_relative_difference = 0.0; ///< Ogilvie's vs the database's A(∞); NaN without one
  Eigen::VectorXd kernel_time;              ///< s, t_k = k Δt from 0 (empty with radiation none)
  std::vector<Eigen::MatrixXd> retardation_kernel;  ///< K(t_k) = (2/π)∫B(ω) cos ωt dω, n × n each
  double kernel_memory = 0.0;               ///< s, the memory window
  int state_space_states = 0;               ///< radiation state_space: total states of the fit
  double state_space_max_error = 0.0;       ///< worst kernel-entry error of the fit
  double state_space_passivity_margin = 0.0;
  double state_space_band_error = 0.0;      ///< max |Re K_fit(iω) − B(ω)| over the band, relative
  int wave_components = 0;                  ///< components of the sea (0: calm water)
  double wave_variance = 0.0;               ///< m², Σ a_i²/2
  bool drift = false;                       ///< mean / slow drift applied
};

/// Time histories of a run, one record every output_step from t = 0 (and the last step).
/// Per body / joint / force element, matrices with one row per record.
struct SimulationResults {
  std::string scenario_file;                  ///< where the scenario came from
  double time_step = 0.0;                     ///< s
  std::vector<std::string> bodies, joints;    ///< names
  Eigen::VectorXd time;                       ///< s
  std::vector<Eigen::MatrixX3d> position;     ///< per body: COG, global, m
  std::vector<Eigen::MatrixX4d> orientation;  ///< per body: (w, x, y, z), body → global
  std::vector<Eigen::MatrixX3d> velocity;     ///< per body: COG velocity, global, m/s
  std::vector<Eigen::MatrixX3d> angular_velocity;  ///< per body: global, rad/s
  std::vector<Eigen::MatrixX3d> joint_force;  ///< per joint: body1 on body2, global, N
  std::vector<Eigen::MatrixX3d> joint_torque; ///< per joint: about the joint point, global, N·m
  Eigen::VectorXd kinetic_energy;             ///< J
  Eigen::VectorXd potential_energy;           ///< gravity and elastic, J
  Eigen::VectorXd constraint_violation;       ///< max |g| over the hard joint rows, m or rad

  // Energy and power budget per force element (docs/multibody.md, "Energy and power"):
  // columns in force_elements order (Scenario::force_names).
  std::vector<std::string> force_elements;    ///< names
  Eigen::MatrixXd element_force;              ///< tension (spring, hawser), reaction (fender) or |F|, N
  Eigen::MatrixXd element_energy;             ///< energy stored in the element, J
  Eigen::MatrixXd element_power_conservative; ///< −dV/dt, W
  Eigen::MatrixXd element_power_non_conservative;  ///< damping and applied loads on the bodies, W
  Eigen::VectorXd power_conservative;         ///< Σ element_power_conservative, W
  Eigen::VectorXd power_non_conservative;     ///< Σ element_power_non_conservative = d(kinetic + potential)/dt, W

  // Floating bodies (empty without them): per body (every body of the scenario), n_times × 6.
  using Dof6 = Eigen::Matrix<double, Eigen::Dynamic, 6>;
  std::vector<Dof6> motion;                   ///< COG displacement from t = 0 (m), roll, pitch, yaw (rad)
  std::vector<Dof6> excitation_force;         ///< first-order wave excitation (ramped), N and N·m
  std::vector<Dof6> radiation_force;          ///< memory part −μ(t) (the A∞ part is in the mass block)
  std::vector<Dof6> hydrostatic_force;        ///< −C Δx plus the buoyancy at rest
  std::vector<Dof6> drift_force;              ///< mean / Newman slow drift
  std::vector<Dof6> viscous_force;            ///< linear and quadratic viscous damping
  Eigen::MatrixX2d points;                    ///< wave gauges (x, y), m, one row each
  Eigen::MatrixXd wave_elevation;             ///< incident η at the gauges, m, n_times × points
  FloatingSetup floating;                     ///< the set-up (n_bodies = 0 without water)

  // Run summary (docs/interfaces.md "Run summary"), written to the file's attributes.
  std::string summary_json;                   ///< one JSON object: what the run used and how it ended
  std::string termination;                    ///< "completed" | "wall_time_limit" | "diverged"
  double wall_time_s = 0.0;                   ///< s, the run without the file output
  double constraint_violation_max = 0.0;      ///< m or rad, over every step (not only the records)
  double energy_drift_max = 0.0;              ///< J, max |E − E(0)| over every step
  std::vector<std::string> warnings;          ///< physics warnings of the run

  // The answers of the run (docs/post_processing.md; docs/design/INTERFACES.md "Answers of a
  // run"): statistics over [answers_start_time, answers_end_time] and fatigue, as in the file.
  struct Statistic {
    std::string quantity, item, component, unit;
    double mean = 0.0, std = 0.0, min = 0.0, max = 0.0, mpm = 0.0;  ///< mpm = mean + std √(2 ln N)
    long up_crossings = 0;
    double up_crossing_rate = 0.0;  ///< Hz
    /// Standard errors of mean and std estimated from the record (docs/post_processing.md §2a).
    double mean_standard_error = 0.0, std_standard_error = 0.0;
  };
  /// A line, hawser or fender against its rated load (docs/design/INTERFACES.md "Rated loads").
  struct Rated {
    std::string quantity, item, kind, basis;
    double rated = 0.0, allowed = 0.0, max = 0.0, mpm = 0.0, design = 0.0;  ///< N
    double utilisation = 0.0, safety_factor = 0.0;
    bool pass = false;
  };
  struct Fatigue {
    std::string quantity, item, tn_curve;
    double mbl = 0.0, M = 0.0, K = 0.0, mean_ratio = 0.0, cycles = 0.0, damage = 0.0, damage_per_hour = 0.0;
  };
  double answers_start_time = 0.0, answers_end_time = 0.0;  ///< s
  std::vector<Statistic> statistics;
  std::vector<Fatigue> fatigue;
  std::vector<Rated> rated;
  /// What the run was made from (scenario text, database file, abreast version): the file's
  /// attribute `scenario_identity` (docs/design/INTERFACES.md "Runs of a scenario"); "" writes none.
  std::string scenario_identity;
};

/// Runs the scenario for its duration (or until the state is no longer finite:
/// termination "diverged", the last record the first non-finite state; or until
/// options.max_wall_time_s). Progress: at most 1000 reports after set-up.
/// @throws InputError when the model cannot be set up (an inconsistent scenario),
///         std::invalid_argument on an empty Scenario or invalid options.
SimulationResults run_simulation(const Scenario& scenario, const RunOptions& options = {});

/// Writes the time histories as `abreast simulate -o` does (NetCDF: dims time, body,
/// joint, xyz, quat; force_element with the budget, when given; dof, point, influenced_dof,
/// radiating_dof, kernel_time with floating bodies), atomically: the results of
/// run_simulation give the command's file. The file's kernel_time is k·Δt with Δt =
/// floating.kernel_time(1). @throws std::invalid_argument on inconsistent sizes (a budget or
/// floating part given in part, kernel_time not k·Δt to 1e-9 relative), std::runtime_error
/// on a NetCDF failure.
void write_simulation(const SimulationResults& results, const std::filesystem::path& path);

}  // namespace abreast
