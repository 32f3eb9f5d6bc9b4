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

struct Scenario {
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
