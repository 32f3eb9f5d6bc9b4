// See hydro_forces.hpp.
#include "timedomain/hydro_forces.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "timedomain/floating.hpp"
#include "timedomain/lanes.hpp"

namespace abreast::timedomain {
namespace {

// The velocity at the step's time t_k from the engine's v_k (≈ v at t_k − h/2) and the last
// step's v_{k−1}: (3 v_k − v_{k−1})/2 (file header of hydro_forces.hpp).
template <class V, class P>
auto step_time_velocity(const V& v, const P& previous) {
  return 1.5 * v - 0.5 * previous;
}

// ---- the wave sums' kernels (lanes.hpp: AVX2 + FMA when the CPU has them) ----

// (c + is) ← (c + is)(rc + i rs), then, when δ ≠ 0, ← (c + is)(1 − ½δ²ω² + iδω): n phasors.
__attribute__((always_inline)) inline void rotate_phasors_body(int n, double* c, double* s, const double* rc,
                                                               const double* rs, const double* omega, double delta) {
  using lanes::v4d;
  const double d2 = 0.5 * delta * delta;
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    const v4d c0 = lanes::load(c + i), s0 = lanes::load(s + i), a = lanes::load(rc + i), b = lanes::load(rs + i);
    v4d c1 = c0 * a - s0 * b, s1 = s0 * a + c0 * b;
    if (delta != 0.0) {
      const v4d w = lanes::load(omega + i), e = 1.0 - d2 * (w * w), f = delta * w;
      const v4d c2 = c1 * e - s1 * f;
      s1 = s1 * e + c1 * f;
      c1 = c2;
    }
    lanes::store(c + i, c1);
    lanes::store(s + i, s1);
  }
  for (; i < n; ++i) {
    double c1 = c[i] * rc[i] - s[i] * rs[i], s1 = s[i] * rc[i] + c[i] * rs[i];
    if (delta != 0.0) {
      const double w = omega[i], e = 1.0 - d2 * (w * w), f = delta * w;
      const double c2 = c1 * e - s1 * f;
      s1 = s1 * e + c1 * f;
      c1 = c2;
    }
    c[i] = c1, s[i] = s1;
  }
}
ABREAST_LANES_DISPATCH(rotate_phasors, rotate_phasors_body,
                       (int n, double* c, double* s, const double* rc, const double* rs, const double* omega,
                        double delta),
                       (n, c, s, rc, rs, omega, delta))

// ox = Σ_i wx_i x_i, oy = Σ_i wy_i y_i over nc components, wx_i, wy_i the 4K weights of
// component i (K lanes of 4 rows, contiguous per component): 2K multiply-adds per
// component, two components at a time into separate sums (the latency of one chain).
template <int K>
__attribute__((always_inline)) inline void two_sums_k(int nc, const double* wx, const double* wy, const double* x,
                                                      const double* y, double* ox, double* oy) {
  using lanes::v4d;
  v4d ax[2][K], ay[2][K];
  for (int u = 0; u < 2; ++u)
    for (int k = 0; k < K; ++k) ax[u][k] = ay[u][k] = lanes::broadcast(0.0);
  int i = 0;
  for (; i + 2 <= nc; i += 2)
    for (int u = 0; u < 2; ++u) {
      const v4d bx = lanes::broadcast(x[i + u]), by = lanes::broadcast(y[i + u]);
      const double* px = wx + 4 * K * (i + u);
      const double* py = wy + 4 * K * (i + u);
      for (int k = 0; k < K; ++k) {
        ax[u][k] += lanes::load(px + 4 * k) * bx;
        ay[u][k] += lanes::load(py + 4 * k) * by;
      }
    }
  if (i < nc) {
    const v4d bx = lanes::broadcast(x[i]), by = lanes::broadcast(y[i]);
    for (int k = 0; k < K; ++k) {
      ax[0][k] += lanes::load(wx + 4 * K * i + 4 * k) * bx;
      ay[0][k] += lanes::load(wy + 4 * K * i + 4 * k) * by;
    }
  }
  for (int k = 0; k < K; ++k) {
    lanes::store(ox + 4 * k, ax[0][k] + ax[1][k]);
    lanes::store(oy + 4 * k, ay[0][k] + ay[1][k]);
  }
}
__attribute__((always_inline)) inline void two_sums_body(int K, int nc, const double* wx, const double* wy,
                                                         const double* x, const double* y, double* ox, double* oy) {
  switch (K) {
    case 1: two_sums_k<1>(nc, wx, wy, x, y, ox, oy); break;
    case 2: two_sums_k<2>(nc, wx, wy, x, y, ox, oy); break;
    default: two_sums_k<3>(nc, wx, wy, x, y, ox, oy); break;
  }
}
ABREAST_LANES_DISPATCH(two_sums, two_sums_body,
                       (int K, int nc, const double* wx, const double* wy, const double* x, const double* y,
                        double* ox, double* oy),
                       (K, nc, wx, wy, x, y, ox, oy))

// ζ = (ar + i ai)(c + i s) for n components: zr, zi.
__attribute__((always_inline)) inline void modulate_body(int n, const double* ar, const double* ai, const double* c,
                                                         const double* s, double* zr, double* zi) {
  using lanes::v4d;
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    const v4d a = lanes::load(ar + i), b = lanes::load(ai + i), x = lanes::load(c + i), y = lanes::load(s + i);
    lanes::store(zr + i, a * x - b * y);
    lanes::store(zi + i, a * y + b * x);
  }
  for (; i < n; ++i) zr[i] = ar[i] * c[i] - ai[i] * s[i], zi[i] = ar[i] * s[i] + ai[i] * c[i];
}
ABREAST_LANES_DISPATCH(modulate, modulate_body,
                       (int n, const double* ar, const double* ai, const double* c, const double* s, double* zr,
                        double* zi),
                       (n, ar, ai, c, s, zr, zi))

