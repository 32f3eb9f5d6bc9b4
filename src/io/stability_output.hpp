// The files of `abreast stability CASE.yaml -o OUT.nc --csv OUT.csv` (docs/design/INTERFACES.md
// "abreast stability"; docs/stability.md "Output files"): a table of plain columns that the study
// fills (study::stability_table) and that this layer writes, atomically (core/atomic_file).
//
// NetCDF (NetCDF-4, global attribute title = "abreast stability"):
//   dims ship, heel, criterion, and time (h, the transfer's steps; absent without a transfer);
//   ship(ship), criterion(criterion), criterion_unit(criterion), criterion_limit_type(criterion)
//   ("minimum": passes when value ≥ required; "maximum": when value ≤ required) are strings;
//   heel(heel) rad and heel_deg(heel) deg are the GZ curve's heel angles;
//   per ship: displacement (kg), draft (m, at the origin), equilibrium_heel, equilibrium_trim
//   (rad; heel positive starboard down, trim bow down), KG (m), GM, GM_fluid (m, solid and
//   free-surface corrected), gz(ship, heel) (m), criterion_value, criterion_required,
//   criterion_margin (ship, criterion; units in criterion_unit; margin positive when it passes)
//   and criterion_pass (ship, criterion; 1 pass, 0 fail, -1 not evaluated for that ship);
//   along the transfer the same prefixed transfer_ with (time, ship[, heel | criterion]) first.
//   Global attributes first_failure_time (h, NaN when every criterion passes all along),
//   first_failure ("SHIP: criterion"), case_file, rho, g, abreast_version.
// CSV: one header line, then one row per (time, ship) — per ship without a transfer, time
// empty — with the scalar quantities and every criterion's margin (10 significant digits):
//   time_h,ship,displacement_kg,draft_m,heel_deg,trim_deg,KG_m,GM_m,GM_fluid_m,
//   <criterion> margin (<unit>)...,all_pass
// A criterion not evaluated for a ship is an empty cell; all_pass is 1 or 0.
// In a simulation file (RUN.nc of `abreast simulate`, when the scenario's bodies have `loading:`
// with a stability case that has a transfer; study/transfer_stability.hpp): the same transfer
// columns with the prefix stability_ and dims stability_time (h), stability_ship,
// stability_heel, stability_criterion — stability_time(stability_time), stability_ship,
// stability_heel (rad), stability_heel_deg, stability_criterion, stability_criterion_unit,
// stability_criterion_limit_type; stability_displacement, stability_draft,
// stability_equilibrium_heel, stability_equilibrium_trim, stability_KG, stability_GM,
// stability_GM_fluid (stability_time, stability_ship), stability_gz (stability_time,
// stability_ship, stability_heel), stability_criterion_value, _required, _margin, _pass
// (stability_time, stability_ship, stability_criterion); and per body with `loading:` (dim
// stability_body: the bodies' names) stability_body_ship (string), stability_run_start_h and
// stability_run_end_h (h: the part of the transfer the run covers, time_h … time_h +
// duration/3600, not clipped at the schedule's end) and stability_follow_transfer (1 when the
// body's masses follow it, 0 when they stay at time_h); global attributes stability_case_file,
// stability_first_failure_time (h, NaN: none), stability_first_failure.
// Errors: an output path that cannot be written is an InputError naming it (exit 2), and no
// partial file is left (the temporary file is removed).
// Depends on: io/netcdf_file, core (atomic_file, InputError).
#pragma once

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace abreast::io {

/// One loading condition per ship (an evaluation at one instant).
struct StabilityBlock {
  std::vector<double> displacement, draft, heel, trim, kg, gm, gm_fluid;  ///< (ship): kg, m, rad, rad, m, m, m
  std::vector<double> gz;                                  ///< (ship, heel), m
  std::vector<double> criterion_value, criterion_required;  ///< (ship, criterion), criterion_unit
  std::vector<int> criterion_pass;                          ///< (ship, criterion): 1, 0, −1 not evaluated
};

struct StabilityTable {
  std::string case_file;
  double rho = 1025.0, g = 9.81;
  std::vector<std::string> ships;
  std::vector<double> heels;                    ///< rad
  std::vector<std::string> criteria, criterion_units;
  std::vector<bool> criterion_maximum;          ///< true: the value must not exceed the required one
  StabilityBlock ships_block;                   ///< the case's loading conditions
  std::vector<double> time;                     ///< h (empty: no transfer)
  std::vector<StabilityBlock> transfer;         ///< per time
  double first_failure_time = std::numeric_limits<double>::quiet_NaN();  ///< h
  std::string first_failure;

  /// margin = value − required (minimum) or required − value (maximum); NaN when not evaluated.
  double margin(const StabilityBlock& b, std::size_t ship, std::size_t criterion) const;
};

/// The stability along the transfer of a simulation run (its table has a transfer) and which
/// part of the transfer each body with `loading:` covers.
struct RunStability {
  StabilityTable table;
  std::vector<std::string> bodies, body_ships;  ///< (body)
  std::vector<double> run_start_h, run_end_h;   ///< (body), h along the transfer
  std::vector<int> follow_transfer;             ///< (body): 1 or 0
  bool empty() const { return table.time.empty(); }
};

class NetcdfFile;
/// Defines and writes the stability_ variables above into an open file; nothing when `s` is empty.
void write_run_stability(NetcdfFile& f, const RunStability& s);

/// @throws InputError naming the path when it cannot be written (nothing is left there).
void write_stability_netcdf(const std::filesystem::path& path, const StabilityTable& t);
std::string stability_csv(const StabilityTable& t);
void write_stability_csv(const std::filesystem::path& path, const StabilityTable& t);

/// Whether `path` is a stability file of this layout (title "abreast stability"); false when it
/// cannot be opened as NetCDF.
bool is_stability_file(const std::filesystem::path& path);

}  // namespace abreast::io
