// A cargo transfer between two ships (issue 13, "Transfer schedule"): liquid leaves the
// donor's tanks in the order given and fills the receiver's in theirs, at a constant rate, and
// both ships' loading conditions are re-floated (equilibrium: draft, heel, trim with the
// liquids shifted) and judged (GM with the free-surface correction, the IMO general criteria
// on a GZ curve) at every instant of the schedule.
//   volume moved by t:  q(t) = rate · t, mass ρ_c q; a tank empties down to 0 (donor) or fills
//   up to `max_fill` (receiver) before the next in the order takes over; ballast compensation
//   is left to the loading conditions (a ballast tank can be a receiver or donor list entry).
// Mass is conserved to round-off: what one ship's tanks lose the other's gain (test).
// Depends on: stability/loading.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "stability/loading.hpp"

namespace abreast::stability {

struct Ship {
  std::string name;
  const ClosedHull* hull = nullptr;  ///< not owned
  LoadingCondition condition;        ///< at t = 0
};

struct TransferSchedule {
  double rate = 0.0;                  ///< m³/h of cargo
  double density = 470.0;             ///< kg/m³ (LNG)
  std::vector<int> donor_tanks;       ///< indices into the donor's tanks, in the order they empty
  std::vector<int> receiver_tanks;    ///< indices into the receiver's tanks, in the order they fill
  double max_fill = 0.98;             ///< receiver tanks fill to this fraction
  double duration = 0.0;              ///< h
  double time_step = 0.25;            ///< h between evaluations
  bool criteria = true;               ///< evaluate the IMO criteria (a GZ curve to 60° each time)
};

struct ShipState {
  double mass = 0.0;                  ///< kg
  Floating floating;                  ///< draft, heel, trim
  Metacentric gm;
  std::vector<Criterion> criteria;    ///< empty when not evaluated
  bool criteria_pass = true;
};

struct TransferPoint {
  double time = 0.0;                  ///< h
  double transferred = 0.0;           ///< m³ moved so far
  ShipState donor, receiver;
};

struct TransferResult {
  std::vector<TransferPoint> points;
  double first_failure_time = std::numeric_limits<double>::quiet_NaN();  ///< h: first point where a criterion fails
  std::string first_failure;          ///< "SHIP: criterion"
};

/// Runs the schedule (`rho` the sea water density). Throws std::invalid_argument for a bad
/// schedule (rate ≤ 0, a tank index out of range, a tank of the wrong liquid density, more
/// cargo than the donor holds or the receiver takes).
TransferResult run_transfer(const Ship& donor, const Ship& receiver, const TransferSchedule& schedule, double rho);

/// Sets the fills of `tanks` (in order) so that `volume` m³ has left them (donor) or entered
/// them (receiver, up to max_fill), from the fills of `start`.
void move_cargo(const LoadingCondition& start, const std::vector<int>& tanks, double volume, bool fill_up, double max_fill,
                LoadingCondition& out);

}  // namespace abreast::stability
