// The hydrodynamic force elements of floating bodies (mbd::Force; equations in floating.hpp
// and docs/theory_timedomain.md §8). Each acts on the 6 DOFs of its bodies, in their order
// (n = 6 × bodies), at the COG in global axes, and reports its force per body for output
// (body_forces) and its power. Built by add_floating_bodies; usable alone (tests).
// Velocity at the step's time. The engine gives forces the state (t_k, q_k, v_k) and steps
// v_{k+1} = v_k + h M⁻¹f, q_{k+1} = q_k + h v_{k+1} (symplectic Euler): read as leapfrog, v_k
// is the velocity at t_k − h/2, so a damping force on v_k lags by h/2 and the response errs by
// O(ωh) near resonances (measured: 1.7 % at ωh = 0.03 on a barge's pitch resonance). The
// velocity-dependent elements here use v(t_k) ≈ (3 v_k − v_{k−1})/2 instead (second order:
// 0.1 % there; tests/timedomain/test_floating.cpp), v_{k−1} kept as element state.
// Checkpoints: the elements with run state (radiation, viscous damping, antisymmetric added
// mass) write it with save_state and read it back with load_state (mbd/force.hpp), so a
// resumed run continues bit for bit (tests/study/test_checkpoint_floating.cpp).
// Wave sums (excitation, slow drift): e^{iω_i t} of every component by rotation from the
// previous call's time (PhasorCache below) instead of 2 × components cos/sin per call, and
// the force kept for repeated calls at the same t (the step's add_forces, then the record's
// body_forces and power at the next state). Measured against the direct cos/sin sums over
// 3 h at dt = 0.05 s: within 2.1e-13 of Σ|H_i| (drift: 7.6e-14 of (Σ a_i √|D_i|)²;
// tests/timedomain/test_wave_sums.cpp); the direct sums' own rounding of ω t is up to 1.2e-12 there.
// The rotation and both sums run in AVX2/FMA lanes when the CPU has them (timedomain/lanes.hpp;
// the weights contiguous per component, 2 × 12 multiply-adds per component and sum): on two
// ships, 200 components, 12 DOFs, the excitation takes 0.40 µs and the drift 0.77 µs per
// step (0.95 and 1.82 µs with the Eigen products of 2026-12-24; docs/performance.md "Two
// coupled ships"); a 1 h run with convolution and drift moves as the former code's within
// 2.9e-14 of each DOF's largest motion. Without AVX2 (the baseline lanes, SSE2 halves) they
// took 1.27 and 2.09 µs (measured with the check forced off; slower than the former Eigen code).
// Depends on: mbd (Force, LinearForce), timedomain (memory, lanes), hydro (slow drift), waves.
#pragma once

#include <complex>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hydro/drift.hpp"
#include "mbd/force.hpp"
#include "mbd/linear_force.hpp"
#include "timedomain/convolution.hpp"
#include "waves/synthesis.hpp"

namespace abreast::timedomain {

/// −μ(t): the radiation memory force (direct convolution or state space). Protocol with the
/// engine: add_forces at state k uses μ_k = history + D ẋ_k and keeps ẋ_k; advance commits it.
/// Power −μ·ẋ is non-conservative (dissipative on average: Re K(iω) = B(ω) ≥ 0).
class RadiationForce final : public mbd::Force {
 public:
  RadiationForce(std::string name, std::vector<int> bodies, std::unique_ptr<RadiationMemory> memory);
  RadiationForce(const RadiationForce& o);
  std::unique_ptr<mbd::Force> clone() const override { return std::make_unique<RadiationForce>(*this); }
  std::string type() const override { return "radiation"; }
  void validate(int n_bodies) const override;
  void setup(const mbd::ForceState& s0, double h) override;
  void add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) override;
  double non_conservative_power(const mbd::ForceState& s) const override;
  void advance(const mbd::ForceState& s, double h) override;
  bool body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const override;
  /// magnitude, the memory's history, ẋ(t_k) kept for advance, v_{k−1}, the pending flag.
  void save_state(std::vector<double>& out) const override;
  void load_state(std::span<const double>& in) override;
  const RadiationMemory& memory() const { return *memory_; }

 private:
  std::unique_ptr<RadiationMemory> memory_;
  Eigen::VectorXd committed_;     // ẋ(t_k) kept by add_forces for advance
  Eigen::VectorXd previous_;      // v_{k−1}
  bool pending_ = false;
  mutable Eigen::VectorXd v_, vt_, mu_;  // scratch: v, v(t_k), the force
};

