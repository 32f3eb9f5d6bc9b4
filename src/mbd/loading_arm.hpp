// Marine loading arms (docs/loading_arms.md): geometry, closed-form inverse kinematics, the
// arm's bodies and joints in an mbd::Model, its three operating angles, the time spent
// beyond the operating envelope, and a hand statics of the arm's weight (reference code for
// the joint loads). Depends on Eigen and mbd only.
//
// The arm (one vertical plane, the "arm plane", turning with the slew):
//   B  base point on the base body (the riser's foot); the slew axis is the base body's z axis.
//   riser  B → A = B + H ẑ (H = riser_height), hinge `armK_slew` at B about ẑ (base on riser).
//   inboard arm  A → E = A + L1 u1, hinge `armK_inboard` at A about the arm plane's normal ŷ
//          (riser on inboard); a counterweight of mass m_cw at A − d u1 (d behind the hinge).
//   outboard arm  E → T = E + L2 u2, hinge `armK_outboard` at E about ŷ (inboard on outboard).
//   swivel  spherical joint `armK_swivel` at T = the manifold point (manifold on outboard).
// Arm frame at t = 0: x̂ horizontal from B towards the manifold (heading ψ0 about ẑ in the
// base body's axes), ẑ the base body's z, ŷ = ẑ × x̂. In (x, z) of the arm plane,
// u = (sin φ, cos φ) with φ measured from the vertical towards the manifold.
// Angles (rad; what the joint encoders of an arm read):
//   slew ψ      rotation of the riser about the slew axis from the initial heading (+ from x̂ towards ŷ),
//               wrapped to (−π, π]: atan2 of R_base⁻¹ R_riser, minus ψ0.
//   inboard θ1  inboard arm from the vertical, + towards the manifold: u1 = (sin θ1, cos θ1).
//   outboard γ  interior angle at the elbow between the inboard arm (E → A) and the outboard
//               arm (E → T): γ = θ1 + π − φ2 (0: folded, π: stretched).
// In motion they come from the bodies' relative rotations (θ1 = θ1(0) + Δ(riser → inboard about
// ŷ), γ = γ(0) − Δ(inboard → outboard about ŷ)); the hinges keep those rotations about ŷ.
// Inverse kinematics (closed form; elbow up): with d = R_base⁻¹(T − B), ρ = |d_xy|, ψ0 =
// atan2(d_y, d_x), h = d_z − H, D = √(ρ² + h²) the distance from the inboard hinge to the
// manifold: cos γ = (L1² + L2² − D²)/(2 L1 L2), θ1 = atan2(ρ, h) − acos((L1² + D² − L2²)/(2 L1 D)).
// Reachable when |L1 − L2| < D < L1 + L2 and ρ > 0 (a manifold straight above the slew axis has
// no heading).
// Bodies (assumptions, docs/loading_arms.md): each link is a thin-walled pipe of radius r along
// its axis (transverse inertia m (L²/12 + r²/2), axial m r²), the counterweight a point mass;
// the riser's COG at H/2, the outboard's (coupler included) at L2/2. All three bodies start
// with the arm frame's orientation, and with the velocities that carry the tip with the
// manifold point (joint rates q̇ from J q̇ = v_manifold(T) − v_base(T), J's columns
// a_i × (T − P_i)); at rest when base and manifold are.
// Hand statics (arm_statics): the tip force F (manifold on outboard arm) solves the three
// moment balances about the free axes, for the parts beyond each joint P_i with axis a_i:
//   a_i · [ Σ_beyond (G_k − P_i) × m_k g + (T − P_i) × F ] = 0,  i = slew, inboard, outboard,
// i.e. (a_i × (T − P_i)) · F = −a_i · Σ_beyond (G_k − P_i) × m_k g (a 3×3 system). Then each
// joint's load (body1 on body2) is minus the loads on everything beyond it:
//   F_i = −(Σ_beyond m_k g + F),  M_i = −(Σ_beyond (G_k − P_i) × m_k g + (T − P_i) × F),
// and the swivel's is (F, 0). In the arm plane with gravity along −ẑ this is the textbook pair:
// the outboard arm's moment about E and the inboard + outboard arms' moment about A give F_x,
// F_z, and F_y = 0 (weights have no moment about the vertical slew axis).
// Sources: the two-link planar inverse kinematics is the textbook one (J. J. Craig,
// Introduction to Robotics, ch. 4); the alarm / disconnection zones of an arm's operating
// envelope follow OCIMF's Design and Construction Specification for Marine Loading Arms (the
// concept only: vendors' limits are not public, the defaults here are assumptions).
// Measured (tests/arms/test_loading_arm.cpp): IK tip on the manifold within 1e-12 of the arm's
// size on four geometries; simulated joint loads (SPOOK, hard joints) against arm_statics
// within 2.3e-12 relative; time beyond a band of a harmonic sway within 3.5e-5 s of the closed
// form over two 10 s periods (output step 0.01 s).
// Envelope: time_beyond() integrates the time a sampled angle spends outside [lo, hi], the
// samples joined linearly (crossings interpolated: O(Δt²) per crossing for a smooth angle).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "mbd/model.hpp"
#include "mbd/pose.hpp"
#include "mbd/simulator.hpp"