// The excitation's DOFs in chunks of ≤ 12 rows, K lanes of 4 each (the last chunk padded).
constexpr int kChunkRows = 12;
int chunk_rows(int n, int chunk) { return std::min(kChunkRows, n - kChunkRows * chunk); }
int chunk_lanes(int rows) { return (rows + 3) / 4; }
int chunks(int n) { return (n + kChunkRows - 1) / kChunkRows; }

}  // namespace

// ---- radiation memory ----------------------------------------------------------------------

RadiationForce::RadiationForce(std::string name, std::vector<int> bodies, std::unique_ptr<RadiationMemory> memory)
    : Force(std::move(name), std::move(bodies)), memory_(std::move(memory)) {
  if (!memory_) throw std::invalid_argument(fmt::format("force '{}': no radiation memory", this->name()));
}

RadiationForce::RadiationForce(const RadiationForce& o)
    : Force(o), memory_(o.memory_->clone()), committed_(o.committed_), previous_(o.previous_), pending_(o.pending_),
      v_(o.v_), vt_(o.vt_), mu_(o.mu_) {}

void RadiationForce::validate(int n_bodies) const {
  validate_distinct_moving_bodies(n_bodies);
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
  vt_.setZero(n);
  mu_.setZero(n);
  pending_ = false;
  s0.generalized_velocities(bodies(), previous_);
}

void RadiationForce::add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) {
  s.generalized_velocities(bodies(), v_);
  committed_ = step_time_velocity(v_, previous_);
  previous_ = v_;
  pending_ = true;
  memory_->force(committed_, mu_);
  mu_ = -mu_;
  f.add(bodies(), mu_);
  magnitude_ = mu_.norm();
}

void RadiationForce::advance(const mbd::ForceState& /*s*/, double /*h*/) {
  if (pending_) memory_->push(committed_);
  pending_ = false;
}

