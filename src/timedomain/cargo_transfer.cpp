// See cargo_transfer.hpp.
#include "timedomain/cargo_transfer.hpp"

#include <algorithm>
#include <stdexcept>

namespace abreast::timedomain {

CargoTransferSchedule::CargoTransferSchedule(std::string name, int model_body, TransferShip ship,
                                             stability::TransferSchedule schedule, double start_h)
    : mbd::MassSchedule(std::move(name), {model_body}), ship_(std::move(ship)), schedule_(std::move(schedule)),
      start_h_(start_h) {
  if (!(start_h_ >= 0 && start_h_ <= schedule_.duration))
    throw std::invalid_argument("cargo transfer: start time outside the schedule");
  at_transfer_time(schedule_.duration);  // the schedule serves its whole duration (throws if not)
}

double CargoTransferSchedule::transfer_time(double t) const {
  return std::min(start_h_ + t / 3600.0, schedule_.duration);
}

mbd::BodyMassProperties CargoTransferSchedule::at_transfer_time(double tau) const {
  stability::LoadingCondition lc;
  const std::vector<int>& tanks = ship_.receiver ? schedule_.receiver_tanks : schedule_.donor_tanks;
  stability::move_cargo(ship_.start, tanks, schedule_.rate * tau, ship_.receiver, schedule_.max_fill, lc);
  const stability::MassProperties p = stability::mass_properties(lc, ship_.attitude);
  const stability::Mat3 R = stability::rotation(ship_.attitude);
  mbd::BodyMassProperties out;
  out.mass = p.mass;
  out.center = R * (p.center_of_gravity - ship_.reference_center);
  out.inertia = R * p.inertia * R.transpose();
  out.free_surface_x = p.free_surface_transverse - ship_.reference_free_surface_x;
  out.free_surface_y = p.free_surface_longitudinal - ship_.reference_free_surface_y;
  return out;
}

void CargoTransferSchedule::evaluate(double t, std::span<mbd::BodyMassProperties> out) const {
  out[0] = at_transfer_time(transfer_time(t));
}

}  // namespace abreast::timedomain
