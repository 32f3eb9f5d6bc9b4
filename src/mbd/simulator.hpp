// The SPOOK time stepper (docs/design/THEORY.md §3; Lacoursière 2007) for rigid bodies, joints and
// force elements. Per step h, with rows g(q) and Jacobian G:
//   [ M  −Gᵀ ; G  Σ ] [ v⁺ ; hλ ] = [ p + h f ; −(4/h) Υ g + Υ ġ ]
// solved through the Schur complement (G M⁻¹ Gᵀ + Σ) hλ = rhs − G v*, v* = M⁻¹(p + h f),
// with a sparse LDLᵀ whose pattern and fill-reducing ordering are fixed at set-up: step()
// allocates nothing. See docs/multibody.md for the equations and the choices made here.
// The Simulator is the compiled model (constant after set-up) plus scratch; everything a step
// changes is in one copyable SimulationData (data(), set_data()). Force elements are
// mbd::Force objects (force.hpp): the model's `forces` (built-in kinds by value) converted at
// set-up, then clones of its `elements`. The model's mass schedules (mass_schedule.hpp:
// mass that changes with time, e.g. a cargo transfer) are the one documented exception to a
// constant compiled model: evaluated after every step (and at set-up and set_data) at the
// data's time, they rebuild the mass block they touch — a function of time alone, so a
// checkpoint needs nothing more; without one the step's arithmetic is unchanged.
// Elements that are self-contained (Force::self_contained: the mooring lines) may run as an
// OpenMP loop (StepOptions::concurrent_elements, off by default), bit for bit the serial run;
// a StepProfile attached (set_profile) gets the step's phases' wall times (benchmarks).
#pragma once

#include <memory>
#include <span>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/Dense>

#include "mbd/constraints.hpp"
#include "mbd/force.hpp"
#include "mbd/model.hpp"

