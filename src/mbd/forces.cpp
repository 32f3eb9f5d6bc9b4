// See forces.hpp. The arithmetic of add_forces is, operation for operation, that of the
// Simulator's former switch over ForceType (bit-identical histories).
#include "mbd/forces.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "mbd/constraints.hpp"

namespace abreast::mbd {

namespace {
bool unit(const Vec3& v) { return std::abs(v.norm() - 1.0) < 1e-9; }
}  // namespace

// ---------------------------------------------------------------- two-point elements
TwoPointForce::TwoPointForce(std::string name, Anchor a1, Anchor a2, double damping, double rest_length)
    : Force(std::move(name), {a1.body, a2.body}), a1_(a1), a2_(a2), damping_(damping), rest_length_(rest_length) {}

void TwoPointForce::validate(int n_bodies) const {
  Force::validate(n_bodies);
  if (!a1_.point.allFinite() || !a2_.point.allFinite())
    throw std::invalid_argument(fmt::format("force '{}': points must be finite", name()));
  if (!(damping_ >= 0.0) || !std::isfinite(damping_))
    throw std::invalid_argument(fmt::format("force '{}': damping must be finite and non-negative", name()));
  if (!std::isnan(rest_length_) && !(rest_length_ >= 0.0 && std::isfinite(rest_length_)))
    throw std::invalid_argument(fmt::format("force '{}': rest_length must be a finite length ≥ 0", name()));
}

void TwoPointForce::setup(const ForceState& s0, double /*h*/) {
  p1_B1_ = s0.in_body_axes(a1_);
  p2_B2_ = s0.in_body_axes(a2_);
  if (std::isnan(rest_length_)) rest_length_ = (s0.global(a2_) - s0.global(a1_)).norm();
}

bool TwoPointForce::geometry(const ForceState& s, Geometry& g) const {
  const Pose& P1 = s.pose(a1_.body);
  const Pose& P2 = s.pose(a2_.body);
  g.x1 = P1.c + P1.R * p1_B1_;
  g.x2 = P2.c + P2.R * p2_B2_;
  const Vec3 d = g.x2 - g.x1;
  g.l = d.norm();
  if (g.l < 1e-12) return false;
  g.u = d / g.l;
  g.ldot = g.u.dot(s.point_velocity(a2_.body, g.x2 - P2.c) - s.point_velocity(a1_.body, g.x1 - P1.c));
  g.e = g.l - rest_length_;
  return true;
}

// ---------------------------------------------------------------- spring
SpringForce::SpringForce(std::string name, Anchor a1, Anchor a2, double stiffness, double damping, double rest_length,
                         bool compliant)
    : TwoPointForce(std::move(name), a1, a2, damping, rest_length), stiffness_(stiffness), compliant_(compliant) {}

void SpringForce::validate(int n_bodies) const {
  TwoPointForce::validate(n_bodies);
  if (!(stiffness_ >= 0.0) || !std::isfinite(stiffness_))
    throw std::invalid_argument(fmt::format("force '{}': stiffness must be finite and non-negative", name()));
  if (compliant_ && !(stiffness_ > 0.0))
    throw std::invalid_argument(fmt::format("force '{}': a compliant spring needs stiffness > 0", name()));
}

void SpringForce::add_forces(const ForceState& s, GeneralizedForce& f) {
  if (compliant_) return;  // a SPOOK row carries it
  Geometry g;
  if (!geometry(s, g)) return;
  const double T = tension(g);
  magnitude_ = T;
  f.add_force_at(a2_.body, -T * g.u, g.x2);
  f.add_force_at(a1_.body, T * g.u, g.x1);
}

double SpringForce::potential_energy(const ForceState& s) const {
  const Pose& P1 = s.pose(a1_.body);
  const Pose& P2 = s.pose(a2_.body);
  const double e = ((P2.c + P2.R * p2_B2_) - (P1.c + P1.R * p1_B1_)).norm() - rest_length_;
  return 0.5 * stiffness_ * e * e;
}

double SpringForce::conservative_power(const ForceState& s) const {
  Geometry g;
  return geometry(s, g) ? -stiffness_ * g.e * g.ldot : 0.0;
}

double SpringForce::non_conservative_power(const ForceState& s) const {
  Geometry g;
  if (!geometry(s, g)) return 0.0;
  const double T = compliant_ ? magnitude_ : tension(g);
  return -(T - stiffness_ * g.e) * g.ldot;
}

CompliantRow SpringForce::row(int /*i*/) const {
  return {a1_.body, a2_.body, stiffness_, damping_ / stiffness_};
}

void SpringForce::evaluate_row(int /*i*/, const ForceState& s, RowKinematics& row) const {
  distance_row(s.pose(a1_.body), p1_B1_, s.pose(a2_.body), p2_B2_, rest_length_, row);
}

// ---------------------------------------------------------------- hawser
HawserForce::HawserForce(std::string name, Anchor a1, Anchor a2, Curve curve, double damping, double rest_length,
                         double pretension)
    : TwoPointForce(std::move(name), a1, a2, damping, rest_length), curve_(std::move(curve)), pretension_(pretension) {}

void HawserForce::validate(int n_bodies) const {
  TwoPointForce::validate(n_bodies);
  if (curve_.empty()) throw std::invalid_argument(fmt::format("force '{}': needs a curve", name()));
  if (!std::isnan(pretension_)) {
    if (!(pretension_ > 0.0 && std::isfinite(pretension_)))
      throw std::invalid_argument(fmt::format("force '{}': pretension must be a finite tension > 0 N", name()));
    if (!std::isnan(rest_length_))
      throw std::invalid_argument(fmt::format("force '{}': pretension and rest_length both given", name()));
  }
}

void HawserForce::setup(const ForceState& s0, double h) {
  TwoPointForce::setup(s0, h);  // the rest length: the length at t = 0 unless given
  if (!std::isnan(pretension_)) {
    double e0 = 0.0;
    try {
      e0 = curve_.inverse(pretension_);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("force '{}': pretension {} N: {}", name(), pretension_, e.what()));
    }
    rest_length_ -= e0;
    if (!(rest_length_ > 0.0))
      throw std::invalid_argument(fmt::format("force '{}': pretension {} N needs an elongation of {} m, longer than the "
                                              "hawser's length at t = 0",
                                              name(), pretension_, e0));
  }
}

