// The static equilibrium of a moored, connected system before a time-domain run (added for
// the reference job, issue 14; `simulation.equilibrium` in the scenario).
//
// Method: dynamic relaxation. A second simulator runs the scenario's own model — every joint,
// hawser, fender, mooring line, the hydrostatic restoring and the radiation memory — in calm
// water (the wave excitation and slow-drift elements left out) with an added linear damping
// D = diag(m, m, m, I_xx, I_yy, I_zz)/τ on every moving body (mass-proportional: a mode of
// frequency ω gets the damping ratio 1/(2ωτ); τ = 10 s damps the ships' heave and roll
// (ω ≈ 0.5 rad/s) at ζ ≈ 0.1 and their slow moored surge and sway (ω ≈ 0.04) about
// critically), until every body's speed |v| + r_g |ω| (r_g the largest radius of gyration)
// has stayed below `tolerance` for `hold_time` seconds, or `max_time` has passed. Why not
// Newton on the static residual: the residual includes the ANCF lines with seabed contact
// and the one-sided fenders and hawsers, whose Jacobian the engine does not form; the
// relaxation uses exactly the forces the run will see, so its rest state is the run's
// static state (to the residual it reports).
// Then the run's simulator takes the relaxed bodies' poses at rest (velocities and angular
// momenta zero), the relaxed lines' state (node positions, multipliers: Force::save_state; and
// the last force of the hawsers, fenders and springs, so that the record at t = 0 shows them)
// and the constraint rows' state; every other element keeps its state at t = 0 (the radiation
// memory at rest, the hydrostatic reference pose of the database), the time stays 0.
// Pretension: a hawser with `pretension` carries it at rest: after the first settle its rest
// length is moved so that its settled length gives the set tension and the system settles
// again, until every such hawser is within `pretension_tolerance` (0.1 %) of its set value or
// `pretension_iterations` (10) re-settles are spent; the rest lengths reach the run (the
// hawsers' state). Measured on the reference job: see docs/offloading.md.
// Residual: from that rest state one step of the relaxation model gives each body's
// acceleration a = Δv/h (the damping does not act at v = 0): its largest |a| (m/s², and r_g|α|)
// is the static residual the summary reports.
// Reuse (relax() / apply_rest_state()): the rest state depends on the scenario but not on its
// waves (the wave-driven elements are left out of the relaxation), so runs that differ only in
// their `waves` section (a sweep over seeds or headings, study/scenario_runs.hpp) can relax once
// and start each run from the same RestState: apply_rest_state() does exactly what the
// relaxation's own end does, so the run is bit for bit the one that relaxed itself.
// Measured on the reference job's coarse case (tests/offloading/test_offloading_statics.cpp):
// 4010 steps of 0.05 s to rest, residual 1.2e-5 m/s², line tensions +0.02 % of the elastic
// catenary, the carrier's sway forces balanced to 190 N of 153 kN (docs/offloading.md).
// Depends on: io (the scenario), mbd (simulator), mooring (line type name).
#pragma once

#include <string>

#include "io/scenario_yaml.hpp"
#include "mbd/simulator.hpp"

namespace abreast::study {

struct EquilibriumReport {
  long steps = 0;              ///< relaxation steps taken
  double time = 0.0;           ///< s of relaxation
  double speed = 0.0;          ///< m/s: the largest body speed at the end
  double acceleration = 0.0;   ///< m/s²: the static residual (largest |a| + r_g|α| of the check step)
  bool converged = false;
  int pretension_iterations = 0;  ///< re-settles with the hawsers' rest lengths moved to their pretension
  double pretension_error = 0.0;  ///< max |T/T_set − 1| over the hawsers with a pretension, at rest
  bool pretension_converged = true;
};

/// The relaxed calm system at rest (velocities and angular momenta zero) and its report.
struct RestState {
  mbd::SimulationData data;  ///< the relaxation model's data at rest (its elements: the calm model's)
  EquilibriumReport report;
};

/// Relaxes scenario `s` (which must have `equilibrium`). @throws std::invalid_argument from the engine.
RestState relax(const io::Scenario& s);

/// Moves `sim` (a simulator at t = 0, no step taken) to `rest`: the relaxed poses, rows, and
/// the state of its lines, hawsers, fenders and springs (by name and type); its other elements
/// keep their state, the time stays 0. @throws std::invalid_argument when `rest` is not of
/// sim's model (the body or row counts differ, or one of those elements has no namesake).
void apply_rest_state(const RestState& rest, mbd::Simulator& sim);

/// relax(s), then apply_rest_state to `sim`; the report.
EquilibriumReport relax_to_equilibrium(const io::Scenario& s, mbd::Simulator& sim);

}  // namespace abreast::study