/// −A_a ẍ: the antisymmetric part A_a = (A∞ − A∞ᵀ)/2 of the A∞ a BEM gives (its
/// reciprocity error; the mass block takes the symmetric part, as it must be SPD), with
/// ẍ(t_k) ≈ (2v_k − 3v_{k−1} + v_{k−2})/h, the last two steps' accelerations extrapolated
/// to t_k (explicit, second order; refused when ρ(M_s⁻¹ A_a) ≥ 0.25, floating.hpp). Keeps the time domain's
/// A(ω) equal to the database's. Power −ẋ·A_a ẍ (non-conservative).
class AntisymmetricAddedMassForce final : public mbd::Force {
 public:
  AntisymmetricAddedMassForce(std::string name, std::vector<int> bodies, Eigen::MatrixXd antisymmetric);
  std::unique_ptr<mbd::Force> clone() const override { return std::make_unique<AntisymmetricAddedMassForce>(*this); }
  std::string type() const override { return "added_mass_antisymmetric"; }
  void validate(int n_bodies) const override;
  void setup(const mbd::ForceState& s0, double h) override;
  void add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) override;
  double non_conservative_power(const mbd::ForceState& s) const override;
  void advance(const mbd::ForceState& s, double h) override;
  bool body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const override;
  /// magnitude, v_{k−2}, v_{k−1}, v_k.
  void save_state(std::vector<double>& out) const override;
  void load_state(std::span<const double>& in) override;

 private:
  Eigen::MatrixXd Aa_;
  double h_ = 0.0;
  Eigen::VectorXd previous2_, previous_, current_;  // v_{k−2}, v_{k−1}, v_k
  mutable Eigen::VectorXd v_, F_;
};

/// cos ω_i t and sin ω_i t of a set of frequencies at the times asked, in order: from the
/// previous time t' by the rotation e^{iω(t − t')} = e^{iωh} e^{iωδ}, h the first step seen
/// (e^{iωh} computed once), δ = t − t' − h (exact, |δ| ≤ 1e-6 h: the engine's t accumulates
/// rounding), e^{iωδ} = 1 + iωδ − (ωδ)²/2 (error (ωδ)³/6 < 1e-20); exactly by std::cos/std::sin
/// at the first call, every kResync rotations, and whenever t − t' is not ≈ h (a jump, a
/// step back, another step). Rounding grows by ≈ 2ε per rotation (ε = 2.2e-16): ≤ 1.2e-13
/// between re-syncs. Element state: a copy continues bit for bit like the original.
class PhasorCache {
 public:
  static constexpr int kResync = 256;
  PhasorCache() = default;
  explicit PhasorCache(const std::vector<double>& omega);
  /// Brings cos/sin to time t (no allocation). Returns false when t is the cached time.
  bool update(double t);
  const Eigen::ArrayXd& cos() const { return c_; }
  const Eigen::ArrayXd& sin() const { return s_; }
  double time() const { return t_; }
  /// Checkpoints: the cached phasors, rotations and clock (a resumed run rotates on bit for bit).
  void save_state(std::vector<double>& out) const;
  void load_state(std::span<const double>& in);

 private:
  Eigen::ArrayXd omega_, c_, s_, rc_, rs_;
  double t_ = 0.0, h_ = 0.0;
  bool valid_ = false;
  int rotations_ = 0;
};

/// A load that depends on time only (the wave sums): F(t) on the bodies' 6 DOFs, evaluated by
/// the derived class into F_ (kept per t), applied, reported per body and as input power F·ẋ.
class TimeLoad : public mbd::Force {
 public:
  using mbd::Force::Force;
  void add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) override;
  double non_conservative_power(const mbd::ForceState& s) const override;
  bool body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const override;
  /// The force at time t (n entries), into out.
  void force(double t, Eigen::Ref<Eigen::VectorXd> out) const;

 protected:
  TimeLoad(const TimeLoad&) = default;
  virtual void evaluate(double t) const = 0;  ///< into F_
  mutable Eigen::VectorXd F_;
};

/// ramp(t) Re Σ_i H_i e^{−iω_i t}: H (components × n) is the complex force per component
/// (amplitude Â_i times F(ω_i) per unit amplitude). Power F·ẋ (input).
class WaveExcitationForce final : public TimeLoad {
 public:
  WaveExcitationForce(std::string name, std::vector<int> bodies, std::vector<double> omega, Eigen::MatrixXcd H,
                      double ramp);
  std::unique_ptr<mbd::Force> clone() const override { return std::make_unique<WaveExcitationForce>(*this); }
  std::string type() const override { return "wave_excitation"; }
  void validate(int n_bodies) const override;
  void save_state(std::vector<double>& out) const override;
  void load_state(std::span<const double>& in) override;

 private:
  void evaluate(double t) const override;  // into F_ (cached per t: F_ is the force at phasors_.time())
  std::vector<double> omega_;
  int components_;  // rows of H
  // Re H and Im H in lanes (lanes.hpp) for the sum: per chunk of ≤ 12 DOFs, per component its
  // DOFs padded to a multiple of 4 (hydro_forces.cpp); n = F_.size().
  std::vector<double> wre_, wim_;
  double ramp_;
  mutable PhasorCache phasors_;
  mutable bool cached_ = false;
};