double HawserForce::tension(const Geometry& g) const {
  return g.e > 0.0 ? std::max(0.0, curve_.value(g.e) + damping_ * g.ldot) : 0.0;  // tension only
}

void HawserForce::add_forces(const ForceState& s, GeneralizedForce& f) {
  Geometry g;
  if (!geometry(s, g)) return;
  const double T = tension(g);
  magnitude_ = T;
  f.add_force_at(a2_.body, -T * g.u, g.x2);
  f.add_force_at(a1_.body, T * g.u, g.x1);
}

void HawserForce::save_state(std::vector<double>& out) const {
  out.push_back(magnitude_);
  out.push_back(rest_length_);
}

void HawserForce::load_state(std::span<const double>& in) {
  magnitude_ = take_state(in);
  rest_length_ = take_state(in);
}

void HawserForce::retarget_rest_length() {
  if (std::isnan(pretension_)) return;
  const double e_target = curve_.inverse(pretension_);
  const double e_now = magnitude_ > 0.0 ? curve_.inverse(magnitude_) : 0.0;
  rest_length_ += e_now - e_target;
  if (!(rest_length_ > 0.0))
    throw std::invalid_argument(fmt::format("force '{}': its pretension {} N at rest needs a rest length ≤ 0", name(), pretension_));
}

double HawserForce::potential_energy(const ForceState& s) const {
  const Pose& P1 = s.pose(a1_.body);
  const Pose& P2 = s.pose(a2_.body);
  const double e = ((P2.c + P2.R * p2_B2_) - (P1.c + P1.R * p1_B1_)).norm() - rest_length_;
  return e > 0.0 ? curve_.integral(e) : 0.0;
}

double HawserForce::conservative_power(const ForceState& s) const {
  Geometry g;
  return geometry(s, g) && g.e > 0.0 ? -curve_.value(g.e) * g.ldot : 0.0;
}

