// Checkpoints of a simulation run (`abreast simulate --checkpoint`, study::run_simulation;
// docs/design/INTERFACES.md "Multibody simulation", docs/multibody.md "Checkpoints"): one
// NetCDF-4 file written atomically (NetcdfFile::write: a temporary file beside it, renamed
// over it when complete), so the file on disk is always a whole checkpoint — the newest one
// or, if the run was killed while writing, the one before — never half of one. It holds
//   attributes  title, abreast_version, checkpoint_format (1), scenario_file, time_step (s),
//               steps, time (s): where the run was
//   scenario_text (string)       the scenario file's text: a resume needs the same text
//   inputs_digest (string)       size and hash of the files the scenario reads (the
//                                hydrodynamic database): a resume needs the same files
//   simulator_data (doubles)     mbd::save_data: bodies, angular momenta, rows' memory, step
//                                poses, the force elements' own state — every value bit for bit
//   statistic_name, statistic    the study's running statistics (energy drift, ...)
//   run_warning (strings)        warnings the run raised so far
//   record_<series> (doubles)    every series of the record so far (io::record_series()):
//                                the resumed run writes the whole output file
//   record_connection_stiffness  the connections linearised at rest (not a series; empty: none)
// A resumed run (same scenario, same abreast build) continues bit for bit as if it had never
// stopped: doubles are stored as doubles (NetCDF NC_DOUBLE, no conversion).
// Depends on: io (netcdf_file, scenario_yaml, simulation_output), core (errors).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "io/scenario_yaml.hpp"
#include "io/simulation_output.hpp"

namespace abreast::io {

struct Checkpoint {
  std::string abreast_version = ABREAST_VERSION;
  std::string scenario_file;   ///< as given to the run (information only)
  std::string scenario_text;   ///< Scenario::text
  std::string inputs_digest;   ///< scenario_inputs_digest()
  double time_step = 0.0;      ///< s
  long steps = 0;              ///< steps taken
  double time = 0.0;           ///< s
  std::vector<double> simulator;  ///< mbd::save_data
  std::vector<std::pair<std::string, double>> statistics;  ///< the study's, by name
  std::vector<std::string> warnings;                       ///< raised by the run so far
};

/// Size and hash of the files the scenario reads besides itself (the hydrodynamic
/// database, then the stability case of every body's `loading:`; not their paths, which may be
/// spelled otherwise from another directory); empty without any. The hash is std::hash of the bytes (64 bits): it tells
/// files apart, it is not a cryptographic check.
std::string scenario_inputs_digest(const Scenario& scenario);
/// "N bytes, hash H" of a file's bytes (std::hash, 64 bits), "unreadable" when it cannot be read.
std::string file_digest(const std::string& path);

/// Writes the checkpoint and the record so far to `path`, atomically.
/// @throws std::runtime_error on a NetCDF failure, InputError for a missing directory.
void write_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint, const SimulationRecord& record);

/// Reads a checkpoint; `record` (built from the scenario's model) gets its series.
/// @throws InputError naming the file when it is not a readable checkpoint.
Checkpoint read_checkpoint(const std::filesystem::path& path, SimulationRecord& record);

/// Refuses (InputError naming the scenario file, and its first differing line) a checkpoint
/// written for another scenario text, other input files, another abreast version or another
/// time step.
void check_checkpoint(const Checkpoint& checkpoint, const Scenario& scenario, const std::filesystem::path& path);

}  // namespace abreast::io
