// Time histories of a multibody run and their NetCDF file (docs/design/INTERFACES.md, "Multibody
// simulation"): dims time, body, joint, xyz, quat; variables position, orientation (w
// first), velocity, angular_velocity (global), joint_force and joint_torque (load of
// body1 on body2 at the joint point, global), kinetic_energy, potential_energy,
// constraint_violation; dim force_element (names: the model's forces, then its elements) with
// element_force (tension, reaction or |F|, N), element_energy (stored energy V, J),
// element_power_conservative (−dV/dt, W) and element_power_non_conservative (W, power of
// damping and applied loads on the bodies), and their sums over the elements power_conservative
// and power_non_conservative (time), written when the record carries them (append() fills
// them; a record filled by hand with the body and joint histories only has none). The budget:
// d(kinetic + potential)/dt =
// power_non_conservative (mbd/force.hpp; docs/multibody.md, "Energy and power").
// Mass schedules (`follow_transfer`): body_mass (time, body) and body_cog (time, body, xyz).
// Mooring lines (docs/design/INTERFACES.md "Time domain", the model's mooring::MooringLine
// elements in model order): dim line (names) with line_length, line_elements, line_mbl;
// fairlead_tension, anchor_tension, touchdown (arc length from the anchor of the touchdown
// point, m, NaN when none touches), grounded_length (time, line); fairlead_force and
// anchor_force (time, line, xyz: the force the line exerts on its fairlead / anchor, global);
// dims node and element over all lines in line order, with node_line, element_line (index of
// the line) and node_arc_length (unstretched, from the anchor); node_position (time, node,
// xyz) and element_tension (time, element: mean axial force of the element's Gauss points).
// Before the first step a line has no multipliers: the record at t = 0 takes its tensions,
// end forces and grounded length from `line_initial` (the settled line's outputs,
// io/scenario_mooring.hpp), NaN without it; positions and touchdown come from its shape.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <memory>

#include <Eigen/Core>

#include "io/run_answers_output.hpp"
#include "io/stability_output.hpp"
#include "mbd/simulator.hpp"
#include "mooring/line.hpp"
#include "timedomain/floating.hpp"

namespace abreast::io {

struct SimulationRecord {
  std::vector<std::string> bodies, joints, force_elements;
  std::vector<double> time;                                      // (time)
  std::vector<double> position, velocity, angular_velocity;      // (time, body, 3)
  std::vector<double> orientation;                               // (time, body, 4)
  std::vector<double> joint_force, joint_torque;                 // (time, joint, 3)
  std::vector<double> kinetic_energy, potential_energy, constraint_violation;  // (time)
  std::vector<double> element_force, element_energy;                          // (time, force_element)
  std::vector<double> element_power_conservative, element_power_non_conservative;  // (time, force_element)
  std::vector<double> power_conservative, power_non_conservative;            // (time)

  // Floating bodies (docs/design/INTERFACES.md "Time domain"), when the model has
  // hydrodynamic force elements (hydro_forces.hpp): `motion` (time, body, dof) = the COG's
  // displacement from t = 0 (global, m) and roll, pitch, yaw of R R₀ᵀ (R = Rz(yaw) Ry(pitch)
  // Rx(roll), rad); per body the force of each hydrodynamic component at the recorded state
  // (time, body, dof: force at the COG, N, and moment about it, N·m, global) — radiation_force
  // is the memory part −μ(t) only (the A∞ part is inertia in the mass block).
  bool floating = false;
  std::vector<double> motion;
  std::vector<double> excitation_force, radiation_force, hydrostatic_force, drift_force, viscous_force;
  /// Bodies whose mass follows a schedule (mbd/mass_schedule.hpp: `follow_transfer`): when the
  /// model has one, body_mass (time, body, kg) and body_cog (time, body, xyz: centre of gravity
  /// − the body's reference point `position`, body axes, m) of every body.
  bool mass_schedules = false;
  std::vector<double> body_mass, body_cog;
  /// Wave gauges (x, y) and η there (time, point), filled by the caller (study) after append().
  std::vector<Eigen::Vector2d> points;
  std::vector<double> wave_elevation;
  /// Set-up of the floating bodies (kernels, A∞, fit) for the file; null without water.
  std::shared_ptr<const timedomain::FloatingReport> floating_report;
  std::vector<std::string> floating_dofs;  ///< BODY__Surge … of the floating bodies (report matrices)
  /// The connections' linearised stiffness at the static equilibrium (study/linearise.hpp),
  /// (radiating_dof j, influenced_dof i) over floating_dofs, row-major in j; empty: none (no
  /// equilibrium). Written as `connection_stiffness`; a checkpoint keeps it.
  std::vector<double> connection_stiffness;

