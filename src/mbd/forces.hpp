// The built-in force elements on the mbd::Force interface (force.hpp), and the conversion of
// the plain-value mbd::ForceElement descriptions of model.hpp to them.
//
// Two-point elements: x1, x2 the anchors on body1, body2 (fixed in body axes after set-up),
// d = x2 − x1, l = |d|, u = d/l, l̇ = u·(v2(x2) − v1(x1)) (= dl/dt exactly), e = l − L0:
//   spring   tension T = k e + c l̇                       V = ½ k e²
//   hawser   T = max(0, curve(e) + c l̇) for e > 0, else 0  V = ∫₀ᵉ curve (e > 0)
// T pulls the points together (−T u on body2 at x2, +T u on body1 at x1); the power on the
// bodies is −T l̇, of which P_c = −(k e) l̇ (spring), −curve(e) l̇ (hawser), and P_nc the rest
// (−c l̇² for a spring: never positive).
//   fender   normal n on body1 through x1; deflection δ = −n·(x2 − x1) (δ̇ = −n·(v2(x2) −
//            v1(x2)) = dδ/dt, n turning with body1); reaction R = max(0, curve(δ) + c δ̇) for
//            δ > 0, +R n on body2 and −R n on body1, both at x2; V = ∫₀^δ curve; power −R δ̇,
//            P_c = −curve(δ) δ̇.
//   constant / tabulated: force F (and moment M) on body1 at x1, global; tabulated: F(t),
//            M(t) linear in t, held outside the table. No potential: their power F·v1(x1) +
//            M·ω1 is reported as non-conservative (work put in from outside).
// Pretension (added for the reference job): a hawser given `pretension` T0 takes the rest
// length L0 = l(t=0) − curve⁻¹(T0) at set-up, so that it pulls T0 at the initial geometry; a
// fender given `preload` R0 has its plane moved along n to where x2 is δ0 = curve⁻¹(R0) deep
// at t = 0 (x1 ← x1 + (δ0 + n·(x2 − x1)) n), so that it pushes R0 there. Both exact to
// round-off (tests/offloading/test_offloading_unit.cpp: 1e-12 relative).
// A compliant spring is one SPOOK distance row g = l − L0 with stiffness k and τ = c/k
// (Lacoursière 2007): its tension is −λ of the last solve; P_c = −k e l̇ and P_nc = −(T − k e) l̇.
// Measured (tests/mbd/test_mbd_forces.cpp): with springs, a hawser and a fender only (no
// damping) E = T + V stays within 0.073 J of its start over 8000 steps (T up to 17.5 J);
// P_c = −dV/dt per element within 0.8 % (99th percentile, h = 5e-4 s); a damped spring's
// ∫P_nc dt equals the energy lost within 0.45 % of E0. Ported from the former switch with
// bit-identical histories (docs/multibody.md).
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include "mbd/curve.hpp"
#include "mbd/force.hpp"
#include "mbd/model.hpp"

namespace abreast::mbd {

/// Anchors x1 on body1 and x2 on body2 fixed in body axes at set-up; rest length L0.
class TwoPointForce : public Force {
 public:
  TwoPointForce(std::string name, Anchor a1, Anchor a2, double damping, double rest_length);
  void validate(int n_bodies) const override;
  void setup(const ForceState& s0, double h) override;

 protected:
  struct Geometry {
    Vec3 x1, x2, u;
    double l = 0.0, ldot = 0.0, e = 0.0;
  };
  /// false when the points coincide (l < 1e-12 m: no direction).
  bool geometry(const ForceState& s, Geometry& g) const;
  Anchor a1_, a2_;
  double damping_;      ///< N·s/m
  double rest_length_;  ///< m (NaN until set-up when not given)
  Vec3 p1_B1_ = Vec3::Zero(), p2_B2_ = Vec3::Zero();
};

/// Linear spring-damper (optionally a compliant SPOOK row).
class SpringForce : public TwoPointForce {
 public:
  /// @param stiffness k, N/m; damping c, N·s/m; rest_length L0, m (NaN: the length at t = 0).
  SpringForce(std::string name, Anchor a1, Anchor a2, double stiffness, double damping, double rest_length,
              bool compliant);
  std::unique_ptr<Force> clone() const override { return std::make_unique<SpringForce>(*this); }
  std::string type() const override { return "spring"; }
  void validate(int n_bodies) const override;
  void add_forces(const ForceState& s, GeneralizedForce& f) override;
  double potential_energy(const ForceState& s) const override;
  double conservative_power(const ForceState& s) const override;
  double non_conservative_power(const ForceState& s) const override;
  int row_count() const override { return compliant_ ? 1 : 0; }
  CompliantRow row(int i) const override;
  void evaluate_row(int i, const ForceState& s, RowKinematics& row) const override;
  void set_row_multiplier(int /*i*/, double lambda) override { magnitude_ = -lambda; }

