// The answers of a time-domain run (issue 14; docs/post_processing.md): from the in-memory
// record (io::SimulationRecord) and its scenario, over the analysed window t ≥ start_time
// (default: the wave ramp's end, waves.ramp; 0 without waves), the record at t = 0 (the
// initial state, before any step, where joints have no multipliers yet) always left out,
//  - statistics (post/statistics.hpp: mean, std, min, max, Rayleigh MPM, up-crossing rate, and
//    the standard errors of the mean and std estimated from the record) of
//    every joint's force and moment (x, y, z and magnitude; joint_force / joint_torque: the
//    load body1 exerts on body2, global), every spring, hawser and fender force
//    (element_force), every line's fairlead and anchor tension, and every floating body's
//    motion (6 DOF);
//  - fatigue (post/fatigue.hpp: rainflow + Miner with the scenario's T-N curves,
//    io/scenario_fatigue.hpp) of every line's fairlead tension and of each hawser given an
//    mbl and a fatigue curve: damage over the window and per hour;
//  - rated loads (io/scenario_rated.hpp): each line's fairlead and anchor tension, each hawser
//    with an mbl and each fender against the load allowed; the design load is the larger of the
//    window's maximum and its Rayleigh MPM (the MPM alone under-estimates a stiffening fender's
//    or a hawser's peaks, whose distribution is not Gaussian).
// Generic hook: answer_series() lists the series as (quantity, item, component, unit,
// values); a caller may append more (arm envelope, ...) before run_answers(series, ...).
// Depends on: io (record, scenario, answers), post.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "io/run_answers_output.hpp"
#include "io/scenario_yaml.hpp"
#include "io/simulation_output.hpp"

namespace abreast::study {

/// One time series of a run: values at the record's times.
struct AnswerSeries {
  std::string quantity, item, component, unit;
  std::vector<double> values;
};

/// The series the answers cover (see above), in order: joints (force then torque, x, y, z,
/// magnitude), force elements, lines (fairlead then anchor tension), body motions.
std::vector<AnswerSeries> answer_series(const io::Scenario& sc, const io::SimulationRecord& r);

/// Statistics of `series` and fatigue of the `fatigue` specs (matched to series by quantity
/// and item, component ""), over t ≥ start_time of `time`.
io::RunAnswers run_answers(const std::vector<double>& time, const std::vector<AnswerSeries>& series,
                           const std::vector<io::FatigueSpec>& fatigue, double start_time);

/// The rated-load rows of `specs` from the statistics rows (matched by quantity and item,
/// component ""); a spec without its series gives no row.
std::vector<io::RatedRow> rated_loads(const std::vector<io::RatedSpec>& specs, const std::vector<io::AnswerRow>& statistics);

/// The start of the analysed window: the wave ramp (0 without waves).
double answers_start_time(const io::Scenario& sc);

/// All of it for a run: run_answers(r.time, answer_series(sc, r), sc.fatigue, answers_start_time(sc)),
/// then rated_loads(sc.rated, ...).
io::RunAnswers run_answers(const io::Scenario& sc, const io::SimulationRecord& r);

/// A short text table (one line per row: joint magnitudes, elements, lines, with mean ± se and
/// std ± se; then fatigue and the rated loads).
std::string answers_table(const io::RunAnswers& a);

}  // namespace abreast::study