namespace abreast::mbd {

struct StepOptions {
  double time_step = 1e-3;  ///< h, s
  /// Relaxation time of rows without their own, in steps: τ = relaxation_steps · h.
  double relaxation_steps = 2.0;
  /// Second-order corrections to the stabilisation term (docs/multibody.md): ġ is the
  /// mean of G_k v_k and G_{k−1} v_k, and the predicted curvature defect
  /// δ = g(q_k ⊕ h v_k) − g_k − h G_k v_k is fed forward as −δ/h. Plain SPOOK (false)
  /// leaves a steady violation ≈ h² v² (1 + 2d) / (4 L) on a path of radius L; with the
  /// corrections it falls to O(h³) and the constraint impulse stays workless.
  bool second_order_correction = true;
  /// With the correction: predict δ a second time with the v⁺ of a first solve (one more
  /// back-substitution with the same factorisation), for O(h⁴) drift on fast chains.
  bool refine_prediction = true;
  /// Active-set passes for one-sided rows: rows whose λ has the wrong sign are released,
  /// released rows that would be violated are re-activated (simulator.cpp); a step that has
  /// not settled after this many solves keeps the last one and counts in
  /// SimulationData::active_set_failures.
  int max_active_set_iterations = 16;
  /// Run the self-contained force elements (Force::self_contained: the mooring lines) of a
  /// step concurrently, OpenMP over the elements; the results are bit for bit the serial
  /// ones. Off by default: on the shared 2-core machine (load average 8) the reference job's
  /// step took 5.6-7.7 ms (wall) with 2 threads against 0.61 ms serial (docs/performance.md).
  bool concurrent_elements = false;
};

/// Load that body1 exerts on body2 at the joint point, global frame.
struct JointLoad {
  Vec3 force = Vec3::Zero();   ///< N
  Vec3 moment = Vec3::Zero();  ///< N·m, about `point`
  Vec3 point = Vec3::Zero();   ///< the joint point (on body2, or body1 when body2 is ground), m
};

/// Everything a step changes, apart from the compiled model (as MuJoCo keeps mjData beside
/// mjModel): body states, angular momenta, time, the force elements with their own state, and
/// the rows' memory of the last step. Copy it to save a run (or save_data for a file);
/// Simulator::set_data puts it back,
/// and the run then continues bit for bit as if it had never been interrupted (restarts,
/// ensembles of sea-state seeds from one state).
struct SimulationData {
  double time = 0.0;                    ///< s
  long steps = 0;                       ///< steps taken
  std::vector<BodyState> bodies;        ///< per body
  std::vector<Vec3> angular_momentum;   ///< world-frame L about the COG per body, kg·m²/s (rigid bodies)
  ForceElements elements;               ///< the simulator's force elements, their state included
  std::vector<double> row_gdot;         ///< per row: G_k v_{k+1} of the last step (the stabilisation's memory)
  std::vector<double> row_lambda;       ///< per row: λ of the last step (N or N·m)
  std::vector<RowKinematics> row_kin;   ///< per row: g and Jacobian at q_k of the last step (joint loads)
  std::vector<Pose> step_poses;         ///< per body: pose at q_k of the last step (joint loads)
  int active_set_passes = 0;            ///< solves the last step's active set took (0: no rows)
  long active_set_failures = 0;         ///< steps whose active set had not settled after max_active_set_iterations
};

/// The data as a flat vector of doubles (checkpoints on disk; every value bit for bit): a
/// format tag, time, steps, the body, row and element counts; per body its state (position,
/// quaternion w x y z, velocity, angular velocity) and angular momentum; per row ġ, λ and its
/// kinematics (g, j1, j2); per body the step pose (c, R column by column); per element the
/// length of its state, then the state (Force::save_state).
std::vector<double> save_data(const SimulationData& data);
/// Reads what save_data wrote into `data`, which must be the data() of a simulator of the
/// same model (its elements, set up at t = 0, read their own state: Force::load_state);
/// then Simulator::set_data(data) continues the run. @throws std::invalid_argument when the
/// tag, the counts or an element's state length are not this model's.
void load_data(std::span<const double> flat, SimulationData& data);

/// Wall time of the phases of Simulator::step, summed over the steps taken while it is attached
/// (Simulator::set_profile; bench/bench_offloading.cpp). Not attached (the default), a step
/// reads no clock: one test of a null pointer per phase.
struct StepProfile {
  double forces = 0.0;      ///< s: gravity, gyroscopic terms, every element's add_forces, v* = M⁻¹(p + h f)
  double rows = 0.0;        ///< s: the rows' g and G (evaluate_row), M⁻¹Gᵀ and right-hand sides
  double solve = 0.0;       ///< s: the first Schur fill, LDLᵀ factorisation and solve
  double active_set = 0.0;  ///< s: the active-set checks and every further fill/factorise/solve
  double refine = 0.0;      ///< s: the second prediction of the curvature defect and its solve
  double finish = 0.0;      ///< s: multipliers to velocities, integration, every element's advance
  long steps = 0;
};

class Simulator {
 public:
  /// Validates the model (std::invalid_argument) and sets up every buffer, the KKT
  /// pattern and its symbolic factorisation.
  Simulator(Model model, StepOptions options = {});

  /// Advances by one step h. No heap allocation.
  void step();
  /// Attaches a profile that step() adds its phases' wall times to (nullptr: none).
  void set_profile(StepProfile* p) { profile_ = p; }

  double time() const { return data_.time; }
  double time_step() const { return options_.time_step; }
  const Model& model() const { return model_; }
  const std::vector<BodyState>& state() const { return data_.bodies; }
  /// The run's data (a copy of it is a snapshot of the run).
  const SimulationData& data() const { return data_; }
  /// Continues from `data` (from data() of a simulator of the same model and options).
  /// @throws std::invalid_argument when its sizes or element types do not match.
  void set_data(const SimulationData& data);
  /// Length of the velocity/force vectors (Σ DOFs of the bodies).
  int dof_count() const { return static_cast<int>(f_.size()); }
  int row_count() const { return static_cast<int>(rows_.size()); }
  /// Solves the last step's active set took, and the steps so far whose active set had not
  /// settled within StepOptions::max_active_set_iterations.
  int active_set_passes() const { return data_.active_set_passes; }
  long active_set_failures() const { return data_.active_set_failures; }