 private:
  double tension(const Geometry& g) const { return stiffness_ * g.e + damping_ * g.ldot; }
  double stiffness_;
  bool compliant_;
};

/// Tension-only rope with an elongation → tension curve.
class HawserForce : public TwoPointForce {
 public:
  /// @param pretension N: the rest length from the curve's inverse at t = 0 (NaN: none, then
  /// rest_length or the length at t = 0).
  HawserForce(std::string name, Anchor a1, Anchor a2, Curve curve, double damping, double rest_length,
              double pretension = std::numeric_limits<double>::quiet_NaN());
  std::unique_ptr<Force> clone() const override { return std::make_unique<HawserForce>(*this); }
  std::string type() const override { return "hawser"; }
  void validate(int n_bodies) const override;
  void setup(const ForceState& s0, double h) override;
  void add_forces(const ForceState& s, GeneralizedForce& f) override;
  double potential_energy(const ForceState& s) const override;
  double conservative_power(const ForceState& s) const override;
  double non_conservative_power(const ForceState& s) const override;
  /// State: the last tension and the rest length (which a static equilibrium may have moved,
  /// study/equilibrium.hpp), so that a resumed run continues with the same rope.
  void save_state(std::vector<double>& out) const override;
  void load_state(std::span<const double>& in) override;

  /// The set pretension, N (NaN: none).
  double pretension() const { return pretension_; }
  double rest_length() const { return rest_length_; }
  /// Target tension at rest (the static equilibrium's pretension iteration): with the rope at
  /// rest under its last tension T (l̇ = 0, so T = curve(l − L0) when T > 0), moves the rest
  /// length to L0 + curve⁻¹(T) − curve⁻¹(pretension), which gives the pretension at the same
  /// length l. A slack rope (T = 0, its length unknown ≤ L0) is shortened by
  /// curve⁻¹(pretension). No-op without a pretension.
  void retarget_rest_length();

 private:
  double tension(const Geometry& g) const;
  Curve curve_;
  double pretension_;
};

/// Compression-only fender: the point x2 of body2 pushed out of body1's plane (x1, n).
class FenderForce : public Force {
 public:
  /// @param normal outward unit normal, global at t = 0 (or body1 axes if a1 is in body axes).
  /// @param preload N: the reaction at t = 0 (the plane placed at the deflection curve⁻¹(R0); NaN: none).
  FenderForce(std::string name, Anchor a1, Anchor a2, Curve curve, double damping, const Vec3& normal,
              double preload = std::numeric_limits<double>::quiet_NaN());
  std::unique_ptr<Force> clone() const override { return std::make_unique<FenderForce>(*this); }
  std::string type() const override { return "fender"; }
  void validate(int n_bodies) const override;
  void setup(const ForceState& s0, double h) override;
  void add_forces(const ForceState& s, GeneralizedForce& f) override;
  double potential_energy(const ForceState& s) const override;
  double conservative_power(const ForceState& s) const override;
  double non_conservative_power(const ForceState& s) const override;

 private:
  struct Geometry {
    Vec3 x2, n;
    double delta = 0.0, ddot = 0.0;
  };
  void geometry(const ForceState& s, Geometry& g) const;
  double reaction(const Geometry& g) const;
  Anchor a1_, a2_;
  Curve curve_;
  double damping_;
  Vec3 normal_;
  double preload_;
  Vec3 p1_B1_ = Vec3::Zero(), p2_B2_ = Vec3::Zero(), n_B1_ = Vec3::UnitZ();
};

/// Force F(t) and moment M(t) on a body at a body point (constant: one entry).
class AppliedForce : public Force {
 public:
  /// times (s, increasing), forces (N) and moments (N·m, empty: none), global.
  AppliedForce(std::string name, Anchor a, std::vector<double> times, std::vector<Vec3> forces,
               std::vector<Vec3> moments);
  std::unique_ptr<Force> clone() const override { return std::make_unique<AppliedForce>(*this); }
  std::string type() const override { return constant_ ? "constant" : "tabulated"; }
  /// The force F (N) and moment M (N·m), global, at time t (s): the table interpolated
  /// linearly, held at its ends.
  void load(double t, Vec3& F, Vec3& M) const;
  void validate(int n_bodies) const override;
  void setup(const ForceState& s0, double h) override;
  void add_forces(const ForceState& s, GeneralizedForce& f) override;
  double non_conservative_power(const ForceState& s) const override;

 private:
  Anchor a_;
  bool constant_;
  std::vector<double> times_;
  std::vector<Vec3> forces_, moments_;
  Vec3 p_B_ = Vec3::Zero();
};

/// The element a plain-value description stands for.
std::unique_ptr<Force> make_force(const ForceElement& description);

}  // namespace abreast::mbd
