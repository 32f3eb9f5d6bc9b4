// The `loading:` key of a frequency-domain body and of a simulation body (docs/stability.md
// "One source of truth"): `{file: stability_case.yaml, ship: NAME, time_h: T}` names a ship of
// an `abreast stability` case (path relative to the file that has the key) and, optionally, a
// time along that case's transfer (0 ≤ T ≤ duration_h: the donor's and receiver's tanks moved
// by rate × T). Reads the case, floats the condition in water of density rho and converts it
// with stability::mass_properties at the equilibrium — the physics is there; here the files,
// the keys and the messages (file:line: key ..., exit 2).
// `follow_transfer: true` (abreast simulate): the body's mass, centre of gravity, inertia and
// free-surface moments follow the transfer from time_h on (timedomain/cargo_transfer.hpp).
// Depends on: io/stability_case, io/yaml_util, stability, timedomain (cargo_transfer).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/stability_case.hpp"
#include "io/yaml_util.hpp"
#include "mbd/mass_schedule.hpp"
#include "stability/loading.hpp"

namespace abreast::io {

/// What a body took from a loading condition (kept with the body for its results).
struct LoadingSource {
  std::string file;                 ///< the stability case, resolved against the case's folder
  std::string ship;
  std::optional<double> time_h;     ///< h along the stability case's transfer
  stability::Attitude attitude;     ///< the condition's equilibrium in this case's water
  double free_surface_transverse = 0.0, free_surface_longitudinal = 0.0;  ///< Σ ρ_t i_t, Σ ρ_t i_l, kg·m
  bool mesh_from_hull = false;      ///< the mesh is the stability hull clipped at the equilibrium
  std::string description;          ///< for the results' attributes
  std::string warning;              ///< the own mesh's draft differs from the condition's (> 1 %)
  std::string where;                ///< "case.yaml:LINE" of the key
};

struct LoadedCondition {
  LoadingSource source;                    ///< file, ship, time, attitude, free-surface moments
  StabilityShip ship;                      ///< its hull and the condition at t = 0
  stability::LoadingCondition condition;   ///< at time_h
  stability::Floating floating;            ///< the equilibrium
  stability::MassProperties properties;    ///< ship axes
  int ship_index = 0;                      ///< in the stability case
  std::optional<StabilityTransferCase> transfer;  ///< the case's transfer, when it has one
};

/// Reads `node` (the `loading` map; `ctx` e.g. "bodies[0].loading"; `extra_keys` allowed
/// beside file, ship, time_h) and floats the condition in water of density `rho` (empty: the
/// stability case's). Throws InputError: no file, no such ship, time_h without a transfer or
/// outside it, a condition that does not float or has no lightship radii.
LoadedCondition read_loading(const YamlReader& y, const YAML::Node& node, const std::string& ctx,
                             std::optional<double> rho, const std::vector<std::string>& extra_keys = {});

/// `follow_transfer: true|false` of a simulation body's `loading` map (read with
/// extra_keys {"follow_transfer"}): the body's mass properties follow the case's transfer from
/// time_h (timedomain/cargo_transfer.hpp); nullptr when the key is absent or false. Throws
/// InputError (file:line of the key): the case has no transfer, the ship is neither its donor
/// nor its receiver, the body is not a floating body (`floating` false), the schedule cannot
/// be served to its end.
std::shared_ptr<const mbd::MassSchedule> follow_transfer(const YamlReader& y, const YAML::Node& node, const std::string& ctx,
                                                         const LoadedCondition& c, int model_body, bool floating);

/// The inertia tensor about G in the axes of the floating body (earth-aligned at the
/// equilibrium: R I Rᵀ with R = Ry(θ) Rx(φ)), kg·m².
Eigen::Matrix3d body_axes_inertia(const LoadedCondition& c);

}  // namespace abreast::io
