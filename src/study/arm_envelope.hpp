// The loading arms' part of a simulation study (docs/loading_arms.md): their names and
// envelope limits in the record, their angles (slew, inboard, outboard; mbd::arm_angles) at
// every record, and after the run the time each angle spent beyond its alarm and its
// disconnection band (mbd::time_beyond: the records joined linearly), the first
// disconnection per arm, and the summary's numbers and one-line `arm_envelope`. Computed from
// the whole record at the end, so a resumed run reports the same as an unbroken one.
// Depends on: io (scenario, record), mbd (loading_arm), study (summary).
#pragma once

#include "io/scenario_yaml.hpp"
#include "io/simulation_output.hpp"
#include "mbd/simulator.hpp"
#include "study/summary.hpp"

namespace abreast::study {

/// Names and limits (rad) of the arms into the record, before the first record.
void set_up_arms(const io::ArmsScenario& arms, io::SimulationRecord& r);
/// Appends every arm's angles at the simulator's state (after SimulationRecord::append).
void record_arm_angles(const io::ArmsScenario& arms, const mbd::Simulator& sim, io::SimulationRecord& r);
/// Time beyond the bands, first disconnection (record and summary), after the last record.
void arm_envelope(const io::ArmsScenario& arms, io::SimulationRecord& r, SimulationSummary& m);

}  // namespace abreast::study
