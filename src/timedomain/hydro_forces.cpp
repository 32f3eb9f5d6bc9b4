// See hydro_forces.hpp.
#include "timedomain/hydro_forces.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "timedomain/floating.hpp"

namespace abreast::timedomain {
namespace {

// Bodies of a hydrodynamic element: at least one, moving, distinct, within the model.
void validate_moving_bodies(const mbd::Force& e, int n_bodies) {
  e.Force::validate(n_bodies);
  const auto& b = e.bodies();
  if (b.empty()) throw std::invalid_argument(fmt::format("force '{}': needs at least one body", e.name()));
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b[i] < 0) throw std::invalid_argument(fmt::format("force '{}': the ground has no DOFs", e.name()));
    for (std::size_t k = 0; k < i; ++k)
      if (b[k] == b[i]) throw std::invalid_argument(fmt::format("force '{}': a body is listed twice", e.name()));
  }
}

// ẋ of the element's bodies: [COG velocity; angular velocity] per body (global).
void gather_velocity(const mbd::ForceState& s, const std::vector<int>& bodies, Eigen::Ref<Eigen::VectorXd> v) {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(6 * i);
    v.segment<3>(k) = s.velocity(bodies[i]);
    v.segment<3>(k + 3) = s.angular_velocity(bodies[i]);
  }
}

// v(t_k) ≈ (3 v_k − v_{k−1})/2 (file header of hydro_forces.hpp).
mbd::Vec6 velocity_at_step_time(const mbd::Vec6& v, const mbd::Vec6& previous) { return 1.5 * v - 0.5 * previous; }

mbd::Vec6 body_velocity(const mbd::ForceState& s, int b) {
  mbd::Vec6 v;
  v << s.velocity(b), s.angular_velocity(b);
  return v;
}

void scatter(const std::vector<int>& bodies, const Eigen::VectorXd& F, mbd::GeneralizedForce& f) {
  for (std::size_t i = 0; i < bodies.size(); ++i) f.add(bodies[i], F.segment<6>(static_cast<Eigen::Index>(6 * i)));
}

}  // namespace

// ---- radiation memory ----------------------------------------------------------------------

RadiationForce::RadiationForce(std::string name, std::vector<int> bodies, std::unique_ptr<RadiationMemory> memory)
    : Force(std::move(name), std::move(bodies)), memory_(std::move(memory)) {
  if (!memory_) throw std::invalid_argument(fmt::format("force '{}': no radiation memory", this->name()));
}

RadiationForce::RadiationForce(const RadiationForce& o)
    : Force(o), memory_(o.memory_->clone()), committed_(o.committed_), previous_(o.previous_), pending_(o.pending_),
      v_(o.v_), mu_(o.mu_) {}

void RadiationForce::validate(int n_bodies) const {
  validate_moving_bodies(*this, n_bodies);
  if (memory_->n_dofs() != static_cast<int>(6 * bodies().size()))
    throw std::invalid_argument(fmt::format("force '{}': the memory has {} DOFs for {} bodies (expected 6 per body)",
                                            name(), memory_->n_dofs(), bodies().size()));
}

void RadiationForce::setup(const mbd::ForceState& s0, double h) {
  if (std::abs(h - memory_->time_step()) > 1e-12 * h)
    throw std::invalid_argument(fmt::format("force '{}': the memory was built for dt = {} s, the run steps {} s", name(),
                                            memory_->time_step(), h));
  const auto n = static_cast<Eigen::Index>(6 * bodies().size());
  committed_.setZero(n);
  previous_.setZero(n);
  v_.setZero(n);
  mu_.setZero(n);
  pending_ = false;
  gather(s0, previous_);
}

void RadiationForce::gather(const mbd::ForceState& s, Eigen::VectorXd& v) const { gather_velocity(s, bodies(), v); }

void RadiationForce::add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) {
  gather(s, v_);
  committed_ = 1.5 * v_ - 0.5 * previous_;  // ẋ(t_k), second order
  previous_ = v_;
  pending_ = true;
  memory_->force(committed_, mu_);
  mu_ = -mu_;
  scatter(bodies(), mu_, f);
  magnitude_ = mu_.norm();
}

void RadiationForce::advance(const mbd::ForceState& /*s*/, double /*h*/) {
  if (pending_) memory_->push(committed_);
  pending_ = false;
}