/// −C Δx − m·gravity per body (floating.hpp): LinearForce with the buoyancy at rest. Its
/// potential adds −F₀·(c − c₀) of the constant part and its conservative power F₀·v; the
/// non-conservative power is LinearForce's (none: C has no damping).
class HydrostaticForce final : public mbd::LinearForce {
 public:
  /// buoyancy: per body the constant force at the COG (N, global), −m·gravity.
  HydrostaticForce(std::string name, std::vector<int> bodies, Eigen::MatrixXd stiffness, std::vector<mbd::Vec3> buoyancy);
  std::unique_ptr<mbd::Force> clone() const override { return std::make_unique<HydrostaticForce>(*this); }
  std::string type() const override { return "hydrostatic"; }
  void add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) override;
  double potential_energy(const mbd::ForceState& s) const override;
  double conservative_power(const mbd::ForceState& s) const override;
  bool body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const override;

 private:
  std::vector<mbd::Vec3> buoyancy_;
};

/// −D_l ẋ − D_q (|ẋ| ∘ ẋ) per body (6 × 6 each). Power F·ẋ (≤ 0 for positive semi-definite
/// D_l and a D_q with non-negative entries on a diagonal matrix).
class ViscousDampingForce final : public mbd::Force {
 public:
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  ViscousDampingForce(std::string name, std::vector<int> bodies, std::vector<Mat6> linear, std::vector<Mat6> quadratic);
  std::unique_ptr<mbd::Force> clone() const override { return std::make_unique<ViscousDampingForce>(*this); }
  std::string type() const override { return "viscous_damping"; }
  void validate(int n_bodies) const override;
  void setup(const mbd::ForceState& s0, double h) override;
  void add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) override;
  double non_conservative_power(const mbd::ForceState& s) const override;
  void advance(const mbd::ForceState& s, double h) override;
  bool body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const override;
  /// magnitude, v_{k−1} and v_k per body.
  void save_state(std::vector<double>& out) const override;
  void load_state(std::span<const double>& in) override;

 private:
  mbd::Vec6 force_on(const mbd::ForceState& s, std::size_t i) const;
  std::vector<Mat6> linear_, quadratic_;
  std::vector<mbd::Vec6> previous_, current_;  // v_{k−1}, v_k per body
};

/// Second-order drift: per DOF d, ramp(t)² × Newman's slow drift (hydro::newman_slow_drift),
/// Σ_ij a_i a_j T_ij cos((ω_i − ω_j)t + φ_i − φ_j), T_ij = ½(sgn D_i + sgn D_j)√|D_i D_j|,
/// which for one regular component is its mean drift a² D(ω). D (components × n): the mean
/// drift per unit amplitude squared at each component. Power F·ẋ (input).
class WaveDriftForce final : public TimeLoad {
 public:
  WaveDriftForce(std::string name, std::vector<int> bodies, std::vector<std::vector<hydro::WaveComponent>> components,
                 Eigen::MatrixXd drift, double ramp);
  std::unique_ptr<mbd::Force> clone() const override { return std::make_unique<WaveDriftForce>(*this); }
  std::string type() const override { return "wave_drift"; }
  void validate(int n_bodies) const override;
  void save_state(std::vector<double>& out) const override;
  void load_state(std::span<const double>& in) override;

 private:
  void evaluate(double t) const override;  // into F_ (cached per t)
  std::vector<std::vector<hydro::WaveComponent>> components_;  // per body
  Eigen::MatrixXd drift_;          // components × n
  double ramp_;
  // hydro::newman_slow_drift as real weights on the complex components ζ_i = a_i e^{i(ω_i t + φ_i)}:
  // per body G (12 × components), rows 0-5 √|D_id|, rows 6-11 sgn(D_id) √|D_id| (DOF d = row mod 6);
  // X + iY = G ζ, S_d = X_d + iY_d, T_d = X_{6+d} + iY_{6+d}, F_d = Re(T_d conj S_d).
  std::vector<Eigen::MatrixXd> G_;
  std::vector<Eigen::ArrayXd> Are_, Aim_;     // a_i cos φ_i, a_i sin φ_i per body
  std::vector<int> phasor_of_;                // per body: its entry of phasors_ (bodies with the same ω share one)
  mutable std::vector<PhasorCache> phasors_;
  mutable Eigen::ArrayXd zr_, zi_;
  mutable Eigen::VectorXd X_, Y_;
  mutable double t_ = 0.0;
  mutable bool cached_ = false;
};

}  // namespace abreast::timedomain