  // Mooring lines (file header), found in the model by the constructor.
  std::vector<std::string> lines;
  std::vector<double> line_length, line_mbl;  ///< (line) unstretched m; smallest segment MBL, N (NaN: none)
  std::vector<int> line_elements;             ///< (line)
  std::vector<int> node_line, element_line;   ///< (node), (element): index of the line
  std::vector<double> node_arc_length;        ///< (node) m from the line's anchor
  /// Per line: its outputs at t = 0 (set by the caller before the first append; empty: NaN).
  std::vector<mooring::LineOutput> line_initial;
  std::vector<double> fairlead_tension, anchor_tension, touchdown, grounded_length;  // (time, line)
  std::vector<double> fairlead_force, anchor_force;                                 // (time, line, 3)
  std::vector<double> node_position;                                                // (time, node, 3)
  std::vector<double> element_tension;                                              // (time, element)

  // Loading arms (mbd/loading_arm.hpp; docs/loading_arms.md), filled by the caller (study):
  // dims arm (names), arm_angle (slew, inboard, outboard), arm_limit (alarm_lo, alarm_hi,
  // disconnect_lo, disconnect_hi); written when `arms` is not empty.
  std::vector<std::string> arms;
  std::vector<double> arm_angles;                 ///< (time, arm, arm_angle), rad
  std::vector<double> arm_limits;                 ///< (arm, arm_angle, arm_limit), rad
  std::vector<double> arm_time_beyond_alarm;      ///< (arm, arm_angle), s
  std::vector<double> arm_time_beyond_disconnect; ///< (arm, arm_angle), s
  std::vector<double> arm_first_disconnect_time;  ///< (arm), s; NaN: none
  // Two bodies' relative motion (scenario `relative_motion`, io/scenario_relative.hpp), filled
  // by the study after append(): motion(body2) − motion(body1) and the gap widths.
  std::string relative_body1, relative_body2;  ///< empty: none
  std::vector<double> relative_motion;         // (time, dof)
  std::vector<std::string> gaps;               ///< gap station names
  std::vector<double> gap_width;               // (time, gap) m

  explicit SimulationRecord(const mbd::Model& model);
  /// Appends the simulator's current state.
  void append(const mbd::Simulator& sim);
  /// Body b's `motion` at state s: COG displacement from t = 0 (global) and roll, pitch, yaw of
  /// R R0ᵀ (R = Rz Ry Rx), as the `motion` variable (which only floating scenarios record).
  std::array<double, 6> body_motion(const mbd::BodyState& s, std::size_t b) const;

 private:
  std::vector<mbd::Vec3> c0_;
  std::vector<mbd::Mat3> R0_;
  Eigen::VectorXd scratch_;
  std::vector<int> line_element_;  // per line: its index among the simulator's elements
};

/// A per-time series of SimulationRecord by name. record_series() lists every one (the
/// checkpoint stores and restores them all: a series added to the record goes there too).
struct RecordSeries {
  const char* name;
  std::vector<double> SimulationRecord::*values;
};
const std::vector<RecordSeries>& record_series();

/// Global attributes of the file. The run summary (study/summary.hpp; docs/interfaces.md
/// "Run summary") is written when `summary` is not empty: `summary` (one JSON object),
/// `termination`, `wall_time_s`, `constraint_violation_max`, `energy_drift_max`, and the
/// physics warnings as `warnings` (one per line) and `n_warnings`.
struct OutputAttributes {
  std::string scenario_file;
  double time_step = 0.0;                ///< s
  std::string summary;                   ///< JSON (study::Summary::to_json)
  std::string termination;               ///< completed | wall_time_limit | diverged
  double wall_time_s = 0.0;              ///< s, the study without the file output
  double constraint_violation_max = 0.0; ///< m or rad, over every step
  double energy_drift_max = 0.0;         ///< J, max |E − E(0)| over every step
  std::vector<std::string> warnings;
  /// Statistics and fatigue of the run (study/run_answers.hpp), written when not empty.
  RunAnswers answers;
  /// The stability along the transfer (study/transfer_stability.hpp; io/stability_output.hpp
  /// "In a simulation file"), written when not empty.
  RunStability stability;
  /// What the run was made from (study::scenario_identity: scenario text with its overrides,
  /// input files, abreast version): global attribute `scenario_identity` when not empty. A
  /// sweep reuses a run file whose identity is the run's (study/scenario_runs.hpp).
  std::string scenario_identity;
};

/// Writes the record atomically. @throws std::runtime_error on a NetCDF failure.
void write_simulation(const std::filesystem::path& path, const SimulationRecord& record,
                      const OutputAttributes& attributes);

}  // namespace abreast::io
