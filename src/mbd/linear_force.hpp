// The generalized linear force element over the 6 DOFs of N bodies (hydrostatic restoring,
// linear viscous damping, a linearised connection):
//   F = −K Δx − D ẋ,   F, Δx, ẋ ∈ R^{6N}, K, D ∈ R^{6N×6N}
// per body i (in the order given): Δx_i = [c_i − c_i(0); φ_i], the displacement of its COG
// (global, m) and the rotation vector of R_i R_i(0)ᵀ (global axes, rad: the small rotation
// from the initial orientation, |φ| < π); ẋ_i = [v_i; ω_i], COG velocity and angular
// velocity (global). F_i = [force at the COG (N); moment (N·m)], global. Small displacements
// are the model's assumption: K and D are constant in the global frame (they do not turn with
// the bodies), φ ≈ the roll/pitch/yaw increments while they are small, and ω ≈ φ̇ to first
// order (exactly φ̇ = J_l(φ)⁻¹ ω, J_l the left Jacobian of SO(3)).
// Energy: V = ½ Δxᵀ K_s Δx with K_s = (K + Kᵀ)/2 (the antisymmetric part of K, if any, is
// circulatory: not conservative). P_c = −dV/dt = −(K_s Δx)·[v; J_l(φ)⁻¹ ω] exactly; the
// element's total power on the bodies is F·ẋ, and P_nc = F·ẋ − P_c (−ẋᵀ D ẋ plus the
// circulatory and rotation-vector terms, which vanish for a symmetric K at small φ).
// The reference point of each body is its COG.
// Measured (tests/mbd/test_mbd_forces.cpp, h = 1e-3 s): a body on a diagonal element
// oscillates at √(k/m), √(k/I) in all six DOFs within 8e-6; the energy budget closes to
// 2e-3 E0 with damping; K = k[P −P; −P P] between two bodies follows a spring-damper to
// 2e-4 of motions of 7e-4 m (the spring's nonlinearity is second order).
#pragma once

#include <memory>
#include <vector>

#include "mbd/force.hpp"

namespace abreast::mbd {

class LinearForce : public Force {
 public:
  /// @param bodies N distinct moving bodies; stiffness K and damping D are 6N×6N in SI
  /// units (N/m, N/rad, N·m/m, N·m/rad; N·s/m, N·m·s/rad ...), DOF order surge, sway, heave,
  /// roll, pitch, yaw per body. An empty D means no damping.
  LinearForce(std::string name, std::vector<int> bodies, Eigen::MatrixXd stiffness, Eigen::MatrixXd damping);
  std::unique_ptr<Force> clone() const override { return std::make_unique<LinearForce>(*this); }
  std::string type() const override { return "linear"; }
  void validate(int n_bodies) const override;
  void setup(const ForceState& s0, double h) override;
  void add_forces(const ForceState& s, GeneralizedForce& f) override;
  double potential_energy(const ForceState& s) const override;
  double conservative_power(const ForceState& s) const override;
  double non_conservative_power(const ForceState& s) const override;
  /// −K Δx − D ẋ at state s (6 per body, the bodies' order).
  bool body_forces(const ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const override;

  /// Δx at state s (6N), into dx (sized at set-up; no allocation).
  void displacement(const ForceState& s, Eigen::VectorXd& dx) const;

 protected:
  /// COG of each body at set-up (global, m).
  const std::vector<Vec3>& initial_positions() const { return c0_; }

 private:
  Eigen::MatrixXd K_, D_, Ks_;
  std::vector<Vec3> c0_;
  std::vector<Mat3> R0_;
  // scratch, sized at set-up (mutable: the const energy queries use it too)
  mutable Eigen::VectorXd dx_, v_, F_;
};

/// The rotation vector φ of a rotation matrix (R = exp([φ]×)), |φ| ≤ π, rad.
Vec3 rotation_vector(const Mat3& R);
/// J_l(φ)⁻¹ ω: the rate of the rotation vector of R(t) = exp([φ]×) R0 when Ṙ = [ω]× R.
Vec3 rotation_vector_rate(const Vec3& phi, const Vec3& omega);

}  // namespace abreast::mbd
