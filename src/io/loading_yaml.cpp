// See loading_yaml.hpp.
#include "io/loading_yaml.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "core/error.hpp"
#include "timedomain/cargo_transfer.hpp"

namespace abreast::io {

LoadedCondition read_loading(const YamlReader& y, const YAML::Node& node, const std::string& ctx,
                             std::optional<double> rho_water, const std::vector<std::string>& extra_keys) {
  y.expect_map(node, ctx);
  std::vector<std::string> keys = {"file", "ship", "time_h"};
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  y.check_keys(node, ctx, keys);
  LoadedCondition out;
  LoadingSource& l = out.source;
  l.where = y.where(node);
  const YAML::Node fn = y.required(node, "file", ctx);
  std::filesystem::path path = y.to_string(fn, YamlReader::key_in("file", ctx));
  if (path.is_relative()) path = std::filesystem::path(y.file()).parent_path() / path;
  l.file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(y.where(fn), "key 'file' in " + ctx + ": no file '" + l.file + "'",
                     "an `abreast stability` case (path relative to this file)");
  const StabilityCase sc = read_stability_case(l.file);
  const double rho = rho_water ? *rho_water : sc.rho;
  const YAML::Node sn = y.required(node, "ship", ctx);
  l.ship = y.to_string(sn, YamlReader::key_in("ship", ctx));
  int index = -1;
  std::string names;
  for (std::size_t i = 0; i < sc.ships.size(); ++i) {
    if (sc.ships[i].name == l.ship) index = static_cast<int>(i);
    names += (i ? ", " : "") + sc.ships[i].name;
  }
  if (index < 0)
    throw InputError(y.where(sn), "key 'ship' in " + ctx + ": no ship '" + l.ship + "' in " + l.file, "one of: " + names);
  out.ship = sc.ships[static_cast<std::size_t>(index)];
  out.ship_index = index;
  out.transfer = sc.transfer;
  out.condition = out.ship.condition;
  if (const YAML::Node tn = y.optional(node, "time_h"); tn.IsDefined()) {
    const double t = y.to_double(tn, YamlReader::key_in("time_h", ctx));
    if (!sc.transfer)
      throw InputError(y.where(tn), "key 'time_h' in " + ctx + ": " + l.file + " has no transfer",
                       "a stability case with a transfer schedule, or no time_h");
    const auto& s = sc.transfer->schedule;
    if (!(t >= 0 && t <= s.duration))
      throw InputError(y.where(tn), fmt::format("key 'time_h' in {} is {} h, outside the transfer of {}", ctx, t, l.file),
                       fmt::format("0 ≤ time_h ≤ {} h (duration_h)", s.duration));
    l.time_h = t;
    try {
      if (index == sc.transfer->from)
        stability::move_cargo(out.ship.condition, s.donor_tanks, s.rate * t, false, s.max_fill, out.condition);
      if (index == sc.transfer->to)
        stability::move_cargo(out.ship.condition, s.receiver_tanks, s.rate * t, true, s.max_fill, out.condition);
    } catch (const std::invalid_argument& e) {
      throw InputError(y.where(tn), std::string(e.what()) + " (" + ctx + ")", "a time the transfer's tanks can serve");
    }
  }
  try {
    out.floating = stability::equilibrium(*out.ship.hull, out.condition, rho);
    out.properties = stability::mass_properties(out.condition, out.floating.attitude);
  } catch (const std::invalid_argument& e) {
    throw InputError(l.where, std::string(e.what()) + " (" + ctx + ": ship '" + l.ship + "' of " + l.file + ")",
                     "a loading condition that floats, with the lightship's radii_of_gyration");
  }
  l.attitude = out.floating.attitude;
  l.free_surface_transverse = out.properties.free_surface_transverse;
  l.free_surface_longitudinal = out.properties.free_surface_longitudinal;
  return out;
}

std::shared_ptr<const mbd::MassSchedule> follow_transfer(const YamlReader& y, const YAML::Node& node, const std::string& ctx,
                                                         const LoadedCondition& c, int model_body, bool floating) {
  const YAML::Node f = y.optional(node, "follow_transfer");
  if (!f.IsDefined() || !y.to_bool(f, YamlReader::key_in("follow_transfer", ctx))) return nullptr;
  const LoadingSource& l = c.source;
  if (!floating)
    throw InputError(y.where(f), "key 'follow_transfer' in " + ctx + " on a body without hydrodynamic_body",
                     "follow_transfer on a floating body (its mass block changes with the cargo)");
  if (!c.transfer)
    throw InputError(y.where(f), "key 'follow_transfer' in " + ctx + ": " + l.file + " has no transfer",
                     "a stability case with a transfer schedule, or no follow_transfer");
  const bool donor = c.ship_index == c.transfer->from, receiver = c.ship_index == c.transfer->to;
  if (!donor && !receiver)
    throw InputError(y.where(f), "key 'follow_transfer' in " + ctx + ": ship '" + l.ship + "' is not in the transfer of " + l.file,
                     "the transfer's donor (from) or receiver (to)");
  timedomain::TransferShip ship;
  ship.start = c.ship.condition;
  ship.receiver = receiver;
  ship.attitude = c.floating.attitude;
  ship.reference_center = c.properties.center_of_gravity;
  ship.reference_free_surface_x = c.properties.free_surface_transverse;
  ship.reference_free_surface_y = c.properties.free_surface_longitudinal;
  try {
    const auto& sch = c.transfer->schedule;
    const std::string name = fmt::format("ship '{}' of {} ({} of the transfer, {:g} m3/h for {:g} h), from time_h = {:g} h, "
                                         "held at the end after {:g} s",
                                         l.ship, l.file, receiver ? "receiver" : "donor", sch.rate, sch.duration,
                                         l.time_h.value_or(0.0), 3600.0 * (sch.duration - l.time_h.value_or(0.0)));
    return std::make_shared<const timedomain::CargoTransferSchedule>(name, model_body, std::move(ship),
                                                                     c.transfer->schedule, l.time_h.value_or(0.0));
  } catch (const std::invalid_argument& e) {
    throw InputError(y.where(f), std::string(e.what()) + " (" + ctx + ")", "a transfer the ship's tanks can serve to its end");
  }
}

Eigen::Matrix3d body_axes_inertia(const LoadedCondition& c) {
  const stability::Mat3 R = stability::rotation(c.floating.attitude);
  return R * c.properties.inertia * R.transpose();
}

}  // namespace abreast::io