  /// World-frame angular momentum of body b about its COG, kg·m²/s (rigid bodies only).
  Vec3 angular_momentum(int b) const;
  /// Load of joint j from the multipliers of the last step (zero before the first step).
  JointLoad joint_load(int j) const;
  /// Number of force elements: the model's `forces`, then its `elements`.
  int element_count() const { return static_cast<int>(data_.elements.size()); }
  /// Force element f (the simulator's own copy, with its state).
  const Force& element(int f) const { return *data_.elements[static_cast<std::size_t>(f)]; }
  /// Force element f at the last step: tension (spring, hawser) or reaction (fender), N.
  double element_force(int f) const { return data_.elements[static_cast<std::size_t>(f)]->magnitude(); }
  /// Element f at the current state: stored energy (J), power of its conservative part
  /// (−dV/dt) and of the rest (W, delivered to the bodies). See force.hpp.
  double element_potential_energy(int f) const;
  double element_conservative_power(int f) const;
  double element_non_conservative_power(int f) const;
  /// Element f's force on each of its bodies at the current state (Force::body_forces; 6
  /// entries per body); false when the element does not report it.
  bool element_body_forces(int f, Eigen::Ref<Eigen::VectorXd> out) const;
  /// First velocity/force entry of body b (its DOFs follow: 6 for a rigid body, [v; ω]).
  int dof_address(int b) const { return dof_address_[static_cast<std::size_t>(b)]; }
  /// Multiplier λ of each row of joint j at the last step (N or N·m).
  double row_multiplier(int j, int i) const;

  /// Body b's mass properties at the current time (mass_schedule.hpp; a body without a
  /// schedule: its model mass and inertia, centre at its reference point).
  const BodyMassProperties& mass_properties(int b) const { return props_[static_cast<std::size_t>(b)]; }
  /// Whether body b follows a mass schedule.
  bool has_mass_schedule(int b) const { return scheduled_[static_cast<std::size_t>(b)] != 0; }

  /// ½ vᵀ M v over all bodies (coupled blocks included) and the masses force elements own
  /// (Force::kinetic_energy: mooring lines), J.
  double kinetic_energy() const;
  /// Gravity plus the energy stored in the force elements (Σ potential_energy), J.
  double potential_energy() const;
  /// max |g| over the hard bilateral joint rows at the current state (m or rad);
  /// one-sided rows count only when violated.
  double constraint_violation() const;

 private:
  struct Group {                // bodies sharing one mass matrix
    std::vector<int> bodies;
    bool coupled = false;       // a MassBlock (constant) or one rigid body (recomputed)
    int block = -1;             // its MassBlock
    bool scheduled = false;     // a body of it follows a mass schedule: M, Minv rebuilt at each step
    Eigen::LDLT<Eigen::MatrixXd> factor;  // of M (scheduled groups)
    Eigen::MatrixXd identity;   // (6n × 6n), the right-hand side giving Minv
    Eigen::MatrixXd M, Minv;    // (6n × 6n)
    Eigen::VectorXd p, rhs, v;  // scratch (6n)
  };
  struct Row {
    int body[2] = {kGround, kGround};
    int joint = -1, force = -1;   // owner
    int force_row = 0;            // row index within the force element
    RowKinematics kin;            // g at q_k, Jacobian at the chosen pose
    double sigma = 0.0, upsilon = 1.0, a = 0.0;
    double sigma_step = 0.0;       // the element's extra compliance this step (Force::row_step_terms)
    double lo = -kInf, hi = kInf;  // bounds on λ
    double gdot = 0.0;             // G_{k−1} v_k (after a step: G_k v_{k+1})
    double g_pred = 0.0;           // g at the predicted pose
    double defect = 0.0;           // predicted curvature defect δ
    double lambda = 0.0;
    double b0 = 0.0;               // the row's right-hand side in the Schur form (before masking)
    bool active = true;
    int n_slots = 0;
    int slot_group[2] = {-1, -1};
    int slot_w[2] = {0, 0};        // offsets in w_
    int pos = 0;                   // index in the (permuted) Schur matrix
    int diag_value = 0;            // index of S(pos, pos) in S_.valuePtr()
  };
  struct Contribution {            // S(r, s) += J_s[k] · w_r[w_offset..+6]
    int value, w_offset, s, k;
    int r;
  };
  using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
  // SimplicialLDLT whose factorize skips the temporary copy (natural ordering, upper
  // storage): the fill-reducing permutation is applied by us to the row positions.
  class Ldlt : public Eigen::SimplicialLDLT<SparseMatrix, Eigen::Upper, Eigen::NaturalOrdering<int>> {
   public:
    void factorize_in_place(const SparseMatrix& a) { this->factorize_preordered<true>(a); }
  };