// At a recorded state (after advance) the velocity's step-time value uses the v_{k−1} kept.
bool RadiationForce::body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const {
  s.generalized_velocities(bodies(), v_);
  vt_ = step_time_velocity(v_, previous_);
  memory_->force(vt_, out);
  out = -out;
  return true;
}

double RadiationForce::non_conservative_power(const mbd::ForceState& s) const {
  body_forces(s, mu_);
  return mu_.dot(v_);
}

// ---- antisymmetric added mass ---------------------------------------------------------------

AntisymmetricAddedMassForce::AntisymmetricAddedMassForce(std::string name, std::vector<int> bodies,
                                                         Eigen::MatrixXd antisymmetric)
    : Force(std::move(name), std::move(bodies)), Aa_(std::move(antisymmetric)) {}

void AntisymmetricAddedMassForce::validate(int n_bodies) const {
  validate_distinct_moving_bodies(n_bodies);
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
  s0.generalized_velocities(bodies(), previous_);
  previous2_ = previous_;
}

void AntisymmetricAddedMassForce::add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) {
  s.generalized_velocities(bodies(), current_);
  F_.noalias() = Aa_ * (2 * current_ - 3 * previous_ + previous2_);
  F_ *= -1.0 / h_;
  f.add(bodies(), F_);
  magnitude_ = F_.norm();
}

void AntisymmetricAddedMassForce::advance(const mbd::ForceState& /*s*/, double /*h*/) {
  previous2_ = previous_;
  previous_ = current_;
}

bool AntisymmetricAddedMassForce::body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const {
  s.generalized_velocities(bodies(), v_);
  out.noalias() = Aa_ * (2 * v_ - 3 * previous_ + previous2_);
  out *= -1.0 / h_;
  return true;
}

double AntisymmetricAddedMassForce::non_conservative_power(const mbd::ForceState& s) const {
  s.generalized_velocities(bodies(), v_);
  F_.noalias() = Aa_ * (2 * v_ - 3 * previous_ + previous2_);
  return -v_.dot(F_) / h_;
}

// ---- phasors of the wave sums ------------------------------------------------------------------

PhasorCache::PhasorCache(const std::vector<double>& omega)
    : omega_(Eigen::Map<const Eigen::ArrayXd>(omega.data(), static_cast<Eigen::Index>(omega.size()))) {
  const auto n = omega_.size();
  c_.setZero(n);
  s_.setZero(n);
  rc_.setZero(n);
  rs_.setZero(n);
}

bool PhasorCache::update(double t) {
  if (valid_ && t == t_) return false;
  constexpr double kSameStep = 1e-6;  // relative: t − t' = h up to the rounding of the engine's clock
  const double d = t - t_;
  if (valid_ && h_ > 0 && rotations_ < kResync && std::abs(d - h_) <= kSameStep * h_) {
    // z ← z e^{iωh}, then e^{iωδ} to second order.
    rotate_phasors(static_cast<int>(omega_.size()), c_.data(), s_.data(), rc_.data(), rs_.data(), omega_.data(), d - h_);
    ++rotations_;
  } else {
    if (valid_ && !(h_ > 0) && d > 0) {  // the first step: its rotation, once
      h_ = d;
      for (Eigen::Index i = 0; i < omega_.size(); ++i) {
        rc_[i] = std::cos(omega_[i] * h_);
        rs_[i] = std::sin(omega_[i] * h_);
      }
    }
    for (Eigen::Index i = 0; i < omega_.size(); ++i) {
      const double a = omega_[i] * t;
      c_[i] = std::cos(a);
      s_[i] = std::sin(a);
    }
    rotations_ = 0;
  }
  t_ = t;
  valid_ = true;
  return true;
}

// ---- first-order wave excitation -------------------------------------------------------------

