// Multibody scenario files (docs/design/INTERFACES.md, "Multibody simulation"): YAML → mbd::Model plus
// the run settings. Every error names the file, the line and the key (io/yaml_util.hpp);
// unknown keys, wrong types, missing keys, unknown body names, non-unit axes and NaN are
// errors (abreast::InputError, exit code 2).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hydro/database.hpp"
#include "mbd/model.hpp"
#include "mbd/simulator.hpp"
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

struct Scenario {
  mbd::Model model;
  mbd::StepOptions options;  ///< time_step from `simulation.time_step`
  double duration = 0.0;     ///< s
  double output_step = 0.0;  ///< s, a multiple of the time step
  std::string file;          ///< where it came from
  std::string text;          ///< the text it was parsed from (a checkpoint is resumed only by the same text)
  /// Present when the scenario has `hydrodynamics` (floating bodies).
  std::shared_ptr<const FloatingScenario> floating;
};

/// Parses scenario text; `file` names it in messages.
Scenario parse_scenario(const std::string& text, const std::string& file);
/// Reads and parses a scenario file.
Scenario read_scenario(const std::string& path);

}  // namespace abreast::io
