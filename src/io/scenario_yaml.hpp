// Multibody scenario files (docs/design/INTERFACES.md, "Multibody simulation"): YAML → mbd::Model plus
// the run settings. Every error names the file, the line and the key (io/yaml_util.hpp);
// unknown keys, wrong types, missing keys, unknown body names, non-unit axes and NaN are
// errors (abreast::InputError, exit code 2). Floating bodies: io/scenario_floating.hpp; mooring
// lines (`line_types`, `seabed`, `current`, `lines`, `line_settle`): io/scenario_mooring.hpp.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hydro/database.hpp"
#include "io/yaml_util.hpp"
#include "mbd/loading_arm.hpp"
#include "mbd/model.hpp"
#include "mbd/simulator.hpp"
#include "io/scenario_fatigue.hpp"
#include "io/scenario_rated.hpp"
#include "mooring/line.hpp"
#include "timedomain/floating.hpp"
#include "waves/spectrum.hpp"

namespace abreast::io {

/// The water of a scenario with `hydrodynamics` (docs/design/INTERFACES.md "Time domain"): the
/// database it read, the floating bodies, the sea, and what the set-up found (its elements
/// and mass block are already in Scenario::model).
struct FloatingScenario {
  std::string database_file;                   ///< as resolved (relative to the scenario)
  hydro::Database database;
  std::vector<timedomain::FloatingBody> bodies;
  std::optional<timedomain::Sea> sea;
  std::shared_ptr<const waves::Spectrum> spectrum;  ///< irregular seas
  timedomain::FloatingOptions options;
  timedomain::FloatingReport report;
  std::vector<Eigen::Vector2d> output_points;  ///< wave gauges (x, y), m
  /// η at (x, y, t) of the scenario's sea (0 in calm water), m.
  double elevation(double x, double y, double t) const;
};

/// One mooring line of a scenario with `lines` (io/scenario_mooring.hpp).
struct MooringLineInfo {
  std::string name;
  int element = 0;               ///< index in Scenario::model.elements
  double length = 0.0;           ///< unstretched, m
  int elements = 0;              ///< ANCF elements (nodes: elements + 1)
  double mbl = mooring::kNaN;    ///< smallest MBL of its segments, N (NaN: none given)
  bool settled = false;          ///< settled to static equilibrium before t = 0
  bool settle_converged = false; ///< the settle reached its speed tolerance before its max_time
  double settle_time = 0.0;      ///< simulated seconds the settle took
  /// The line's outputs at t = 0: those of the settled line (NaN when not settled).
  mooring::LineOutput initial;
};

/// The mooring lines of a scenario and how they were settled.
struct MooringScenario {
  std::vector<MooringLineInfo> lines;
  bool settle = true;
  double settle_time_step = 0.0;        ///< s (default: simulation.time_step)
  double settle_max_time = 600.0;       ///< s
  double settle_speed_tolerance = 1e-6; ///< m/s
  double setup_time_s = 0.0;            ///< wall time of the lines' set-up and settle, s
};

/// The loading arms of a scenario with `loading_arms` (io/scenario_arms.hpp; their bodies and
/// joints are in Scenario::model).
struct ArmsScenario {
  std::vector<mbd::LoadingArm> arms;
};

/// `simulation.equilibrium` (added for the reference job, study/equilibrium.hpp): the static
/// equilibrium of the moored, connected system in calm water before the run, by dynamic
/// relaxation (the run's own forces without the waves, plus damping M/τ on every moving body).
struct EquilibriumOptions {
  double tolerance = 1e-5;     ///< m/s: every body's |v| + r_g |ω| below it ...
  double hold_time = 20.0;     ///< s ... for this long
  double max_time = 3000.0;    ///< s of relaxation at most (then a warning)
  double damping_time = 10.0;  ///< τ, s: the added damping D = diag(m, m, m, I) / τ
  double pretension_tolerance = 1e-3;  ///< hawsers with `pretension`: max |T/T_set − 1| at rest
  int pretension_iterations = 10;      ///< ... re-settles at most
};

/// `relative_motion` (added for the reference job, io/scenario_relative.hpp): the motion of
/// body2 relative to body1 and gap widths between them.
struct GapStation {
  std::string name;
  mbd::Vec3 point1 = mbd::Vec3::Zero(), point2 = mbd::Vec3::Zero();  ///< body1 / body2 axes about the COG
  mbd::Vec3 direction = mbd::Vec3::UnitY();                          ///< unit, body1 axes
};
struct RelativeMotion {
  int body1 = 0, body2 = 0;
  std::vector<GapStation> gaps;
};

struct Scenario {
  /// The stability cases bodies' `loading:` keys read (resolved paths, in body order): part of
  /// a checkpoint's inputs digest (io/checkpoint.hpp), like the database.
  std::vector<std::string> loading_files;
  /// Present with `relative_motion`.
  std::optional<RelativeMotion> relative_motion;
  /// Present with `simulation.equilibrium`.
  std::optional<EquilibriumOptions> equilibrium;
  mbd::Model model;
  mbd::StepOptions options;  ///< time_step from `simulation.time_step`
  double duration = 0.0;     ///< s
  double output_step = 0.0;  ///< s, a multiple of the time step
  std::string file;          ///< where it came from
  std::string text;          ///< the text it was parsed from (a checkpoint is resumed only by the same text)
  /// Present when the scenario has `hydrodynamics` (floating bodies).
  std::shared_ptr<const FloatingScenario> floating;
  /// Present when the scenario has `lines` (mooring lines; their elements are in model.elements).
  std::shared_ptr<const MooringScenario> mooring;
  /// Fatigue inputs of the lines and hawsers (io/scenario_fatigue.hpp; study/run_answers.hpp).
  std::vector<FatigueSpec> fatigue;
  /// Rated loads of the lines, hawsers and fenders (io/scenario_rated.hpp; study/run_answers.hpp).
  std::vector<RatedSpec> rated;
  /// Present when the scenario has `loading_arms`.
  std::shared_ptr<const ArmsScenario> arms;
};

/// Parses scenario text; `file` names it in messages. `overrides` (`abreast simulate --set`,
/// io/yaml_util.hpp) are applied to the YAML first; Scenario::text then ends with their
/// overrides_text(), so a checkpoint or run file of the overridden scenario is told apart.
Scenario parse_scenario(const std::string& text, const std::string& file, const std::vector<YamlOverride>& overrides = {});
/// Reads and parses a scenario file.
Scenario read_scenario(const std::string& path, const std::vector<YamlOverride>& overrides = {});

}  // namespace abreast::io