double HawserForce::non_conservative_power(const ForceState& s) const {
  Geometry g;
  if (!geometry(s, g) || !(g.e > 0.0)) return 0.0;
  return -(tension(g) - curve_.value(g.e)) * g.ldot;
}

// ---------------------------------------------------------------- fender
FenderForce::FenderForce(std::string name, Anchor a1, Anchor a2, Curve curve, double damping, const Vec3& normal,
                         double preload)
    : Force(std::move(name), {a1.body, a2.body}), a1_(a1), a2_(a2), curve_(std::move(curve)), damping_(damping),
      normal_(normal), preload_(preload) {}

void FenderForce::validate(int n_bodies) const {
  Force::validate(n_bodies);
  if (!a1_.point.allFinite() || !a2_.point.allFinite())
    throw std::invalid_argument(fmt::format("force '{}': points must be finite", name()));
  if (curve_.empty()) throw std::invalid_argument(fmt::format("force '{}': needs a curve", name()));
  if (!unit(normal_)) throw std::invalid_argument(fmt::format("force '{}': normal must be a unit vector", name()));
  if (!(damping_ >= 0.0) || !std::isfinite(damping_))
    throw std::invalid_argument(fmt::format("force '{}': damping must be finite and non-negative", name()));
  if (!std::isnan(preload_) && !(preload_ > 0.0 && std::isfinite(preload_)))
    throw std::invalid_argument(fmt::format("force '{}': preload must be a finite reaction > 0 N", name()));
}

void FenderForce::setup(const ForceState& s0, double /*h*/) {
  p1_B1_ = s0.in_body_axes(a1_);
  p2_B2_ = s0.in_body_axes(a2_);
  n_B1_ = a1_.body_axes ? normal_ : Vec3(s0.pose(a1_.body).R.transpose() * normal_);
  if (!std::isnan(preload_)) {
    double d0 = 0.0;
    try {
      d0 = curve_.inverse(preload_);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("force '{}': preload {} N: {}", name(), preload_, e.what()));
    }
    const Pose& P1 = s0.pose(a1_.body);
    const Pose& P2 = s0.pose(a2_.body);
    const Vec3 n = P1.R * n_B1_;
    const Vec3 x1 = P1.c + P1.R * p1_B1_, x2 = P2.c + P2.R * p2_B2_;
    p1_B1_ += n_B1_ * (d0 + n.dot(x2 - x1));  // the plane through x1 moved along n: δ(t = 0) = d0
  }
}

void FenderForce::geometry(const ForceState& s, Geometry& g) const {
  const Pose& P1 = s.pose(a1_.body);
  const Pose& P2 = s.pose(a2_.body);
  const Vec3 x1 = P1.c + P1.R * p1_B1_;
  g.x2 = P2.c + P2.R * p2_B2_;
  g.n = P1.R * n_B1_;
  g.delta = -g.n.dot(g.x2 - x1);
  g.ddot = g.delta > 0.0 ? -g.n.dot(s.point_velocity(a2_.body, g.x2 - P2.c) - s.point_velocity(a1_.body, g.x2 - P1.c))
                         : 0.0;
}

double FenderForce::reaction(const Geometry& g) const {
  return g.delta > 0.0 ? std::max(0.0, curve_.value(g.delta) + damping_ * g.ddot) : 0.0;  // compression only
}

void FenderForce::add_forces(const ForceState& s, GeneralizedForce& f) {
  Geometry g;
  geometry(s, g);
  const double R = reaction(g);
  magnitude_ = R;
  f.add_force_at(a2_.body, R * g.n, g.x2);
  f.add_force_at(a1_.body, -R * g.n, g.x2);
}

double FenderForce::potential_energy(const ForceState& s) const {
  Geometry g;
  geometry(s, g);
  return g.delta > 0.0 ? curve_.integral(g.delta) : 0.0;
}

double FenderForce::conservative_power(const ForceState& s) const {
  Geometry g;
  geometry(s, g);
  return g.delta > 0.0 ? -curve_.value(g.delta) * g.ddot : 0.0;
}

double FenderForce::non_conservative_power(const ForceState& s) const {
  Geometry g;
  geometry(s, g);
  return g.delta > 0.0 ? -(reaction(g) - curve_.value(g.delta)) * g.ddot : 0.0;
}

