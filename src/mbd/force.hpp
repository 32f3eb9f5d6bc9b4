// The force-element interface of the multibody engine (as Drake's ForceElement): every load
// that is not a constraint — springs, hawsers, fenders, external loads, the generalized linear
// element, later the radiation memory and mooring lines — is a class derived from mbd::Force.
//
// Life cycle. The Model holds prototypes (immutable); the Simulator clones each one, calls
// setup() once with the compiled model at t = 0 (the element converts its anchors to body
// axes and sizes its own state and scratch: nothing is allocated after set-up), then per step
//   add_forces(state_k, f)      generalized force at q_k, v_k, t_k, added into f
//   [rows: evaluate_row / set_row_multiplier for elements written as compliant SPOOK rows]
//   advance(state_{k+1}, h)     the element's own state (e.g. a convolution history)
// An element's state lives in its data members; clone() copies it, so copying the simulator's
// elements copies their state (restarts, ensembles). For checkpoints on disk an element also
// writes that state as plain doubles (save_state) and reads it back (load_state) into an
// element built and set up from the same scenario at t = 0: what setup() derives from the
// state at t = 0 (anchors in body axes, rest lengths, reference poses) is recomputed
// identically and is not saved; what add_forces, advance and set_row_multiplier change is.
//
// Generalized force: body b owns the entries dof_address(b) .. +5 of f =
// [force on the COG (global), moment about the COG (global)], N and N·m.
//
// Energy budget (docs/multibody.md, "Energy and power"): each element reports its potential
// energy V (J), the power of its conservative part P_c = −dV/dt and of the rest P_nc (W, the
// power the element delivers to the bodies: negative for damping, external input for applied
// loads), both at the state given. With E = T + V_gravity + Σ V_e, the equations of motion give
// dE/dt = Σ P_nc (hard joints are workless), which the energy/power test checks.
// Depends on Eigen only.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "mbd/math.hpp"
#include "mbd/pose.hpp"

namespace abreast::mbd {

/// State of one rigid body; velocities global, angular velocity about the COG.
struct BodyState {
  Vec3 position = Vec3::Zero();          ///< COG, global, m
  Quat orientation = Quat::Identity();   ///< body axes → global
  Vec3 velocity = Vec3::Zero();          ///< COG, global, m/s
  Vec3 angular_velocity = Vec3::Zero();  ///< global, rad/s
};

/// A point on a body (or the ground, kGround): given in the global frame at t = 0 (the
/// default), or in the body's own axes relative to its COG (`body_axes`). Ground points are
/// global either way.
struct Anchor {
  int body = kGround;
  Vec3 point = Vec3::Zero();  ///< m
  bool body_axes = false;
};

/// What a force element sees of the system at one instant: time, poses (COG and rotation) and
/// velocities of the bodies. A view (no copies); the ground (kGround = −1) has the identity
/// pose and zero velocity.
class ForceState {
 public:
  ForceState(double time, const std::vector<Pose>& poses, const std::vector<BodyState>& bodies)
      : time_(time), poses_(&poses), bodies_(&bodies) {}
  double time() const { return time_; }  ///< s
  int body_count() const { return static_cast<int>(poses_->size()); }
  const Pose& pose(int b) const { return b < 0 ? ground_pose() : (*poses_)[static_cast<std::size_t>(b)]; }
  /// Global point x of body b's axes-fixed point p_B (m).
  Vec3 point(int b, const Vec3& p_B) const {
    const Pose& P = pose(b);
    return P.c + P.R * p_B;
  }
  const Vec3& velocity(int b) const { return b < 0 ? zero() : (*bodies_)[static_cast<std::size_t>(b)].velocity; }
  const Vec3& angular_velocity(int b) const {
    return b < 0 ? zero() : (*bodies_)[static_cast<std::size_t>(b)].angular_velocity;
  }
  /// [COG velocity; angular velocity] of body b (global; zero for the ground).
  Vec6 generalized_velocity(int b) const {
    Vec6 v;
    v << velocity(b), angular_velocity(b);
    return v;
  }
  /// The generalized velocities of `bodies`, 6 entries each in their order, into v.
  void generalized_velocities(const std::vector<int>& bodies, Eigen::Ref<Eigen::VectorXd> v) const {
    for (std::size_t i = 0; i < bodies.size(); ++i) v.segment<6>(static_cast<Eigen::Index>(6 * i)) = generalized_velocity(bodies[i]);
  }
  /// The anchor in its body's axes (relative to the COG), from this state's pose.
  Vec3 in_body_axes(const Anchor& a) const {
    if (a.body_axes) return a.point;
    const Pose& P = pose(a.body);
    return P.R.transpose() * (a.point - P.c);
  }
  /// The anchor's global position at this state (a global anchor: as given).
  Vec3 global(const Anchor& a) const { return a.body_axes ? point(a.body, a.point) : a.point; }
  /// Velocity of the material point of body b at r_W = x − COG (global), m/s.
  Vec3 point_velocity(int b, const Vec3& r_W) const {
    if (b < 0) return Vec3::Zero();
    const BodyState& s = (*bodies_)[static_cast<std::size_t>(b)];
    return s.velocity + s.angular_velocity.cross(r_W);
  }