WaveExcitationForce::WaveExcitationForce(std::string name, std::vector<int> bodies, std::vector<double> omega,
                                         Eigen::MatrixXcd H, double ramp)
    : TimeLoad(std::move(name), std::move(bodies)), omega_(std::move(omega)), components_(static_cast<int>(H.rows())),
      ramp_(ramp), phasors_(omega_) {
  const int n = static_cast<int>(H.cols());
  F_.setZero(n);
  for (int k = 0; k < chunks(n); ++k) {
    const int rows = chunk_rows(n, k), width = 4 * chunk_lanes(rows);
    for (int i = 0; i < components_; ++i)
      for (int r = 0; r < width; ++r) {
        const std::complex<double> h = r < rows ? H(i, kChunkRows * k + r) : 0.0;
        wre_.push_back(h.real());
        wim_.push_back(h.imag());
      }
  }
}

void WaveExcitationForce::validate(int n_bodies) const {
  validate_distinct_moving_bodies(n_bodies);
  if (F_.size() != static_cast<Eigen::Index>(6 * bodies().size()) || components_ != static_cast<int>(omega_.size()))
    throw std::invalid_argument(fmt::format("force '{}': {} × {} excitation for {} bodies and {} components", name(),
                                            components_, F_.size(), bodies().size(), omega_.size()));
  const auto finite = [](const std::vector<double>& w) {
    return std::all_of(w.begin(), w.end(), [](double x) { return std::isfinite(x); });
  };
  if (!finite(wre_) || !finite(wim_) || !(ramp_ >= 0) || !std::isfinite(ramp_))
    throw std::invalid_argument(fmt::format("force '{}': excitation and ramp must be finite (ramp ≥ 0)", name()));
}

void WaveExcitationForce::evaluate(double t) const {
  if (!phasors_.update(t) && cached_) return;
  // Re{H e^{−iωt}} = Hre cos ωt + Him sin ωt, per chunk of DOFs (validate(): components_ = ω's).
  const int n = static_cast<int>(F_.size());
  const double r = ramp_factor(t, ramp_);
  std::size_t offset = 0;
  for (int k = 0; k < chunks(n); ++k) {
    const int rows = chunk_rows(n, k), lanes_k = chunk_lanes(rows);
    double x[kChunkRows], y[kChunkRows];
    two_sums(lanes_k, components_, wre_.data() + offset, wim_.data() + offset, phasors_.cos().data(),
             phasors_.sin().data(), x, y);
    for (int j = 0; j < rows; ++j) F_[kChunkRows * k + j] = r * (x[j] + y[j]);
    offset += static_cast<std::size_t>(4 * lanes_k) * static_cast<std::size_t>(components_);
  }
  cached_ = true;
}

// ---- time-only loads ----------------------------------------------------------------------

void TimeLoad::force(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  evaluate(t);
  out = F_;
}

void TimeLoad::add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) {
  evaluate(s.time());
  f.add(bodies(), F_);
  magnitude_ = F_.norm();
}

double TimeLoad::non_conservative_power(const mbd::ForceState& s) const {
  evaluate(s.time());
  double p = 0.0;
  for (std::size_t i = 0; i < bodies().size(); ++i)
    p += F_.segment<6>(static_cast<Eigen::Index>(6 * i)).dot(s.generalized_velocity(bodies()[i]));
  return p;
}

bool TimeLoad::body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const {
  force(s.time(), out);
  return true;
}

// ---- hydrostatics ----------------------------------------------------------------------------

HydrostaticForce::HydrostaticForce(std::string name, std::vector<int> bodies, Eigen::MatrixXd stiffness,
                                   std::vector<mbd::Vec3> buoyancy)
    : LinearForce(std::move(name), bodies, stiffness, Eigen::MatrixXd::Zero(stiffness.rows(), stiffness.cols())),
      buoyancy_(std::move(buoyancy)) {
  if (buoyancy_.size() != this->bodies().size())
    throw std::invalid_argument(fmt::format("force '{}': {} buoyancy forces for {} bodies", this->name(), buoyancy_.size(),
                                            this->bodies().size()));
}

