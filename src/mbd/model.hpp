// The multibody model (immutable description, docs/design/STYLE.md habit 1): rigid bodies, joints as
// SPOOK constraint rows, force elements and coupled mass blocks. Everything is given in
// the global frame at t = 0; the Simulator converts anchors to body axes at set-up.
// Depends on Eigen only; see docs/multibody.md and docs/design/THEORY.md §3.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "mbd/curve.hpp"
#include "mbd/force.hpp"
#include "mbd/mass_schedule.hpp"
#include "mbd/math.hpp"

namespace abreast::mbd {


/// A rigid body. State at t = 0: centre of gravity, orientation, velocities.
struct Body {
  std::string name;
  double mass = 1.0;                     ///< kg
  Mat3 inertia = Mat3::Identity();       ///< about the COG, body axes, kg·m²
  Vec3 position = Vec3::Zero();          ///< COG, global, m
  Quat orientation = Quat::Identity();   ///< body axes → global (w first)
  Vec3 velocity = Vec3::Zero();          ///< COG velocity, global, m/s
  Vec3 angular_velocity = Vec3::Zero();  ///< global, rad/s
};

enum class JointType { hinge, spherical, fixed, prismatic, distance, point_on_plane };

/// Number of constraint rows of a joint type.
int rows_of(JointType type);
const char* to_string(JointType type);

/// A joint between body1 and body2 (either may be kGround). Its loads are reported as the
/// force and moment that body1 exerts on body2 at the joint point, global frame.
struct Joint {
  std::string name;
  JointType type = JointType::spherical;
  int body1 = kGround, body2 = kGround;
  /// Joint point on body1 and on body2, global at t = 0. Hinge, spherical, fixed and
  /// prismatic use point1 for both (point2 is ignored); distance uses both; point_on_plane:
  /// point1 is on the plane (body1), point2 is the point (body2).
  Vec3 point1 = Vec3::Zero(), point2 = Vec3::Zero();
  /// Body-frame anchors: point1 is in body1's axes (relative to its COG) instead of global at
  /// t = 0; likewise point2 in body2's. A single-point joint takes its one point from point1
  /// (global or, with point1_body, body1 axes) or, when only point2_body is set, from point2
  /// in body2's axes. The axis stays global at t = 0.
  bool point1_body = false, point2_body = false;
  /// Hinge/prismatic axis, or the plane normal of point_on_plane (unit, global at t = 0).
  Vec3 axis = Vec3::UnitZ();
  /// Distance joint length, m; NaN keeps the length at t = 0.
  double length = kNaN;
  /// One-sided row: point_on_plane pushes only (λ ≥ 0), distance pulls only (a rope).
  bool unilateral = false;
  /// Row stiffness (1/compliance), N/m or N·m/rad; infinite = a hard joint.
  double stiffness = kInf;
  /// Relaxation time τ, s; NaN = the stepper's default (a few steps). For a compliant
  /// row, τ = c/k gives the damping c.
  double relaxation_time = kNaN;
};

/// The built-in element kinds a ForceElement describes by value. This list is closed: a new
/// kind of element is a class derived from mbd::Force (force.hpp) placed in Model::elements,
/// not a new entry here (docs/multibody.md, "Adding a force element type").
enum class ForceType { spring, hawser, fender, constant, tabulated };
const char* to_string(ForceType type);

/// A built-in force element described by plain values (converted to its mbd::Force class,
/// forces.hpp, by the Simulator). Points are global at t = 0 and move with their bodies,
/// unless point1_body / point2_body say they are in the body's axes (relative to its COG).
struct ForceElement {
  std::string name;
  ForceType type = ForceType::spring;
  int body1 = kGround, body2 = kGround;
  Vec3 point1 = Vec3::Zero(), point2 = Vec3::Zero();
  bool point1_body = false, point2_body = false;  ///< point given in body1 / body2 axes
  double stiffness = 0.0;      ///< spring, N/m
  double damping = 0.0;        ///< spring, hawser, fender, N·s/m
  double rest_length = kNaN;   ///< spring, hawser: NaN = the length at t = 0, m
  double pretension = kNaN;    ///< hawser: tension at t = 0, N (sets the rest length; NaN: none)
  double preload = kNaN;       ///< fender: reaction at t = 0, N (places the plane; NaN: none)
  Curve curve;                 ///< hawser: elongation → tension; fender: deflection → reaction
  /// Fender: outward normal of the plane on body1 through point1 (unit, global at t = 0);
  /// point2 on body2 is pushed out of the plane.
  Vec3 normal = Vec3::UnitZ();
  /// Spring only: write it as a compliant SPOOK row (stiffness k, relaxation τ = c/k) so
  /// that a stiff spring does not limit the time step.
  bool compliant = false;
  /// constant: force and moment on body1 at point1, global, N and N·m.
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  /// tabulated: force and moment on body1 at point1 against time (linear interpolation,
  /// held constant outside the table).
  std::vector<double> times;
  std::vector<Vec3> forces, moments;
};

/// A symmetric positive-definite block replacing the rigid masses of `bodies` in the step
/// (e.g. M + A∞ of two ships, which couples them). DOF order per body: surge, sway, heave
/// (COG velocity, global) then roll, pitch, yaw (angular velocity, global), bodies in the
/// order listed. Constant in the global frame.
struct MassBlock {
  std::vector<int> bodies;
  Eigen::MatrixXd matrix;  ///< (6 n × 6 n)
};

struct Model {
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);  ///< m/s²
  std::vector<Body> bodies;
  std::vector<Joint> joints;
  std::vector<ForceElement> forces;
  /// Force elements of any type (prototypes: the Simulator clones them, so a Model stays
  /// constant and can be shared). In the simulator's element list they come after `forces`.
  std::vector<std::shared_ptr<const Force>> elements;
  std::vector<MassBlock> mass_blocks;
  /// Time-varying mass properties (mass_schedule.hpp): each body in at most one, and in a
  /// mass block. Empty: every mass is constant (the simulator's arithmetic is then unchanged).
  std::vector<std::shared_ptr<const MassSchedule>> mass_schedules;

  /// Names of all force elements in the simulator's order: `forces`, then `elements`.
  std::vector<std::string> force_element_names() const;

  /// Index of the body with that name, kGround for "ground", -2 if none.
  int body_index(const std::string& name) const;
  /// Checks consistency (indices, unit axes, SPD blocks, finite values).
  /// @throws std::invalid_argument naming the element at fault.
  void validate() const;
};

}  // namespace abreast::mbd