 private:
  static const Pose& ground_pose();
  static const Vec3& zero();
  double time_;
  const std::vector<Pose>* poses_;
  const std::vector<BodyState>* bodies_;
};

/// The generalized force vector being assembled, addressed per body (body b's 6 entries start
/// at dof_address[b]). Loads on the ground are dropped.
class GeneralizedForce {
 public:
  GeneralizedForce(Eigen::VectorXd& f, const std::vector<Pose>& poses, const std::vector<int>& dof_address)
      : f_(&f), poses_(&poses), adr_(&dof_address) {}
  /// Force F (N, global) at the global point x (m) of body b.
  void add_force_at(int b, const Vec3& F, const Vec3& x) {
    if (b < 0) return;
    const int a = adr(b);
    f_->segment<3>(a) += F;
    f_->segment<3>(a + 3) += (x - (*poses_)[static_cast<std::size_t>(b)].c).cross(F);
  }
  /// Moment M (N·m, global) on body b.
  void add_moment(int b, const Vec3& M) {
    if (b >= 0) f_->segment<3>(adr(b) + 3) += M;
  }
  /// [force at the COG; moment about the COG] on body b (N, N·m, global).
  void add(int b, const Vec6& w) {
    if (b >= 0) f_->segment<6>(adr(b)) += w;
  }
  /// F (6 entries per body, in the order of `bodies`) on those bodies.
  void add(const std::vector<int>& bodies, const Eigen::VectorXd& F) {
    for (std::size_t i = 0; i < bodies.size(); ++i) add(bodies[i], F.segment<6>(static_cast<Eigen::Index>(6 * i)));
  }

 private:
  int adr(int b) const { return (*adr_)[static_cast<std::size_t>(b)]; }
  Eigen::VectorXd* f_;
  const std::vector<Pose>* poses_;
  const std::vector<int>* adr_;
};

/// A force element written as compliant SPOOK rows (a stiff spring that must not limit h):
/// row i acts between body1 and body2 with stiffness k and relaxation time τ (damping c = kτ).
struct CompliantRow {
  int body1 = -1, body2 = -1;
  double stiffness = 0.0;        ///< N/m (N·m/rad)
  double relaxation_time = 0.0;  ///< s
};

/// Abstract force element. Derived classes take plain values in their constructors (no
/// YAML: io/force_yaml.hpp parses them) and are registered by type name (io/force_yaml.cpp).
class Force {
 public:
  /// @param bodies the bodies it acts on (kGround allowed), for validation and reporting.
  Force(std::string name, std::vector<int> bodies) : name_(std::move(name)), bodies_(std::move(bodies)) {}
  virtual ~Force() = default;
  /// A deep copy, element state included.
  virtual std::unique_ptr<Force> clone() const = 0;
  /// The type name of the scenario file ("spring", "linear", ...).
  virtual std::string type() const = 0;
  const std::string& name() const { return name_; }
  const std::vector<int>& bodies() const { return bodies_; }

  /// Checks the element against a model of n_bodies bodies. @throws std::invalid_argument
  /// naming the element. The default checks the body indices and that they differ.
  virtual void validate(int n_bodies) const;
  /// validate() plus: at least one body, none the ground, none twice (elements over the
  /// bodies' DOFs: linear, hydrodynamic). @throws std::invalid_argument naming the element.
  void validate_distinct_moving_bodies(int n_bodies) const;
  /// Called once with the state at t = 0 and the time step h (s): anchors to body axes, own
  /// state and scratch sized here.
  virtual void setup(const ForceState& /*s0*/, double /*h*/) {}
  /// Adds the element's generalized force at state s into f. Must not allocate.
  virtual void add_forces(const ForceState& s, GeneralizedForce& f) = 0;
  /// Stored energy at state s, J (0 for elements without a potential).
  virtual double potential_energy(const ForceState& /*s*/) const { return 0.0; }
  /// Power of the conservative part, −dV/dt, at state s, W.
  virtual double conservative_power(const ForceState& /*s*/) const { return 0.0; }
  /// Power of the rest (damping ≤ 0, applied loads: input), at state s, W.
  virtual double non_conservative_power(const ForceState& /*s*/) const { return 0.0; }
  /// Advances the element's own state after a step to s (the new state), h in s.
  virtual void advance(const ForceState& /*s*/, double /*h*/) {}
  /// The element's generalized force at state s on each of its bodies() in order (6 entries
  /// per body: force at the COG, moment about it, global), for output by component (the
  /// hydrodynamic elements: excitation, radiation, hydrostatic, drift, viscous), without
  /// changing its state. false: the element does not report it (out untouched).
  virtual bool body_forces(const ForceState& /*s*/, Eigen::Ref<Eigen::VectorXd> /*out*/) const { return false; }
  /// The scalar the output reports as `element_force` (tension, reaction or |F|), N, at the
  /// last add_forces (or the last row solve).
  double magnitude() const { return magnitude_; }