  void build_rows();
  void build_pattern();
  void update_poses(const std::vector<BodyState>& s, std::vector<Pose>& poses) const;
  void evaluate_rows(const std::vector<Pose>& poses, const std::vector<Quat>& quats, bool predicted);
  void accumulate_forces();
  void fill_schur();
  void integrate(double h);
  void save_rows();
  void refine_prediction(double h);
  void add_row_velocities(Eigen::VectorXd& v) const;  // v += M⁻¹Gᵀμ over the active rows
  const Pose& pose_of(const std::vector<Pose>& poses, int b) const;
  const Quat& quat_of(const std::vector<Quat>& quats, int b) const;
  ForceState current_state() const;  // at state_, poses in scratch_poses_
  void sort_elements();               // serial_elements_, concurrent_elements_ from data_.elements
  // fn(element) over the self-contained elements, concurrently (OpenMP) when there are two or
  // more and more than one thread; an exception is rethrown after the loop (the lowest
  // element's, as the serial order would have thrown first).
  template <class Fn>
  void for_concurrent_elements(const Fn& fn);
  void apply_mass_schedules();       // props_, M and Minv of the scheduled groups at data_.time

  Model model_;
  StepOptions options_;
  SimulationData data_;
  std::vector<Mat3> inertia_inv_B_;  // body axes
  std::vector<BodyMassProperties> props_;  // per body, at data_.time
  std::vector<int> scheduled_;       // per body: follows a mass schedule
  std::vector<std::vector<BodyMassProperties>> schedule_out_;  // per schedule, scratch
  std::vector<int> body_group_, body_local_;
  std::vector<Group> groups_;
  std::vector<JointAnchors> anchors_;
  std::vector<int> dof_address_;     // first entry of body b in f_, vstar_, vplus_
  std::vector<int> serial_elements_, concurrent_elements_;  // Force::self_contained() false / true
  std::vector<int> joint_first_row_;
  std::vector<Row> rows_;
  std::vector<Contribution> contributions_;
  Eigen::VectorXd w_;                // M⁻¹ Gᵀ per row slot
  Eigen::VectorXd f_;                // (6 nb) force, torque about the COG
  Eigen::VectorXd impulse_;          // (6 nb) Gᵀ hλ
  Eigen::VectorXd vstar_, vplus_;    // (6 nb)
  Eigen::VectorXd dv_;               // (6 nb) M⁻¹Gᵀμ of the active rows (active-set check)
  Eigen::VectorXd b_, mu_;           // (rows), in Schur positions
  std::vector<Pose> pose_k_, pose_p_;  // at q_k and at the predicted q_k ⊕ h v_k
  std::vector<Quat> quat_k_, quat_p_;
  std::vector<BodyState> predicted_;
  mutable std::vector<RowKinematics> scratch_rows_;
  mutable std::vector<Pose> scratch_poses_;
  SparseMatrix S_;
  Ldlt ldlt_;
  Pose ground_pose_;
  Quat ground_quat_ = Quat::Identity();
  StepProfile* profile_ = nullptr;
};

}  // namespace abreast::mbd