namespace abreast::mbd {

/// Which angle: slew ψ, inboard θ1, outboard γ (index into the per-arm triples).
enum ArmAngle { kSlew = 0, kInboard = 1, kOutboard = 2 };
inline constexpr int kArmAngles = 3;
/// "slew", "inboard", "outboard".
const char* arm_angle_name(int angle);

/// Limits of one angle, rad: the alarm band inside the disconnection band.
struct AngleLimits {
  double alarm_lo = 0.0, alarm_hi = 0.0;
  double disconnect_lo = 0.0, disconnect_hi = 0.0;
};

/// The default envelope (rad). Vendor envelopes are not public: these are assumptions
/// (docs/loading_arms.md): slew alarm ±20°, disconnection ±30° about the initial heading;
/// inboard alarm 0…80°, disconnection −10…90° from the vertical; outboard alarm 20…150°,
/// disconnection 10…165° between the arms.
std::array<AngleLimits, kArmAngles> default_arm_envelope();

struct LoadingArmSpec {
  std::string name;
  int base_body = kGround;              ///< the riser stands on it (kGround: the world)
  Vec3 base_point = Vec3::Zero();       ///< riser foot, base body axes about its COG (ground: global)
  int manifold_body = kGround;          ///< the tip connects to it
  Vec3 manifold_point = Vec3::Zero();   ///< manifold body axes about its COG (ground: global)
  double riser_height = 0.0;            ///< H, m
  double inboard_length = 0.0;          ///< L1, m
  double outboard_length = 0.0;         ///< L2, m
  double riser_mass = 0.0, inboard_mass = 0.0, outboard_mass = 0.0;  ///< kg (outboard: coupler included)
  double counterweight_mass = 0.0;      ///< kg, on the inboard arm
  double counterweight_distance = 0.0;  ///< m behind the inboard hinge along the inboard arm
  double pipe_radius = 0.2;             ///< m, for the links' inertia
  std::array<AngleLimits, kArmAngles> envelope = default_arm_envelope();
};

/// An arm's configuration in the global frame.
struct ArmConfiguration {
  bool reachable = false;
  double distance = 0.0;                  ///< D, inboard hinge to manifold point, m
  double horizontal = 0.0;                ///< ρ, m
  double heading = 0.0;                   ///< ψ0, rad, about the base body's z from its x
  std::array<double, kArmAngles> angles{};  ///< slew (0), θ1, γ, rad
  Mat3 frame = Mat3::Identity();          ///< arm frame axes (columns x̂, ŷ, ẑ), global
  Vec3 base, inboard_hinge, elbow, tip;   ///< B, A, E, T, global, m
};

/// The reach |L1 − L2| … L1 + L2 of the arm, m.
std::array<double, 2> arm_reach(const LoadingArmSpec& spec);

/// Inverse kinematics at the bodies' poses (base: c, R of the base body; ground: identity).
/// `reachable` false (and the other fields but distance/horizontal unset) when the manifold is
/// out of reach or straight above the slew axis.
ArmConfiguration solve_arm(const LoadingArmSpec& spec, const Pose& base, const Pose& manifold);

/// An arm placed in a model: its spec, initial configuration, bodies and joints.
struct LoadingArm {
  LoadingArmSpec spec;
  ArmConfiguration initial;
  int riser = -1, inboard = -1, outboard = -1;   ///< body indices
  int slew = -1, inboard_joint = -1, outboard_joint = -1, swivel = -1;  ///< joint indices
  /// Body masses and COGs at t = 0 (global): riser, inboard (counterweight in), outboard.
  std::array<double, 3> mass{};
  std::array<Vec3, 3> cog{};
};

/// Appends the arm's three bodies (NAME_riser, NAME_inboard, NAME_outboard) and four joints
/// (NAME_slew, NAME_inboard, NAME_outboard, NAME_swivel) to `model`, at the inverse
/// kinematics of the bodies' initial poses (and velocities, file header). @throws std::invalid_argument when the arm cannot
/// reach its manifold (call solve_arm first for the numbers).
LoadingArm add_loading_arm(Model& model, const LoadingArmSpec& spec);

/// The arm's angles (slew, inboard, outboard; rad) from the bodies' orientations (ground: identity).
std::array<double, kArmAngles> arm_angles(const LoadingArm& arm, const Mat3& R_base, const Mat3& R_riser,
                                          const Mat3& R_inboard, const Mat3& R_outboard);
/// The same from a simulator's current state.
std::array<double, kArmAngles> arm_angles(const LoadingArm& arm, const Simulator& sim);

/// Hand statics of the arm's weight at its initial configuration (file header): the load of
/// each joint (slew, inboard, outboard, swivel; body1 on body2, global, about the joint point)
/// and the tip force (manifold on outboard arm).
struct ArmStatics {
  std::array<JointLoad, 4> joints;
  Vec3 tip_force = Vec3::Zero();
};
ArmStatics arm_statics(const LoadingArm& arm, const Vec3& gravity);

/// Time a sampled signal x(t) spends outside [lo, hi] (samples joined linearly), s, and the
/// first time it leaves (NaN if never; a sample outside at t[0] gives t[0]). `stride` and
/// `offset` pick x[offset + stride i] for time t[i].
struct TimeBeyond {
  double time = 0.0;
  double first = kNaN;
};
TimeBeyond time_beyond(const std::vector<double>& t, const std::vector<double>& x, std::size_t offset,
                       std::size_t stride, double lo, double hi);

}  // namespace abreast::mbd