// magnitude: |−C Δx| (LinearForce's), the buoyancy at rest left out.
void HydrostaticForce::add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) {
  LinearForce::add_forces(s, f);
  for (std::size_t i = 0; i < bodies().size(); ++i) f.add_force_at(bodies()[i], buoyancy_[i], s.pose(bodies()[i]).c);
}

double HydrostaticForce::potential_energy(const mbd::ForceState& s) const {
  double v = LinearForce::potential_energy(s);
  for (std::size_t i = 0; i < bodies().size(); ++i) v -= buoyancy_[i].dot(s.pose(bodies()[i]).c - initial_positions()[i]);
  return v;
}

double HydrostaticForce::conservative_power(const mbd::ForceState& s) const {
  double p = LinearForce::conservative_power(s);
  for (std::size_t i = 0; i < bodies().size(); ++i) p += buoyancy_[i].dot(s.velocity(bodies()[i]));
  return p;
}

bool HydrostaticForce::body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const {
  LinearForce::body_forces(s, out);
  for (std::size_t i = 0; i < bodies().size(); ++i) out.segment<3>(static_cast<Eigen::Index>(6 * i)) += buoyancy_[i];
  return true;
}

// ---- viscous damping -------------------------------------------------------------------------

ViscousDampingForce::ViscousDampingForce(std::string name, std::vector<int> bodies, std::vector<Mat6> linear,
                                         std::vector<Mat6> quadratic)
    : Force(std::move(name), std::move(bodies)), linear_(std::move(linear)), quadratic_(std::move(quadratic)) {}

void ViscousDampingForce::validate(int n_bodies) const {
  validate_distinct_moving_bodies(n_bodies);
  if (linear_.size() != bodies().size() || quadratic_.size() != bodies().size())
    throw std::invalid_argument(fmt::format("force '{}': one linear and one quadratic 6×6 matrix per body", name()));
  for (std::size_t i = 0; i < linear_.size(); ++i)
    if (!linear_[i].allFinite() || !quadratic_[i].allFinite())
      throw std::invalid_argument(fmt::format("force '{}': damping matrices must be finite", name()));
}

void ViscousDampingForce::setup(const mbd::ForceState& s0, double /*h*/) {
  previous_.resize(bodies().size());
  current_.resize(bodies().size());
  for (std::size_t i = 0; i < bodies().size(); ++i) previous_[i] = current_[i] = s0.generalized_velocity(bodies()[i]);
}

mbd::Vec6 ViscousDampingForce::force_on(const mbd::ForceState& s, std::size_t i) const {
  const mbd::Vec6 v = step_time_velocity(s.generalized_velocity(bodies()[i]), previous_[i]);
  return -(linear_[i] * v) - quadratic_[i] * v.cwiseAbs().cwiseProduct(v);
}

void ViscousDampingForce::advance(const mbd::ForceState& /*s*/, double /*h*/) { previous_ = current_; }

