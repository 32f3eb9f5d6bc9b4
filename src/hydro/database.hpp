// The hydrodynamic database of a frequency-domain run, in the physics layer (as Capytaine keeps
// its dataset with the physics and files only serialise it): run description, bodies and
// DOFs, A(ω), B(ω), the Froude–Krylov and diffraction forces per heading, C, M, optional
// RAOs, free-surface elevations and mean drift forces. Matrices (i, j): influenced DOF i,
// radiating DOF j, 6 DOFs per body (Surge, Sway, Heave, Roll, Pitch, Yaw) about each body's
// reference point, which abreast puts at the body's centre of gravity. ω = 0 and ω = +inf
// may appear in `omegas` (the limits the BEM computes). io/dataset.hpp reads and writes it
// (NetCDF, Capytaine's layout: docs/design/INTERFACES.md "NetCDF results"); the time domain
// (timedomain/floating.hpp) builds its force elements from it.
// Depends on: Eigen.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace abreast::hydro {

struct Database {
  // Run description.
  std::string case_file, case_text, mesh_statistics, formulation, precision;
  std::vector<std::string> warnings;
  int n_panels = 0;
  double rho = 1000.0, g = 9.81, water_depth = 0.0;  ///< water_depth = +inf in deep water

  // Run summary (study/summary.hpp; docs/interfaces.md "Run summary"): the global
  // attributes `summary` (one JSON object), `termination`, `symmetry_used`, `lids` and
  // `wall_time_s`, written when `summary` is not empty. Files without them read back with
  // these empty and wall_time_s NaN.
  std::string summary;        ///< JSON (study::Summary::to_json)
  std::string termination;    ///< completed | wall_time_limit
  std::string symmetry_used;  ///< "none", "x = 0", "y = 0", "x = 0 and y = 0"
  std::string lids;           ///< per body "NAME: on|off (reason)", joined by "; "
  double wall_time_s = std::numeric_limits<double>::quiet_NaN();  ///< s, the study without the file output
  /// What the database was built from (study/scenario_runs.hpp: the case text, its meshes'
  /// and loading files' content, the abreast version): the global attribute `inputs_digest`,
  /// written when not empty (a database a scenario's `hydrodynamics.case` built); "" when absent.
  std::string inputs_digest;

  // Bodies and DOFs.
  std::vector<std::string> body_names;
  std::vector<Eigen::Vector3d> body_positions;           ///< global, m
  std::vector<Eigen::Vector3d> body_centers_of_gravity;  ///< body frame, m
  /// Per body: what came from a loading condition (`loading:`), "" when nothing; written as the
  /// global attribute BODY__loading (and BODY__loading_draft, m) when not empty.
  std::vector<std::string> body_loading;
  std::vector<double> body_loading_draft;                ///< m, NaN when none
  std::vector<std::string> dof_names;                    ///< 6N, "BODY__Surge" ...

  // Coordinates.
  std::vector<double> omegas;    ///< rad/s
  std::vector<double> headings;  ///< rad
  std::vector<double> wave_numbers;  ///< 1/m, per omega

  // Per frequency (index = omega index). Matrices (i, j): influenced i, radiating j.
  std::vector<Eigen::MatrixXd> added_mass, radiation_damping;  ///< n × n
  std::vector<Eigen::MatrixXcd> froude_krylov, diffraction;    ///< headings × n

  Eigen::MatrixXd hydrostatic_stiffness;  ///< n × n (influenced, radiating)
  Eigen::MatrixXd inertia_matrix;         ///< n × n

  // Optional (empty when not computed).
  std::vector<Eigen::MatrixXcd> rao;                    ///< per omega: headings × n
  std::vector<Eigen::Vector2d> points;                  ///< free-surface gauges, m
  std::vector<Eigen::MatrixXcd> free_surface_elevation; ///< per omega: headings × points

  // Optional free-surface picture at one frequency (empty grid_x when not computed):
  // written as free_surface_grid_elevation (complex, wave_direction, grid_y, grid_x).
  std::vector<double> grid_x, grid_y;          ///< m
  double grid_omega = 0.0;                     ///< rad/s
  Eigen::MatrixXcd free_surface_grid_elevation; ///< headings × (ny·nx), index iy·nx + ix; NaN inside hulls

  // Optional mean drift forces (hydro/drift.hpp; empty when not computed), per unit wave
  // amplitude squared, N/m² or N·m/m²: drift_force(omega, wave_direction, influenced_dof)
  // per body about its centre of gravity, and drift_force_far_field(omega, wave_direction,
  // far_field_dof = Surge, Sway, Yaw) on the whole group (yaw about the global origin).
  std::vector<Eigen::MatrixXd> drift_force;            ///< per omega: headings × n; NaN where not computed
  std::vector<Eigen::MatrixXd> drift_force_far_field;  ///< per omega: headings × 3
  std::string drift_method;                            ///< control_surface | pressure

  int n_dofs() const { return static_cast<int>(dof_names.size()); }
};

/// The mean drift of one DOF (influenced_dof index) at one heading index as a table for
/// the time domain: finite ω > 0 with finite drift only, ω increasing, ready for
/// hydro::newman_slow_drift (Newman's slow-drift approximation). Throws
/// std::invalid_argument when the dataset has no drift forces, an index is out of range
/// or fewer than 2 frequencies remain.
struct DriftTable {
  std::vector<double> omega;  ///< rad/s
  std::vector<double> drift;  ///< N/m² or N·m/m²
};
DriftTable drift_table(const Database& d, std::size_t heading, std::size_t dof);


}  // namespace abreast::hydro
