// See linear_force.hpp.
#include "mbd/linear_force.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace abreast::mbd {

Vec3 rotation_vector(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Vec3 rotation_vector_rate(const Vec3& phi, const Vec3& omega) {
  const double t = phi.norm();
  const Vec3 pw = phi.cross(omega);
  // J_l⁻¹ = I − ½[φ]× + (1/θ² − (1 + cos θ)/(2 θ sin θ)) [φ]×²; the coefficient → 1/12 as θ → 0.
  const double b = t < 1e-4 ? 1.0 / 12.0 + t * t / 720.0 : 1.0 / (t * t) - (1.0 + std::cos(t)) / (2.0 * t * std::sin(t));
  return omega - 0.5 * pw + b * phi.cross(pw);
}

LinearForce::LinearForce(std::string name, std::vector<int> bodies, Eigen::MatrixXd stiffness, Eigen::MatrixXd damping)
    : Force(std::move(name), std::move(bodies)), K_(std::move(stiffness)), D_(std::move(damping)) {
  const auto n = static_cast<Eigen::Index>(6 * this->bodies().size());
  if (D_.size() == 0) D_ = Eigen::MatrixXd::Zero(n, n);
  if (K_.rows() == n && K_.cols() == n) Ks_ = 0.5 * (K_ + K_.transpose());
}

void LinearForce::validate(int n_bodies) const {
  validate_distinct_moving_bodies(n_bodies);
  const auto n = static_cast<Eigen::Index>(6 * bodies().size());
  if (K_.rows() != n || K_.cols() != n || D_.rows() != n || D_.cols() != n)
    throw std::invalid_argument(fmt::format("force '{}': stiffness and damping must be {}×{}", name(), n, n));
  if (!K_.allFinite() || !D_.allFinite())
    throw std::invalid_argument(fmt::format("force '{}': stiffness and damping must be finite", name()));
}

void LinearForce::setup(const ForceState& s0, double /*h*/) {
  const auto& b = bodies();
  c0_.resize(b.size());
  R0_.resize(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) {
    c0_[i] = s0.pose(b[i]).c;
    R0_[i] = s0.pose(b[i]).R;
  }
  const auto n = static_cast<Eigen::Index>(6 * b.size());
  dx_.setZero(n);
  v_.setZero(n);
  F_.setZero(n);
}

void LinearForce::displacement(const ForceState& s, Eigen::VectorXd& dx) const {
  const auto& b = bodies();
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Pose& P = s.pose(b[i]);
    const auto k = static_cast<Eigen::Index>(6 * i);
    dx.segment<3>(k) = P.c - c0_[i];
    dx.segment<3>(k + 3) = rotation_vector(P.R * R0_[i].transpose());
  }
}

void LinearForce::add_forces(const ForceState& s, GeneralizedForce& f) {
  LinearForce::body_forces(s, F_);  // not the virtual one (see non_conservative_power)
  magnitude_ = F_.norm();
  f.add(bodies(), F_);
}

bool LinearForce::body_forces(const ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const {
  displacement(s, dx_);
  s.generalized_velocities(bodies(), v_);
  out.noalias() = -K_ * dx_;
  out.noalias() -= D_ * v_;
  return true;
}

double LinearForce::potential_energy(const ForceState& s) const {
  displacement(s, dx_);
  F_.noalias() = Ks_ * dx_;
  return 0.5 * dx_.dot(F_);
}

double LinearForce::conservative_power(const ForceState& s) const {
  displacement(s, dx_);
  s.generalized_velocities(bodies(), v_);
  for (std::size_t i = 0; i < bodies().size(); ++i) {
    const auto k = static_cast<Eigen::Index>(6 * i);
    v_.segment<3>(k + 3) = rotation_vector_rate(dx_.segment<3>(k + 3), v_.segment<3>(k + 3));
  }
  F_.noalias() = Ks_ * dx_;
  return -F_.dot(v_);
}

// Its own conservative part (not the virtual one: a derived element that adds loads, the
// hydrostatic element's buoyancy, books their power itself).
double LinearForce::non_conservative_power(const ForceState& s) const {
  LinearForce::body_forces(s, F_);  // not the virtual one (see non_conservative_power)
  s.generalized_velocities(bodies(), v_);
  const double total = F_.dot(v_);
  return total - LinearForce::conservative_power(s);
}

}  // namespace abreast::mbd
