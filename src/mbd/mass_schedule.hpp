// Mass properties that change with time (issue 13, `follow_transfer`: cargo moving between two
// ships): an explicit, documented update of the compiled model between steps, not a force.
//
// Why a model update and not a force element. Mass is the left-hand side of M v̇ = f: writing
// a change of M as a force −ΔM v̇ needs the acceleration of the step being solved, which an
// explicit element only has extrapolated (the instability of the antisymmetric added-mass
// element, timedomain/floating.hpp kMaxAsymmetryGain, at |ΔM/M| ≥ 0.25). A mass schedule is
// instead evaluated at the start of every step (at t_k): the simulator rebuilds the mass
// matrix of the bodies' coupled block and its inverse (one LDLᵀ of 6n × 6n), weighs each body
// at its current centre of gravity and keeps every velocity: the cargo enters (or leaves) with
// the body's own velocity, so no momentum flux (thrust ṁ (u_cargo − v)) is added — M(t) v̇ = f.
//
// What a schedule gives for each of its bodies at time t, relative to the body's reference
// point O (the model body's `position`, the point the engine's DOFs move):
//   m(t); c(t), the centre of gravity − O in body axes; I_G(t) about the centre of gravity in
//   body axes; F_x(t), F_y(t), free-surface moments Σ ρ i (kg·m) of slack liquids beyond those
//   the other elements already hold (the hydrostatic element's C44/C55 of a database).
// The simulator then uses, for body b of a coupled mass block (global axes = body axes at rest:
// the block is constant in the global frame, the linear model of a floating body):
//   M_block(t) = M_block + Σ_b [R(m, c, I_G) − R(m₀, 0, I₀)],
//   R(m, c, I_G) = [m 1, −m [c]×; m [c]×, I_G + m(|c|² 1 − c cᵀ)]   (rigid mass about O),
// with m₀, I₀ the model body's mass and inertia (what the block was built with);
//   weight: m g at O + R_b c (exact: the centre turns with the body), plus the free-surface
//   shift of the liquids' weight for small rotations (φ, θ) of the body from its initial
//   orientation: moment g (F_x φ, F_y θ, 0) — the virtual rise of G, C44 −= g F_x, C55 −= g F_y;
//   gyroscopic term −ω × (R I_G Rᵀ) ω.
// A schedule must be a function of t alone (no state of its own): a checkpoint then saves
// nothing for it, and a resumed run evaluates the same values at the same t (bit for bit).
// Only bodies of a mass block may follow a schedule (a free rigid body carries its angular
// momentum as state, which a change of inertia would have to re-derive: not built).
// Depends on Eigen only.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "mbd/math.hpp"

namespace abreast::mbd {

/// One body's mass properties at one instant (see the file header).
struct BodyMassProperties {
  double mass = 0.0;                ///< kg
  Vec3 center = Vec3::Zero();       ///< centre of gravity − the body's reference point, body axes, m
  Mat3 inertia = Mat3::Identity();  ///< about the centre of gravity, body axes, kg·m²
  double free_surface_x = 0.0;      ///< Σ ρ i_t beyond what other elements hold, kg·m (roll)
  double free_surface_y = 0.0;      ///< Σ ρ i_l beyond what other elements hold, kg·m (pitch)
};

class MassSchedule {
 public:
  explicit MassSchedule(std::string name, std::vector<int> bodies) : name_(std::move(name)), bodies_(std::move(bodies)) {}
  virtual ~MassSchedule() = default;
  const std::string& name() const { return name_; }
  /// The model bodies it sets, in the order evaluate() fills `out`.
  const std::vector<int>& bodies() const { return bodies_; }
  /// The properties of each of bodies() at time t (s), a function of t alone; out.size() ==
  /// bodies().size(). May throw std::runtime_error (a schedule that cannot be evaluated).
  virtual void evaluate(double t, std::span<BodyMassProperties> out) const = 0;

 private:
  std::string name_;
  std::vector<int> bodies_;
};

}  // namespace abreast::mbd