// At a recorded state (after advance) the velocity's step-time value uses the v_{k−1} kept.
double RadiationForce::non_conservative_power(const mbd::ForceState& s) const {
  gather(s, v_);
  const Eigen::VectorXd& v = v_;
  memory_->force(1.5 * v - 0.5 * previous_, mu_);
  return -mu_.dot(v_);
}

bool RadiationForce::body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const {
  gather(s, v_);
  memory_->force(1.5 * v_ - 0.5 * previous_, out);
  out = -out;
  return true;
}

// ---- antisymmetric added mass ---------------------------------------------------------------

AntisymmetricAddedMassForce::AntisymmetricAddedMassForce(std::string name, std::vector<int> bodies,
                                                         Eigen::MatrixXd antisymmetric)
    : Force(std::move(name), std::move(bodies)), Aa_(std::move(antisymmetric)) {}

void AntisymmetricAddedMassForce::validate(int n_bodies) const {
  validate_moving_bodies(*this, n_bodies);
  const auto n = static_cast<Eigen::Index>(6 * bodies().size());
  if (Aa_.rows() != n || Aa_.cols() != n || !Aa_.allFinite())
    throw std::invalid_argument(fmt::format("force '{}': the antisymmetric added mass must be a finite {}×{} matrix", name(), n, n));
}

void AntisymmetricAddedMassForce::setup(const mbd::ForceState& s0, double h) {
  h_ = h;
  const auto n = Aa_.rows();
  previous_.setZero(n);
  current_.setZero(n);
  v_.setZero(n);
  F_.setZero(n);
  gather_velocity(s0, bodies(), previous_);
  previous2_ = previous_;
}

void AntisymmetricAddedMassForce::add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) {
  gather_velocity(s, bodies(), current_);
  F_.noalias() = Aa_ * (2 * current_ - 3 * previous_ + previous2_);
  F_ *= -1.0 / h_;
  scatter(bodies(), F_, f);
  magnitude_ = F_.norm();
}

void AntisymmetricAddedMassForce::advance(const mbd::ForceState& /*s*/, double /*h*/) {
  previous2_ = previous_;
  previous_ = current_;
}

bool AntisymmetricAddedMassForce::body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const {
  gather_velocity(s, bodies(), v_);
  out.noalias() = Aa_ * (2 * v_ - 3 * previous_ + previous2_);
  out *= -1.0 / h_;
  return true;
}

double AntisymmetricAddedMassForce::non_conservative_power(const mbd::ForceState& s) const {
  gather_velocity(s, bodies(), v_);
  F_.noalias() = Aa_ * (2 * v_ - 3 * previous_ + previous2_);
  return -v_.dot(F_) / h_;
}

// ---- first-order wave excitation -------------------------------------------------------------

WaveExcitationForce::WaveExcitationForce(std::string name, std::vector<int> bodies, std::vector<double> omega,
                                         Eigen::MatrixXcd H, double ramp)
    : Force(std::move(name), std::move(bodies)), omega_(std::move(omega)), Hre_(H.real().transpose()),
      Him_(H.imag().transpose()), ramp_(ramp) {
  c_.setZero(static_cast<Eigen::Index>(omega_.size()));
  s_.setZero(static_cast<Eigen::Index>(omega_.size()));
  F_.setZero(Hre_.rows());
}

void WaveExcitationForce::validate(int n_bodies) const {
  validate_moving_bodies(*this, n_bodies);
  if (Hre_.rows() != static_cast<Eigen::Index>(6 * bodies().size()) || Hre_.cols() != static_cast<Eigen::Index>(omega_.size()))
    throw std::invalid_argument(fmt::format("force '{}': {} × {} excitation for {} bodies and {} components", name(),
                                            Hre_.cols(), Hre_.rows(), bodies().size(), omega_.size()));
  if (!Hre_.allFinite() || !Him_.allFinite() || !(ramp_ >= 0) || !std::isfinite(ramp_))
    throw std::invalid_argument(fmt::format("force '{}': excitation and ramp must be finite (ramp ≥ 0)", name()));
}

void WaveExcitationForce::force(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  // Re{H e^{−iωt}} = Hre cos ωt + Him sin ωt.
  for (std::size_t i = 0; i < omega_.size(); ++i) {
    const double a = omega_[i] * t;
    c_[static_cast<Eigen::Index>(i)] = std::cos(a);
    s_[static_cast<Eigen::Index>(i)] = std::sin(a);
  }
  out.noalias() = Hre_ * c_;
  out.noalias() += Him_ * s_;
  out *= ramp_factor(t, ramp_);
}

