// A mooring line of ANCF cable elements (ancf.hpp) inside the SPOOK step of the multibody engine
// (docs/theory_mooring.md; Lee, Roh, Ham & Ku 2018, Ocean Eng. 163:555–569; Lacoursière 2007).
//
// The line's nodes carry r and r′ (6 coordinates each, no quaternion). Per step h the line writes
// its part of the SPOOK saddle system
//   [ M  −Gᵀ ; G  Σ ] [ v⁺ ; hλ ] = [ M v + h f ; −(4/h) Υ g + Υ G v − δ/h ]
// with these rows, each with its stiffness k (Σ = 4/(h² k (1 + 4d)), Υ = 1/(1 + 4d), d = τ/h):
//   axial strain ε = ½(r′·r′ − 1) at 2 Gauss points per element, k = EA w_q L (τ: the structural
//     damping time c/EA, or the stepper's relaxation when none);
//   curvature κ (3 components) at the same points, k = EI w_q L, when EI > 0;
//   seabed contact at every node and at points inside the elements (LineSpec::contact_points):
//     n·(r(ξ) − p) ≥ 0 (one-sided) with k = k_bed d ℓ (Pa/m times diameter times the point's
//     share of length ℓ), and at a node in contact the slope n·r′ = 0, k = k_bed d ℓ³/12;
//   δ is the predicted curvature defect g(e + h v) − g − h G v (second order, as the engine's rows).
// All of these act on the line's own coordinates only, and are compliant (Σ > 0): their
// multipliers are eliminated exactly, hλ = Σ⁻¹ (rhs − G v⁺), which leaves the band matrix
// M + Gᵀ Σ⁻¹ G (+ h D for drag and friction, linearised implicitly), block tridiagonal, factored
// by a block-tridiagonal Cholesky (block_tridiagonal.hpp). The anchor (and a fairlead on the ground) prescribe the end node's position;
// a fairlead on a body is three hard rows between the body point and the end node, solved in the
// engine's Schur system with the rigid bodies: the line condenses its block into the rows'
// compliance C = P (M + GᵀΣ⁻¹G)⁻¹ Pᵀ (rows along C's eigenvectors, so the rows stay diagonal) and a
// velocity bias (Force::row_step_terms), exact for the step's linear system. C is the fairlead
// node's block of the inverse, read from the factor (BlockTridiagonalSpd::inverse_last_block),
// and the rows' impulse comes back as one solve with a right-hand side on that node only.
// Every row's gradient is w ⊗ u (Hermite weights w of r, r′ at a point; u the direction: r′ for
// the axial strain, the bed normal for contact), so the element's 12 × 12 block is assembled as
// 4 × 4 weight patterns times 3 × 3 matrices, lower blocks only (bending rows: their full
// gradient). The reference job's step: docs/performance.md.
// Loads: gravity less buoyancy, Morison drag on the velocity relative to the current (normal and
// axial Cd), added mass (normal and axial Ca), Coulomb friction on the bed (axial and lateral μ,
// regularised below a slip speed, with the last step's contact force).
// Depends on Eigen and mbd.
#pragma once

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "mbd/force.hpp"
#include "mooring/ancf.hpp"
#include "mooring/block_tridiagonal.hpp"
#include "mooring/catenary.hpp"

