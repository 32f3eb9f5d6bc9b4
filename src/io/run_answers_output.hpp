// The answers of a run (study/run_answers.hpp computes them) as the simulation file holds
// them (docs/design/INTERFACES.md "Answers of a run") and as the run summary's `answers`
// JSON object. A generic table: one row per (quantity, item, component) with the seven
// statistics mean, std, min, max, mpm, mean_standard_error, std_standard_error (dim
// `statistic`; the standard errors are the sampling error estimated from the record,
// post/statistics.hpp), and one row per fatigue item.
//   dims statistic (7), answer, fatigue_item
//   statistic (statistic: names), answer (answer: "QUANTITY:ITEM:COMPONENT"), answer_quantity,
//   answer_item, answer_component, answer_unit (answer: strings), answer_statistics
//   (answer, statistic), answer_up_crossings (answer, int), answer_up_crossing_rate (answer, Hz);
//   fatigue_item (fatigue_item: "QUANTITY:ITEM"), fatigue_quantity, fatigue_name,
//   fatigue_tn_curve (strings), fatigue_mbl (N), fatigue_M, fatigue_K (at the mean load),
//   fatigue_mean_ratio, fatigue_cycles, fatigue_damage, fatigue_damage_per_hour (1/h);
//   global attributes answers_start_time, answers_end_time (s: the analysed window);
//   rated_item (rated_item: "QUANTITY:ITEM"), rated_quantity, rated_name, rated_kind,
//   rated_basis (strings), rated_load, rated_allowed, rated_max, rated_mpm, rated_design (N),
//   rated_utilisation, rated_safety_factor (1), rated_pass (int: 1 pass, 0 fail).
// Depends on: io/netcdf_file, io/json_writer.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace abreast::io {

class NetcdfFile;

/// The names of the `statistic` dimension, in order.
/// mean_standard_error, std_standard_error: the sampling error of the mean and std estimated
/// from the record (post::sampling_error), added after the first five.
inline constexpr std::array<const char*, 7> kStatisticNames = {"mean", "std", "min", "max", "mpm", "mean_standard_error",
                                                               "std_standard_error"};

struct AnswerRow {
  std::string quantity;   ///< the record's variable: joint_force, joint_torque, element_force, fairlead_tension, motion, ...
  std::string item;       ///< the joint, force element, line or body
  std::string component;  ///< x, y, z, magnitude, a DOF name, or "" for a scalar series
  std::string unit;
  std::array<double, 7> values{};  ///< mean, std, min, max, mpm, mean_standard_error, std_standard_error
  long up_crossings = 0;
  double up_crossing_rate = 0.0;   ///< Hz
  std::string name() const { return quantity + ":" + item + ":" + component; }
};

struct FatigueRow {
  std::string quantity, item, tn_curve;
  double mbl = 0.0, M = 0.0, K = 0.0, mean_ratio = 0.0, cycles = 0.0, damage = 0.0, damage_per_hour = 0.0;
  std::string name() const { return quantity + ":" + item; }
};

/// A line, hawser or fender against its rated load (io/scenario_rated.hpp): the design load is
/// the larger of the analysed window's maximum and its most probable maximum.
struct RatedRow {
  std::string quantity, item, kind, basis;
  double rated = 0.0, allowed = 0.0;  ///< N: MBL or rated reaction; the load allowed
  double max = 0.0, mpm = 0.0, design = 0.0;  ///< N
  double utilisation = 0.0;    ///< design / allowed
  double safety_factor = 0.0;  ///< rated / design
  bool pass = false;           ///< utilisation <= 1
  std::string name() const { return quantity + ":" + item; }
};

struct RunAnswers {
  double start_time = 0.0, end_time = 0.0;  ///< s, the analysed window (after the wave ramp)
  std::vector<AnswerRow> statistics;
  std::vector<FatigueRow> fatigue;
  std::vector<RatedRow> rated;
  bool empty() const { return statistics.empty() && fatigue.empty() && rated.empty(); }
};

/// Defines and writes the answers' dimensions and variables into an open file (nothing when empty).
void write_run_answers(NetcdfFile& nc, const RunAnswers& a);

/// {"start_time", "end_time", "statistics": [{"name", "quantity", "item", "component", "unit",
/// "mean", "std", "min", "max", "mpm", "mean_standard_error", "std_standard_error",
/// "up_crossing_rate"}], "fatigue": [{"name", "quantity", "item", "tn_curve", "mbl", "M", "K",
/// "mean_ratio", "cycles", "damage", "damage_per_hour"}], "rated": [{"name", "quantity", "item",
/// "kind", "basis", "rated", "allowed", "max", "mpm", "design", "utilisation", "safety_factor",
/// "pass"}]}
std::string run_answers_json(const RunAnswers& a);

}  // namespace abreast::io