void WaveExcitationForce::add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) {
  force(s.time(), F_);
  scatter(bodies(), F_, f);
  magnitude_ = F_.norm();
}

double WaveExcitationForce::non_conservative_power(const mbd::ForceState& s) const {
  force(s.time(), F_);
  double p = 0.0;
  for (std::size_t i = 0; i < bodies().size(); ++i) {
    const auto k = static_cast<Eigen::Index>(6 * i);
    p += F_.segment<3>(k).dot(s.velocity(bodies()[i])) + F_.segment<3>(k + 3).dot(s.angular_velocity(bodies()[i]));
  }
  return p;
}

bool WaveExcitationForce::body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const {
  force(s.time(), out);
  return true;
}

// ---- hydrostatics ----------------------------------------------------------------------------

HydrostaticForce::HydrostaticForce(std::string name, std::vector<int> bodies, Eigen::MatrixXd stiffness,
                                   std::vector<mbd::Vec3> buoyancy)
    : LinearForce(std::move(name), bodies, stiffness, Eigen::MatrixXd::Zero(stiffness.rows(), stiffness.cols())),
      C_(std::move(stiffness)), buoyancy_(std::move(buoyancy)) {
  if (buoyancy_.size() != this->bodies().size())
    throw std::invalid_argument(fmt::format("force '{}': {} buoyancy forces for {} bodies", this->name(), buoyancy_.size(),
                                            this->bodies().size()));
}

void HydrostaticForce::setup(const mbd::ForceState& s0, double h) {
  LinearForce::setup(s0, h);
  c0_.resize(bodies().size());
  for (std::size_t i = 0; i < bodies().size(); ++i) c0_[i] = s0.pose(bodies()[i]).c;
  dx_.setZero(C_.rows());
}

void HydrostaticForce::add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) {
  LinearForce::add_forces(s, f);
  for (std::size_t i = 0; i < bodies().size(); ++i) f.add_force_at(bodies()[i], buoyancy_[i], s.pose(bodies()[i]).c);
  displacement(s, dx_);
  magnitude_ = (C_ * dx_).norm();
}

double HydrostaticForce::potential_energy(const mbd::ForceState& s) const {
  double v = LinearForce::potential_energy(s);
  for (std::size_t i = 0; i < bodies().size(); ++i) v -= buoyancy_[i].dot(s.pose(bodies()[i]).c - c0_[i]);
  return v;
}

double HydrostaticForce::conservative_power(const mbd::ForceState& s) const {
  double p = LinearForce::conservative_power(s);
  for (std::size_t i = 0; i < bodies().size(); ++i) p += buoyancy_[i].dot(s.velocity(bodies()[i]));
  return p;
}

// LinearForce's is its own total power minus conservative_power(), which here includes the
// buoyancy's (conservative, in the potential above): added back, so that only the linear
// element's non-conservative part remains (none, as C has no damping).
double HydrostaticForce::non_conservative_power(const mbd::ForceState& s) const {
  double p = LinearForce::non_conservative_power(s);
  for (std::size_t i = 0; i < bodies().size(); ++i) p += buoyancy_[i].dot(s.velocity(bodies()[i]));
  return p;
}

bool HydrostaticForce::body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const {
  displacement(s, dx_);
  out.noalias() = -C_ * dx_;
  for (std::size_t i = 0; i < bodies().size(); ++i) out.segment<3>(static_cast<Eigen::Index>(6 * i)) += buoyancy_[i];
  return true;
}

// ---- viscous damping -------------------------------------------------------------------------

ViscousDampingForce::ViscousDampingForce(std::string name, std::vector<int> bodies, std::vector<Mat6> linear,
                                         std::vector<Mat6> quadratic)
    : Force(std::move(name), std::move(bodies)), linear_(std::move(linear)), quadratic_(std::move(quadratic)) {}

void ViscousDampingForce::validate(int n_bodies) const {
  validate_moving_bodies(*this, n_bodies);
  if (linear_.size() != bodies().size() || quadratic_.size() != bodies().size())
    throw std::invalid_argument(fmt::format("force '{}': one linear and one quadratic 6×6 matrix per body", name()));
  for (std::size_t i = 0; i < linear_.size(); ++i)
    if (!linear_[i].allFinite() || !quadratic_[i].allFinite())
      throw std::invalid_argument(fmt::format("force '{}': damping matrices must be finite", name()));
}