namespace abreast::mooring {

using mbd::Vec3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A line type (a row of the scenario's `line_types`). Diameter: the hydrodynamic diameter of
/// drag, added mass and buoyancy (for chain, the volume-equivalent diameter as the user gives it).
struct LineType {
  std::string name;
  double diameter = 0.0;          ///< m
  double mass_per_length = 0.0;   ///< kg/m (in air)
  double EA = 0.0;                ///< N
  double EI = 0.0;                ///< N·m² (0: no bending stiffness)
  double Cd = 0.0, Cd_axial = 0.0;  ///< drag coefficients, normal (on d) and axial (on π d)
  double Ca = 0.0, Ca_axial = 0.0;  ///< added-mass coefficients (on ρ π d²/4)
  double mbl = kNaN;              ///< minimum breaking load, N (reporting)
  double damping_time = 0.0;      ///< structural damping c/EA (and c_b/EI), s; 0: the stepper's relaxation
};

struct Segment {
  LineType type;
  double length = 0.0;  ///< unstretched, m
  int elements = 10;
};

/// A point mass at a node (a clump weight: submerged weight > 0; a buoy: < 0).
struct Clump {
  int node = 0;               ///< index along the line, 0 at the anchor
  double mass = 0.0;          ///< kg (with its added mass)
  double submerged_weight = 0.0;  ///< N, downward positive
};

/// A plane seabed through `point` with upward unit normal `normal`.
struct Seabed {
  bool present = true;
  Vec3 point = Vec3(0.0, 0.0, -50.0);
  Vec3 normal = Vec3::UnitZ();
  double stiffness = 1e5;    ///< Pa/m (per unit contact area)
  double damping = 0.0;      ///< Pa·s/m; 0: the stepper's relaxation
  double friction = 0.0;     ///< Coulomb μ, lateral
  double friction_axial = kNaN;  ///< axial μ (NaN: = friction)
  double slip_speed = 1e-3;  ///< m/s, below which friction is viscous (regularisation)
};

/// A current profile: velocity (global, m/s) against z, linear between rows, held beyond.
struct Current {
  std::vector<double> z;
  std::vector<Vec3> velocity;
  Vec3 at(double zz) const;
};

struct LineSpec {
  std::string name;
  std::vector<Segment> segments;
  Vec3 anchor = Vec3::Zero();  ///< global, m
  mbd::Anchor fairlead;        ///< a body point (body axes or global at t = 0) or the ground
  /// A fairlead on the ground may move harmonically: displacement A sin(2π t / T) (T > 0).
  Vec3 fairlead_amplitude = Vec3::Zero();
  double fairlead_period = 0.0;
  /// ... plus a constant velocity (m/s): displacement v t.
  Vec3 fairlead_velocity = Vec3::Zero();
  /// End conditions: the anchor holds the end node's position (pinned), or also its gradient
  /// (clamped: a cantilever), or nothing (free: a line dragged along the bed by its fairlead);
  /// a free fairlead end (a cantilever's tip; only on the ground).
  bool anchor_clamped = false, anchor_free = false, fairlead_free = false;
  std::vector<Clump> clumps;
  Seabed seabed;
  Current current;
  double rho = 1025.0, g = 9.81;
  /// Initial node positions and gradients (anchor first); empty: the elastic catenary between
  /// anchor and fairlead (catenary.hpp), or a straight line when the line is taut.
  std::vector<Vec3> initial_position, initial_gradient;
  /// Relaxation of rows without their own damping, in steps (as mbd::StepOptions).
  double relaxation_steps = 2.0;
  int max_contact_passes = 8;
  /// Geometric stiffness in the step matrix: θ h² |λ| ∂²ε/∂e² of every axial row in tension,
  /// with λ from the last step (Tournier, Nesme, Gilles & Faure 2015, ACM TOG 34(4):132). The
  /// rows' directions are otherwise those of q_k, which makes the tension's transverse
  /// stiffness explicit: stable only while h²ω² < 4 for the element's highest transverse mode
  /// ω² = c T/(μ ℓ²). θ is 0 while h²ω² ≤ 2 (no numerical damping) and rises to ½ beyond
  /// (stable at any h, at the price of damping those modes, ζ ≈ θ h ω / 2).
  bool geometric_stiffness = true;
  /// Gauss points per element of the axial (and bending) rows: 2, 3 or 4. With 3 or 4 the stiff
  /// axial rows over-constrain the cubic element (locking): the fairlead tension is still right
  /// but the element tensions alternate near the touchdown point (docs/theory_mooring.md §2).
  int axial_points = 2;
  /// Seabed contact points per element: its first node and contact_points − 1 equally spaced
  /// points inside (and the line's last node): 1 is nodal contact only.
  int contact_points = 3;

  /// Checks the values. @throws std::invalid_argument naming the line and what is wrong.
  void validate() const;
  int element_count() const;
  double length() const;
};

/// Submerged weight per unit length of a line type in water of density rho, (μ − ρ π d²/4) g,
/// N/m (the diameter is the buoyancy's, as LineType says).
double submerged_weight(const LineType& t, double rho, double g);

/// The uniform line the statics use for a line of several segments: its length, the
/// length-weighted submerged weight, the softest EA (the catenary start, anchor_for_pretension).
CatenaryLine equivalent_catenary(const LineSpec& spec);

/// The anchor position that gives the line the fairlead tension T (N) at rest, the fairlead at
/// x_F: on the bearing from the fairlead to spec.anchor, at spec.anchor's height, at the span
/// the elastic catenary of equivalent_catenary() asks for (span_for_tension). A flat seabed
/// through the anchor is assumed. @throws std::invalid_argument (naming the line) when no span
/// gives T or the anchor is straight below the fairlead.
Vec3 anchor_for_pretension(const LineSpec& spec, const Vec3& x_F, double T);

/// What the line reports after each step.
struct LineOutput {
  std::vector<double> element_tension;  ///< per element, mean axial force of its Gauss points, N
  Vec3 fairlead_force = Vec3::Zero();   ///< force the line exerts on its fairlead, N
  Vec3 anchor_force = Vec3::Zero();     ///< force the line exerts on its anchor, N
  int grounded_nodes = 0;
  double bed_force = 0.0;                ///< total normal force of the bed on the line, N
  double grounded_length = 0.0;          ///< unstretched length of elements with both nodes on the bed, m
  double touchdown = kNaN;               ///< MooringLine::touchdown() after the step, m
  int contact_passes = 0;
  long contact_failures = 0;             ///< steps whose contact set had not settled
};

class MooringLine final : public mbd::Force {
 public:
  explicit MooringLine(LineSpec spec);
  std::unique_ptr<mbd::Force> clone() const override { return std::make_unique<MooringLine>(*this); }
  std::string type() const override { return "mooring_line"; }
  void validate(int n_bodies) const override;
  void setup(const mbd::ForceState& s0, double h) override;
  void add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) override;
  void advance(const mbd::ForceState& s, double h) override;
  double potential_energy(const mbd::ForceState& s) const override;
  double conservative_power(const mbd::ForceState& s) const override;
  double non_conservative_power(const mbd::ForceState& s) const override;
  double kinetic_energy() const override;
  /// The fairlead acts through rows only; the line's step touches its own data.
  bool self_contained() const override { return true; }
  int row_count() const override { return attached_ ? 3 : 0; }
  mbd::CompliantRow row(int i) const override;
  void evaluate_row(int i, const mbd::ForceState& s, mbd::RowKinematics& row) const override;
  void row_step_terms(int i, double& extra_compliance, double& velocity_bias) const override;
  void set_row_multiplier(int i, double lambda) override;
  void save_state(std::vector<double>& out) const override;
  void load_state(std::span<const double>& in) override;

  const LineSpec& spec() const { return spec_; }
  int node_count() const { return static_cast<int>(q_.size() / 6); }
  Vec3 node_position(int n) const { return q_.segment<3>(6 * n); }
  Vec3 node_gradient(int n) const { return q_.segment<3>(6 * n + 3); }
  Vec3 node_velocity(int n) const { return v_.segment<3>(6 * n); }
  /// Arc length (unstretched) of node n from the anchor, m.
  double node_arc_length(int n) const { return arc_[static_cast<std::size_t>(n)]; }
  const Eigen::VectorXd& coordinates() const { return q_; }
  const Eigen::VectorXd& velocities() const { return v_; }
  /// Sets coordinates and velocities (e.g. after a static solve); sizes must match.
  void set_coordinates(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  const LineOutput& output() const { return out_; }
  /// Arc length (unstretched, from the anchor) of the touchdown point, from the loads: the
  /// length from the anchor whose submerged weight equals the bed's normal force plus the
  /// anchor's normal reaction (exact for a line at rest on a flat bed, where it is Jonkman's
  /// L_B = L − V_F/w; an estimate while it moves). NaN when nothing rests on the bed; the
  /// geometric estimate when the anchor is off the bed.
  double touchdown() const;
  /// The last point from the anchor at or below the bed (bisection on the elements' cubic
  /// shape, to 1e-6 of an element). A cubic element cannot be flat and then curved, so this
  /// lands within an element of the true point.
  double touchdown_geometric() const;
  /// The seabed contact points: where they are, whether they touch, the bed's force on them
  /// (last step) and the rows' stiffness.
  struct Contact {
    double arc = 0.0;        ///< unstretched arc length from the anchor, m
    bool active = false;
    double force = 0.0;      ///< N
    double stiffness = 0.0;  ///< N/m
    double height = 0.0;     ///< above the bed now, m (negative: penetration)
    int node = -1;           ///< the node it sits on (−1: inside an element)
  };
  std::vector<Contact> contacts() const;
  /// Height above the bed (m) at unstretched arc length s.
  double height_above_bed(double s) const;
  /// Position and tension at arc length s (m, N): interpolated on the element's shape; the
  /// tension EA ε |r′| at that point.
  Vec3 position_at(double s) const;
  /// Tension at the fairlead and at the anchor (magnitudes of the end forces), N.
  double fairlead_tension() const { return out_.fairlead_force.norm(); }
  double anchor_tension() const { return out_.anchor_force.norm(); }
  /// Elastic energy (axial, bending, seabed) and the potential of gravity less buoyancy at
  /// coordinates q (J; gravity's zero at q = 0).
  double elastic_energy(const Eigen::VectorXd& q) const;
  double gravity_energy(const Eigen::VectorXd& q) const;
  /// Settles the line to static equilibrium with its ends held where they are: implicit steps
  /// of h with mass-proportional damping α = 2√(g/L) (about the line's pendulum frequency),
  /// until the largest node speed has stayed below `speed_tolerance` (m/s) for 1/α seconds, or
  /// `max_time` (s) has passed. Returns the time it took (s); the velocities are zero afterwards.
  double settle(double h, double max_time, double speed_tolerance);

 private:
  struct Element {
    int first = 0;   // first coordinate (6 × node index)
    double L = 0.0;  // unstretched length
    int type = 0;    // index in types_
  };
  struct Row {       // a compliant row over one element's (or node's) coordinates
    int offset = 0, width = 12;  // coordinates [offset, offset + width)
    double k = 0.0, sigma = 0.0, upsilon = 1.0, a = 0.0;
    double inv_sigma = 0.0;  // 1 / sigma
    double stretch = 1.0;    // |r′| of an axial row at the last assembly (its q_k)
    double g = 0.0, rhs = 0.0, mu = 0.0;
    double lambda = 0.0;  // λ of the last step, N (the geometric stiffness)
    ancf::Vec12 grad = ancf::Vec12::Zero();
  };
  void assemble(double h, double t_next, bool with_ends);
  void solve_free(double h, double t_next);
  void apply_fairlead_impulse();  // v⁺ = v* − M̃⁻¹ Pᵀ U μ
  bool update_contacts(bool engage);
  Vec3 fairlead_target(double t) const;
  // Multipliers, tensions, contact forces and reactions from v⁺, then q += h v⁺. rows_solved:
  // the engine solved the fairlead rows (false in the settle, which holds the fairlead).
  void finish_step(double h, bool rows_solved);

  LineSpec spec_;
  std::vector<LineType> types_;
  std::vector<Element> elements_;
  std::vector<double> arc_, node_length_;
  ancf::Quadrature quad_;
  Eigen::VectorXd q_, v_;           // coordinates and velocities (6 per node)
  Eigen::VectorXd f_grav_;          // gravity less buoyancy, generalized (constant)
  Eigen::VectorXd m_const_diag_;    // clump masses on position coordinates
  std::vector<Row> axial_, bending_, bed_, slope_;
  struct ContactPoint {
    int offset = 0;      // the element's first coordinate
    double xi = 0.0;     // where on the element
    int node = -1;       // the node it sits on (−1: inside the element)
    int slope = -1;      // the node's slope row in slope_
    double arc = 0.0;    // unstretched arc length from the anchor, m
    bool held = false;   // its coordinates are prescribed (anchor, ground fairlead)
    bool active = false;
    double force = 0.0;  // last normal force, N (friction)
  };
  std::vector<ContactPoint> points_;  // parallel to bed_
  BlockTridiagonalSpd mass_, A_;              // constant consistent mass; the step matrix
  Eigen::VectorXd rhs_;             // the step's right-hand side, then v*
  Eigen::VectorXd vstar_, vplus_;
  Eigen::VectorXd dv_;              // M̃⁻¹ Pᵀ U μ: the fairlead impulse's velocities
  mutable Eigen::VectorXd scratch_;
  std::vector<int> fixed_;          // prescribed coordinates
  Eigen::VectorXd fixed_value_;     // their velocities this step
  Eigen::MatrixXd fixed_rows_;      // (n × fixed) columns of the step matrix before elimination (reactions)
  Eigen::VectorXd rhs_before_;      // the step's right-hand side before elimination
  double h_ = 0.0;
  bool attached_ = false;           // fairlead on a body
  Vec3 fairlead_B_ = Vec3::Zero();  // fairlead in body axes
  Vec3 fairlead0_ = Vec3::Zero();   // ground fairlead at t = 0
  Eigen::Matrix3d U_ = Eigen::Matrix3d::Identity();  // fairlead row directions (columns)
  Vec3 c_ = Vec3::Zero();           // the line's compliance along them
  Vec3 mu_ = Vec3::Zero();          // fairlead impulses of the step
  Vec3 bias_ = Vec3::Zero();
  double relax_a_ = 0.0, relax_upsilon_ = 1.0;
  double transverse_eigen_ = 0.0;
  double settle_alpha_ = 0.0;       // mass-proportional damping during settle(), 1/s   // see assemble(): the geometric stiffness's share
  LineOutput out_;
};

}  // namespace abreast::mooring