// ---------------------------------------------------------------- applied loads
AppliedForce::AppliedForce(std::string name, Anchor a, std::vector<double> times, std::vector<Vec3> forces,
                           std::vector<Vec3> moments)
    : Force(std::move(name), {a.body}), a_(a), constant_(times.empty()), times_(std::move(times)),
      forces_(std::move(forces)), moments_(std::move(moments)) {}

void AppliedForce::validate(int n_bodies) const {
  Force::validate(n_bodies);
  if (!a_.point.allFinite()) throw std::invalid_argument(fmt::format("force '{}': points must be finite", name()));
  const std::size_t n = constant_ ? 1 : times_.size();
  if (n == 0 || forces_.size() != n || (!moments_.empty() && moments_.size() != n))
    throw std::invalid_argument(
        fmt::format("force '{}': times, forces (and moments) must have one entry each per time", name()));
  for (std::size_t i = 1; i < times_.size(); ++i)
    if (!(times_[i] > times_[i - 1]))
      throw std::invalid_argument(fmt::format("force '{}': times must increase", name()));
}

void AppliedForce::setup(const ForceState& s0, double /*h*/) { p_B_ = s0.in_body_axes(a_); }

void AppliedForce::load(double time, Vec3& F, Vec3& M) const {
  if (constant_) {
    F = forces_[0];
    M = moments_.empty() ? Vec3::Zero() : moments_[0];
    return;
  }
  const auto& t = times_;
  const auto it = std::upper_bound(t.begin(), t.end(), time);
  if (it == t.begin() || it == t.end()) {
    const std::size_t i = it == t.begin() ? 0 : t.size() - 1;
    F = forces_[i];
    M = moments_.empty() ? Vec3::Zero() : moments_[i];
  } else {
    const std::size_t i = static_cast<std::size_t>(it - t.begin());
    const double s = (time - t[i - 1]) / (t[i] - t[i - 1]);
    F = (1.0 - s) * forces_[i - 1] + s * forces_[i];
    M = moments_.empty() ? Vec3::Zero() : Vec3((1.0 - s) * moments_[i - 1] + s * moments_[i]);
  }
}

void AppliedForce::add_forces(const ForceState& s, GeneralizedForce& f) {
  Vec3 F, M;
  load(s.time(), F, M);
  magnitude_ = F.norm();
  f.add_force_at(a_.body, F, s.point(a_.body, p_B_));
  f.add_moment(a_.body, M);
}

double AppliedForce::non_conservative_power(const ForceState& s) const {
  if (a_.body < 0) return 0.0;
  Vec3 F, M;
  load(s.time(), F, M);
  const Vec3 r = s.pose(a_.body).R * p_B_;
  return F.dot(s.point_velocity(a_.body, r)) + M.dot(s.angular_velocity(a_.body));
}

// ---------------------------------------------------------------- descriptions
std::unique_ptr<Force> make_force(const ForceElement& fe) {
  const Anchor a1{fe.body1, fe.point1, fe.point1_body}, a2{fe.body2, fe.point2, fe.point2_body};
  switch (fe.type) {
    case ForceType::spring:
      return std::make_unique<SpringForce>(fe.name, a1, a2, fe.stiffness, fe.damping, fe.rest_length, fe.compliant);
    case ForceType::hawser:
      return std::make_unique<HawserForce>(fe.name, a1, a2, fe.curve, fe.damping, fe.rest_length, fe.pretension);
    case ForceType::fender:
      return std::make_unique<FenderForce>(fe.name, a1, a2, fe.curve, fe.damping, fe.normal, fe.preload);
    case ForceType::constant:
      return std::make_unique<AppliedForce>(fe.name, a1, std::vector<double>{}, std::vector<Vec3>{fe.force},
                                            std::vector<Vec3>{fe.moment});
    case ForceType::tabulated:
      return std::make_unique<AppliedForce>(fe.name, a1, fe.times, fe.forces, fe.moments);
  }
  throw std::invalid_argument(fmt::format("force '{}': unknown type", fe.name));
}

}  // namespace abreast::mbd
