// The stability along the transfer of a simulation run (issue 14, "the stability table along
// the transfer"): when the scenario's bodies have `loading:` naming a stability case with a
// transfer (io/scenario_yaml.hpp BodyLoading), the stability study of that case
// (study/stability_study.hpp run_stability: every ship's equilibrium, GM solid and
// free-surface corrected, GZ with free trim and the IMO criteria at every step of the
// transfer, in the stability case's water, exactly as `abreast stability CASE.yaml`) and,
// per body with `loading:` of that case, the part of the transfer the run covers: from its
// time_h to time_h + duration/3600 h (the simulated time t maps to transfer time time_h +
// t/3600, docs/stability.md "Following the transfer"; not clipped at the schedule's end, where
// a followed condition is held). The run's file holds it (io/stability_output.hpp "In a
// simulation file"). One case per run: bodies naming another case than the first body's with
// a transfer are left out, with a warning. Cost on the reference job (2 ships, 7 steps of
// 0.5 h, 31 heels, the stability hulls of 120 x 40 panels): about 5 s of CPU, nearly all of it
// clipping the hulls (stability::ClosedHull::immersed); the simulation study runs it on a
// second thread beside the time stepping (single-threaded), so the run's wall time does not
// grow on 2 cores (measured in docs/offloading.md). The table is kept per process for each
// stability case file (path and content digest): the runs of a sweep or of several seeds
// compute it once.
// Depends on: io (scenario, stability case and table), study/stability_study.
#pragma once

#include <string>
#include <vector>

#include "io/scenario_yaml.hpp"
#include "io/stability_output.hpp"

namespace abreast::study {

/// Whether a body of `sc` has `loading:` with a transfer (then transfer_stability is not empty).
bool has_transfer_stability(const io::Scenario& sc);

/// Empty (no transfer times) when no body has `loading:` with a transfer. `duration_s`: the
/// simulated time of the run (s). Warnings are appended to `warnings`.
/// @throws InputError (the stability case's file) when a condition does not float.
io::RunStability transfer_stability(const io::Scenario& sc, double duration_s, std::vector<std::string>& warnings);

/// The same in two parts, so that the stability study can run beside the time stepping
/// (study/simulation_study.cpp runs the first on a thread of its own): the table and the
/// bodies (run_end_h = run_start_h), then the run's coverage for its simulated time.
io::RunStability transfer_stability_table(const io::Scenario& sc, std::vector<std::string>& warnings);
void set_run_coverage(io::RunStability& s, double duration_s);

}  // namespace abreast::study