  /// The state the run changes (for checkpoints), appended to `out` as doubles. The default
  /// saves magnitude(); an element with more state overrides both and calls the base first.
  virtual void save_state(std::vector<double>& out) const { out.push_back(magnitude_); }
  /// Reads what save_state wrote from the front of `in` and advances `in` past it, into an
  /// element set up from the same scenario. @throws std::invalid_argument (naming the
  /// element) when `in` is too short or its sizes are not this element's.
  virtual void load_state(std::span<const double>& in) { magnitude_ = take_state(in); }

  /// Compliant SPOOK rows this element is written as (0: it is a plain force).
  virtual int row_count() const { return 0; }
  virtual CompliantRow row(int /*i*/) const { return {}; }
  /// Row i's value g and Jacobian at the poses of s (only poses are read).
  virtual void evaluate_row(int /*i*/, const ForceState& /*s*/, RowKinematics& /*row*/) const {}
  /// The multiplier λ of row i after the solve (N): the element's force is then known.
  virtual void set_row_multiplier(int /*i*/, double /*lambda*/) {}
  /// For an element that condenses dynamics of its own into its rows (a mooring line's
  /// fairlead: the line's block of the step, src/mooring/line.hpp): row i's compliance from
  /// that dynamics, added to Σ, and the velocity term the row equation gains, both for the
  /// step being taken (set by add_forces). The row equation becomes
  /// G v⁺ + (Σ + extra) hλ = −(4/h) Υ g + Υ ġ − δ/h + bias. Default: none.
  virtual void row_step_terms(int /*i*/, double& extra_compliance, double& velocity_bias) const {
    extra_compliance = 0.0;
    velocity_bias = 0.0;
  }
  /// Kinetic energy of masses the element owns (a mooring line's nodes), J; counted in
  /// Simulator::kinetic_energy. Default 0.
  virtual double kinetic_energy() const { return 0.0; }
  /// True when add_forces adds nothing to f and add_forces and advance read the state given
  /// and change only the element's own data (a mooring line: its own block step, its fairlead
  /// through rows). The simulator may then run such elements concurrently with each other
  /// (OpenMP; Simulator::step). Default false.
  virtual bool self_contained() const { return false; }

 protected:
  Force(const Force&) = default;
  Force& operator=(const Force&) = default;
  /// save_state/load_state helpers: n doubles appended / taken from the front of `in`
  /// (std::invalid_argument naming the element when fewer are left).
  static void put_state(std::vector<double>& out, const double* p, std::size_t n) { out.insert(out.end(), p, p + n); }
  double take_state(std::span<const double>& in) const;
  void take_state(std::span<const double>& in, double* p, std::size_t n) const;
  double magnitude_ = 0.0;

 private:
  std::string name_;
  std::vector<int> bodies_;
};

/// An owning list of force elements that copies deeply (clone()): copying it copies the
/// elements' state.
class ForceElements {
 public:
  ForceElements() = default;
  ForceElements(const ForceElements& o) {
    v_.reserve(o.v_.size());
    for (const auto& e : o.v_) v_.push_back(e->clone());
  }
  ForceElements& operator=(const ForceElements& o) {
    if (this != &o) *this = ForceElements(o);
    return *this;
  }
  ForceElements(ForceElements&&) = default;
  ForceElements& operator=(ForceElements&&) = default;
  void push_back(std::unique_ptr<Force> e) { v_.push_back(std::move(e)); }
  std::size_t size() const { return v_.size(); }
  Force* operator[](std::size_t i) const { return v_[i].get(); }

 private:
  std::vector<std::unique_ptr<Force>> v_;
};

}  // namespace abreast::mbd
