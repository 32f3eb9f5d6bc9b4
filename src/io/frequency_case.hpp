// The frequency-domain case file (docs/design/INTERFACES.md "Frequency-domain case file"): YAML →
// FrequencyCase, with every error located ("case.yaml:12: unknown key 'drat' in
// bodies[0].mesh.box (expected one of: length, beam, draft, panel_size, grading)").
// Angles: keys ending in _deg are degrees; FrequencyCase holds radians. A body's `loading:`
// (io/loading_yaml.hpp) is resolved here: mass, COG, inertia and, without a mesh, the mesh.
// Depends on: io/yaml_util, bem/solver.hpp (Environment, SolverOptions).
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bem/solver.hpp"
#include "io/loading_yaml.hpp"
#include "io/yaml_util.hpp"

namespace abreast::io {

/// Where a body's hull comes from: a generator of mesh/generators.hpp, a mesh file, or (a
/// case built in a program, src/api) a mesh in memory.
struct MeshSource {
  enum class Kind { box, cylinder, sphere, wigley, file, mesh };
  Kind kind = Kind::box;
  double length = 0, beam = 0, draft = 0, radius = 0;  ///< m (as the generator needs)
  double panel_size = 0;                               ///< m
  double grading = 1.0;                                ///< box only
  Eigen::Vector3d center = Eigen::Vector3d::Zero();    ///< sphere centre, body frame
  std::filesystem::path file;                          ///< resolved against the case's folder
  mesh::Mesh mesh;                                     ///< Kind::mesh: the hull, body frame
  std::string where;                                   ///< "case.yaml:7" of the mesh key
};

struct BodyCase {
  std::string name;
  MeshSource mesh;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();           ///< body origin, global, m
  Eigen::Vector3d center_of_gravity = Eigen::Vector3d::Zero();  ///< body frame, m; the DOF reference
  std::optional<double> mass;                                   ///< kg; empty: displaced mass
  std::optional<Eigen::Vector3d> radii_of_gyration;             ///< m
  std::optional<Eigen::Matrix3d> inertia;                       ///< kg·m², about the COG, body axes (loading)
  std::optional<LoadingSource> loading;                         ///< mass, COG, inertia (and mesh) from a loading condition
  std::array<bool, 6> dofs{true, true, true, true, true, true}; ///< radiating DOFs
  /// DOFs held in the equation of motion (`fixed: true` holds all, `fixed_dofs: [...]` some);
  /// a DOF moves when it radiates and is not held.
  std::array<bool, 6> fixed_dofs{};
  Eigen::MatrixXd external_stiffness;  ///< 6 × 6 about the COG (N/m, N, N·m), or empty
  Eigen::MatrixXd external_damping;    ///< 6 × 6 about the COG (N·s/m ...), or empty
  std::string where;                                            ///< "case.yaml:LINE" of the body
};

/// A rectangle of free-surface points for pictures, evaluated at one frequency.
struct FreeSurfaceGrid {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  ///< m
  int nx = 0, ny = 0;                                  ///< points per direction (>= 1; 1: x_min only)
  double omega = 0;                                    ///< rad/s, finite > 0
  std::string where;                                   ///< "case.yaml:LINE"
};

/// `drift: {method: control_surface | pressure, control_surface_margin: m}`: mean drift
/// forces (hydro/drift.hpp) at every finite ω > 0 (docs/interfaces.md).
struct DriftCase {
  /// control_surface: F_x, F_y, M_z of each body from the momentum flux through a box round
  /// it (F_z, M_x, M_y by pressure integration); pressure: all six by pressure integration.
  std::string method = "control_surface";
  double control_surface_margin = 0.0;  ///< m; 0: automatic (three panel radii)
  std::string where;                    ///< "case.yaml:LINE"
};

struct FrequencyCase {
  std::string file;                       ///< the case file, as given
  std::string text;                       ///< its contents (recorded in the results)
  bem::Environment environment;
  std::vector<BodyCase> bodies;
  std::vector<double> omegas;             ///< rad/s, as listed (0 and inf allowed)
  std::vector<double> headings;           ///< rad
  std::vector<Eigen::Vector2d> free_surface_points;  ///< m
  std::vector<std::string> free_surface_points_where; ///< "case.yaml:LINE" of each point
  std::optional<FreeSurfaceGrid> free_surface_grid;
  /// Top-level `external_stiffness: {matrix: 6N × 6N}` / `external_damping` (couplings
  /// between bodies: hawsers, fenders, springs), in DOF order; empty when absent.
  Eigen::MatrixXd external_stiffness, external_damping;
  bem::SolverOptions options;
  std::string irregular_frequency_lid = "auto";      ///< auto | on | off
  std::optional<DriftCase> drift;                    ///< empty: no drift forces
};

/// Parses a case file, with `overrides` (`abreast solve --set`, io/yaml_util.hpp) applied
/// first; FrequencyCase::text then ends with their overrides_text(). Throws InputError
/// (file:line: what (expected what); "--set KEY: ..." for an overridden value).
FrequencyCase read_frequency_case(const std::filesystem::path& path, const std::vector<YamlOverride>& overrides = {});
/// Parses case text; `file` names it in messages and resolves relative mesh paths.
FrequencyCase parse_frequency_case(const std::string& text, const std::string& file,
                                   const std::vector<YamlOverride>& overrides = {});

/// C_ext (6N × 6N): the per-body blocks plus the top-level matrix (zero when none).
Eigen::MatrixXd total_external_stiffness(const FrequencyCase& c);
/// B_ext (6N × 6N), likewise.
Eigen::MatrixXd total_external_damping(const FrequencyCase& c);
/// 6N flags: the DOF moves (radiates and is not held).
std::vector<bool> free_motion_dofs(const FrequencyCase& c);

/// "Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw".
const std::array<std::string, 6>& dof_names();

}  // namespace abreast::io