void ViscousDampingForce::add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) {
  for (std::size_t i = 0; i < bodies().size(); ++i) current_[i] = s.generalized_velocity(bodies()[i]);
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
  for (std::size_t i = 0; i < bodies().size(); ++i) p += force_on(s, i).dot(s.generalized_velocity(bodies()[i]));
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
    : TimeLoad(std::move(name), std::move(bodies)), components_(std::move(components)), drift_(std::move(drift)),
      ramp_(ramp) {
  F_.setZero(drift_.cols());
  X_.setZero(12), Y_.setZero(12);
  // Weights only where the sizes agree (validate() reports the rest).
  if (components_.size() * 6 != static_cast<std::size_t>(drift_.cols())) return;
  for (const auto& cs : components_)
    if (static_cast<Eigen::Index>(cs.size()) != drift_.rows()) return;
  std::vector<std::vector<double>> omegas;
  for (std::size_t b = 0; b < components_.size(); ++b) {
    const auto& cs = components_[b];
    const auto nc = static_cast<Eigen::Index>(cs.size());
    Eigen::MatrixXd g(12, nc);
    Eigen::ArrayXd ar(nc), ai(nc);
    std::vector<double> omega;
    for (Eigen::Index i = 0; i < nc; ++i) {
      const hydro::WaveComponent& c = cs[static_cast<std::size_t>(i)];
      omega.push_back(c.omega);
      ar[i] = c.amplitude * std::cos(c.phase);
      ai[i] = c.amplitude * std::sin(c.phase);
      for (Eigen::Index k = 0; k < 6; ++k) {
        const double d = drift_(i, static_cast<Eigen::Index>(6 * b) + k);
        g(k, i) = std::sqrt(std::abs(d));
        g(k + 6, i) = (d > 0.0 ? 1.0 : (d < 0.0 ? -1.0 : 0.0)) * g(k, i);
      }
    }
    G_.push_back(g), Are_.push_back(ar), Aim_.push_back(ai);
    int shared = -1;
    for (std::size_t o = 0; o < omegas.size(); ++o)
      if (omegas[o] == omega) shared = static_cast<int>(o);
    if (shared < 0) {
      shared = static_cast<int>(omegas.size());
      omegas.push_back(omega);
      phasors_.emplace_back(omega);
    }
    phasor_of_.push_back(shared);
  }
  zr_.setZero(drift_.rows()), zi_.setZero(drift_.rows());
}

void WaveDriftForce::validate(int n_bodies) const {
  validate_distinct_moving_bodies(n_bodies);
  const std::size_t nc = components_.empty() ? 0 : components_.front().size();
  bool sizes = components_.size() == bodies().size() && drift_.cols() == static_cast<Eigen::Index>(6 * bodies().size()) &&
               drift_.rows() == static_cast<Eigen::Index>(nc);
  for (const auto& c : components_) sizes = sizes && c.size() == nc;
  if (!sizes)
    throw std::invalid_argument(fmt::format("force '{}': drift table {} × {} for {} components and {} bodies", name(),
                                            drift_.rows(), drift_.cols(), nc, bodies().size()));
  if (!drift_.allFinite()) throw std::invalid_argument(fmt::format("force '{}': drift values must be finite", name()));
}

// hydro::newman_slow_drift per DOF, Re(Σ_i sgn(D_i) c_i · conj Σ_i c_i) with
// c_i = √|D_i| ζ_i, ζ_i = a_i e^{iφ_i} e^{iω_i t}, e^{iω_i t} from the phasor cache.
void WaveDriftForce::evaluate(double t) const {
  if (cached_ && t == t_) return;
  for (PhasorCache& z : phasors_) z.update(t);
  const double r = ramp_factor(t, ramp_);
  for (std::size_t b = 0; b < G_.size(); ++b) {
    const PhasorCache& z = phasors_[static_cast<std::size_t>(phasor_of_[b])];
    const int nc = static_cast<int>(zr_.size());
    modulate(nc, Are_[b].data(), Aim_[b].data(), z.cos().data(), z.sin().data(), zr_.data(), zi_.data());
    two_sums(3, nc, G_[b].data(), G_[b].data(), zr_.data(), zi_.data(), X_.data(), Y_.data());  // G: 12 rows per component
    F_.segment<6>(static_cast<Eigen::Index>(6 * b)) =
        r * r * (X_.tail<6>().cwiseProduct(X_.head<6>()) + Y_.tail<6>().cwiseProduct(Y_.head<6>()));
  }
  t_ = t;
  cached_ = true;
}


// ---- checkpoints (mbd::Force::save_state / load_state) -----------------------------------------
// What setup() derives from the state at t = 0 (sizes, h) is recomputed by an element set up
// from the same scenario; the run's state follows.

void RadiationForce::save_state(std::vector<double>& out) const {
  Force::save_state(out);
  memory_->save_state(out);
  put_state(out, committed_.data(), static_cast<std::size_t>(committed_.size()));
  put_state(out, previous_.data(), static_cast<std::size_t>(previous_.size()));
  out.push_back(pending_ ? 1.0 : 0.0);
}

void RadiationForce::load_state(std::span<const double>& in) {
  Force::load_state(in);
  memory_->load_state(in);
  take_state(in, committed_.data(), static_cast<std::size_t>(committed_.size()));
  take_state(in, previous_.data(), static_cast<std::size_t>(previous_.size()));
  pending_ = take_state(in) != 0.0;
}

void AntisymmetricAddedMassForce::save_state(std::vector<double>& out) const {
  Force::save_state(out);
  for (const auto* v : {&previous2_, &previous_, &current_}) put_state(out, v->data(), static_cast<std::size_t>(v->size()));
}

void AntisymmetricAddedMassForce::load_state(std::span<const double>& in) {
  Force::load_state(in);
  for (auto* v : {&previous2_, &previous_, &current_}) take_state(in, v->data(), static_cast<std::size_t>(v->size()));
}

void ViscousDampingForce::save_state(std::vector<double>& out) const {
  Force::save_state(out);
  for (const auto* v : {&previous_, &current_})
    for (const mbd::Vec6& x : *v) put_state(out, x.data(), 6);
}

void ViscousDampingForce::load_state(std::span<const double>& in) {
  Force::load_state(in);
  for (auto* v : {&previous_, &current_})
    for (mbd::Vec6& x : *v) take_state(in, x.data(), 6);
}

// ---- checkpoints of the wave sums ---------------------------------------------------------

void PhasorCache::save_state(std::vector<double>& out) const {
  out.insert(out.end(), {t_, h_, valid_ ? 1.0 : 0.0, static_cast<double>(rotations_)});
  for (const Eigen::ArrayXd* a : {&c_, &s_, &rc_, &rs_}) out.insert(out.end(), a->data(), a->data() + a->size());
}

void PhasorCache::load_state(std::span<const double>& in) {
  const std::size_t n = 4 + static_cast<std::size_t>(c_.size() + s_.size() + rc_.size() + rs_.size());
  if (in.size() < n)
    throw std::invalid_argument(fmt::format("wave phasors: the saved state has {} values left (expected {})", in.size(), n));
  t_ = in[0];
  h_ = in[1];
  valid_ = in[2] != 0.0;
  rotations_ = static_cast<int>(in[3]);
  std::size_t k = 4;
  for (Eigen::ArrayXd* a : {&c_, &s_, &rc_, &rs_})
    for (Eigen::Index i = 0; i < a->size(); ++i) (*a)[i] = in[k++];
  in = in.subspan(n);
}

void WaveExcitationForce::save_state(std::vector<double>& out) const {
  Force::save_state(out);
  phasors_.save_state(out);
  out.push_back(cached_ ? 1.0 : 0.0);
  put_state(out, F_.data(), static_cast<std::size_t>(F_.size()));
}

void WaveExcitationForce::load_state(std::span<const double>& in) {
  Force::load_state(in);
  phasors_.load_state(in);
  cached_ = take_state(in) != 0.0;
  take_state(in, F_.data(), static_cast<std::size_t>(F_.size()));
}

void WaveDriftForce::save_state(std::vector<double>& out) const {
  Force::save_state(out);
  for (const auto& p : phasors_) p.save_state(out);
  out.insert(out.end(), {t_, cached_ ? 1.0 : 0.0});
  put_state(out, F_.data(), static_cast<std::size_t>(F_.size()));
}

void WaveDriftForce::load_state(std::span<const double>& in) {
  Force::load_state(in);
  for (auto& p : phasors_) p.load_state(in);
  t_ = take_state(in);
  cached_ = take_state(in) != 0.0;
  take_state(in, F_.data(), static_cast<std::size_t>(F_.size()));
}

}  // namespace abreast::timedomain
