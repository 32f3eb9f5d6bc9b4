// See force.hpp.
#include "mbd/force.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace abreast::mbd {

const Pose& ForceState::ground_pose() {
  static const Pose ground;
  return ground;
}

const Vec3& ForceState::zero() {
  static const Vec3 z = Vec3::Zero();
  return z;
}

void Force::validate(int n_bodies) const {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const int b = bodies_[i];
    if (b < kGround || b >= n_bodies)
      throw std::invalid_argument(fmt::format("force '{}': body index {} out of range", name_, b));
    for (std::size_t k = 0; k < i; ++k)
      if (bodies_[k] == b && bodies_.size() == 2)
        throw std::invalid_argument(fmt::format("force '{}': body1 and body2 are the same", name_));
  }
}

void Force::validate_distinct_moving_bodies(int n_bodies) const {
  Force::validate(n_bodies);
  const auto& b = bodies();
  if (b.empty()) throw std::invalid_argument(fmt::format("force '{}': needs at least one body", name()));
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b[i] < 0) throw std::invalid_argument(fmt::format("force '{}': the ground has no DOFs", name()));
    for (std::size_t k = 0; k < i; ++k)
      if (b[k] == b[i]) throw std::invalid_argument(fmt::format("force '{}': a body is listed twice", name()));
  }
}

void Force::take_state(std::span<const double>& in, double* p, std::size_t n) const {
  if (in.size() < n)
    throw std::invalid_argument(
        fmt::format("force '{}': the saved state ends early ({} values left, {} expected)", name_, in.size(), n));
  std::copy_n(in.begin(), n, p);
  in = in.subspan(n);
}

double Force::take_state(std::span<const double>& in) const {
  double x = 0.0;
  take_state(in, &x, 1);
  return x;
}

}  // namespace abreast::mbd
