// See transfer.hpp.
#include "stability/transfer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace abreast::stability {
namespace {

constexpr double kCriteriaStep = 1.0;  // deg: the GZ curve behind the criteria, 0-60°

ShipState judge(const Ship& s, const LoadingCondition& lc, double rho, bool criteria) {
  ShipState st;
  st.mass = lc.mass();
  st.floating = equilibrium(*s.hull, lc, rho);
  st.gm = metacentric_height(*s.hull, lc, rho);
  if (criteria) {
    std::vector<double> heels;
    for (int k = 0; k <= 60; ++k) heels.push_back(k * kCriteriaStep * M_PI / 180);
    const std::vector<double> gz = gz_curve(*s.hull, lc, rho, heels);
    st.criteria = imo_general_criteria(heels, gz, st.gm.gm_corrected);
    for (const auto& c : st.criteria) st.criteria_pass = st.criteria_pass && c.pass;
  }
  return st;
}

}  // namespace

void move_cargo(const LoadingCondition& start, const std::vector<int>& tanks, double volume, bool fill_up, double max_fill,
                LoadingCondition& out) {
  out = start;
  double left = volume;
  for (int i : tanks) {
    Tank& t = out.tanks[static_cast<std::size_t>(i)];
    const double cap = t.shape.volume();
    if (fill_up) {
      const double room = std::max(0.0, (max_fill - t.fill) * cap);
      const double add = std::min(room, left);
      t.fill += add / cap;
      left -= add;
    } else {
      const double have = t.fill * cap;
      const double take = std::min(have, left);
      t.fill = (have - take) / cap;
      left -= take;
    }
    if (left <= 0) break;
  }
  if (left > 1e-9 * std::max(1.0, volume))
    throw std::invalid_argument(fmt::format("transfer: {:.6g} m³ of {:.6g} m³ found no {} (the tanks listed {} it)", left,
                                            volume, fill_up ? "room" : "cargo", fill_up ? "cannot take" : "do not hold"));
}

TransferResult run_transfer(const Ship& donor, const Ship& receiver, const TransferSchedule& s, double rho) {
  if (!donor.hull || !receiver.hull) throw std::invalid_argument("transfer: a ship without a hull");
  if (!(s.rate > 0) || !(s.density > 0) || !(s.duration >= 0) || !(s.time_step > 0) || !(s.max_fill > 0 && s.max_fill <= 1))
    throw std::invalid_argument(fmt::format("transfer: rate {} m³/h, density {} kg/m³, duration {} h, step {} h, max fill {} "
                                            "(expected positive, max fill in (0, 1])",
                                            s.rate, s.density, s.duration, s.time_step, s.max_fill));
  const auto check = [&](const Ship& ship, const std::vector<int>& list) {
    for (int i : list) {
      if (i < 0 || i >= static_cast<int>(ship.condition.tanks.size()))
        throw std::invalid_argument(fmt::format("transfer: ship '{}' has no tank {} (it has {})", ship.name, i,
                                                ship.condition.tanks.size()));
      const Tank& t = ship.condition.tanks[static_cast<std::size_t>(i)];
      if (std::abs(t.density - s.density) > 1e-9 * s.density)
        throw std::invalid_argument(fmt::format("transfer: tank '{}' of '{}' holds {} kg/m³, the cargo is {} kg/m³", t.name,
                                                ship.name, t.density, s.density));
    }
  };
  check(donor, s.donor_tanks);
  check(receiver, s.receiver_tanks);
  TransferResult r;
  LoadingCondition d = donor.condition, q = receiver.condition;
  const long n = static_cast<long>(std::ceil(s.duration / s.time_step - 1e-9));
  for (long k = 0; k <= n; ++k) {
    const double t = std::min(s.duration, static_cast<double>(k) * s.time_step);
    const double moved = s.rate * t;
    move_cargo(donor.condition, s.donor_tanks, moved, false, s.max_fill, d);
    move_cargo(receiver.condition, s.receiver_tanks, moved, true, s.max_fill, q);
    TransferPoint p;
    p.time = t;
    p.transferred = moved;
    p.donor = judge(donor, d, rho, s.criteria);
    p.receiver = judge(receiver, q, rho, s.criteria);
    if (std::isnan(r.first_failure_time)) {
      for (const auto* st : {&p.donor, &p.receiver})
        for (const auto& c : st->criteria)
          if (!c.pass && std::isnan(r.first_failure_time)) {
            r.first_failure_time = t;
            r.first_failure = fmt::format("{}: {}", st == &p.donor ? donor.name : receiver.name, c.name);
          }
    }
    r.points.push_back(std::move(p));
  }
  return r;
}

}  // namespace abreast::stability