void ViscousDampingForce::setup(const mbd::ForceState& s0, double /*h*/) {
  previous_.resize(bodies().size());
  current_.resize(bodies().size());
  for (std::size_t i = 0; i < bodies().size(); ++i) previous_[i] = current_[i] = body_velocity(s0, bodies()[i]);
}

mbd::Vec6 ViscousDampingForce::force_on(const mbd::ForceState& s, std::size_t i) const {
  const mbd::Vec6 v = velocity_at_step_time(body_velocity(s, bodies()[i]), previous_[i]);
  return -(linear_[i] * v) - quadratic_[i] * v.cwiseAbs().cwiseProduct(v);
}

void ViscousDampingForce::advance(const mbd::ForceState& /*s*/, double /*h*/) { previous_ = current_; }

void ViscousDampingForce::add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) {
  for (std::size_t i = 0; i < bodies().size(); ++i) current_[i] = body_velocity(s, bodies()[i]);
  double m2 = 0.0;
  for (std::size_t i = 0; i < bodies().size(); ++i) {
    const mbd::Vec6 F = force_on(s, i);
    f.add(bodies()[i], F);
    m2 += F.squaredNorm();
  }
  magnitude_ = std::sqrt(m2);
}

double ViscousDampingForce::non_conservative_power(const mbd::ForceState& s) const {
  double p = 0.0;
  for (std::size_t i = 0; i < bodies().size(); ++i) {
    mbd::Vec6 v;
    v << s.velocity(bodies()[i]), s.angular_velocity(bodies()[i]);
    p += force_on(s, i).dot(v);
  }
  return p;
}

bool ViscousDampingForce::body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const {
  for (std::size_t i = 0; i < bodies().size(); ++i) out.segment<6>(static_cast<Eigen::Index>(6 * i)) = force_on(s, i);
  return true;
}

// ---- second-order drift ----------------------------------------------------------------------

WaveDriftForce::WaveDriftForce(std::string name, std::vector<int> bodies,
                               std::vector<std::vector<hydro::WaveComponent>> components,
                               Eigen::MatrixXd drift, double ramp)
    : Force(std::move(name), std::move(bodies)), components_(std::move(components)), drift_(std::move(drift)),
      ramp_(ramp) {
  per_dof_.resize(static_cast<std::size_t>(drift_.cols()));
  for (Eigen::Index d = 0; d < drift_.cols(); ++d)
    per_dof_[static_cast<std::size_t>(d)].assign(drift_.col(d).data(), drift_.col(d).data() + drift_.rows());
  F_.setZero(drift_.cols());
}

void WaveDriftForce::validate(int n_bodies) const {
  validate_moving_bodies(*this, n_bodies);
  const std::size_t nc = components_.empty() ? 0 : components_.front().size();
  bool sizes = components_.size() == bodies().size() && drift_.cols() == static_cast<Eigen::Index>(6 * bodies().size()) &&
               drift_.rows() == static_cast<Eigen::Index>(nc);
  for (const auto& c : components_) sizes = sizes && c.size() == nc;
  if (!sizes)
    throw std::invalid_argument(fmt::format("force '{}': drift table {} × {} for {} components and {} bodies", name(),
                                            drift_.rows(), drift_.cols(), nc, bodies().size()));
  if (!drift_.allFinite()) throw std::invalid_argument(fmt::format("force '{}': drift values must be finite", name()));
}

void WaveDriftForce::force(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  const double r = ramp_factor(t, ramp_);
  for (Eigen::Index d = 0; d < out.size(); ++d)
    out[d] = r * r * hydro::newman_slow_drift(components_[static_cast<std::size_t>(d / 6)], per_dof_[static_cast<std::size_t>(d)], t);
}

void WaveDriftForce::add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) {
  force(s.time(), F_);
  scatter(bodies(), F_, f);
  magnitude_ = F_.norm();
}

double WaveDriftForce::non_conservative_power(const mbd::ForceState& s) const {
  force(s.time(), F_);
  double p = 0.0;
  for (std::size_t i = 0; i < bodies().size(); ++i) {
    const auto k = static_cast<Eigen::Index>(6 * i);
    p += F_.segment<3>(k).dot(s.velocity(bodies()[i])) + F_.segment<3>(k + 3).dot(s.angular_velocity(bodies()[i]));
  }
  return p;
}

bool WaveDriftForce::body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const {
  force(s.time(), out);
  return true;
}

}  // namespace abreast::timedomain
