// Frequency-domain boundary-element solver for N interacting floating bodies in deep
// water or water of finite depth (docs/design/THEORY.md §1; docs/theory_bem.md, §11 for finite depth): at each wave frequency ω it assembles the
// influence matrices once, LU-factors once, and solves every radiation problem (one per
// active DOF of every body) and one diffraction problem per heading together.
//
// Conventions (docs/design/ARCHITECTURE.md): Re{X e^{−iωt}}; heading β = direction of propagation
// from +x towards +y; unit incident amplitude; DOFs per body surge, sway, heave, roll,
// pitch, yaw about the body's reference point; A, B 6N×6N in body order with the force
// on DOF i (row) due to motion of DOF j (column): F_i = (ω² A_ij + iω B_ij) ξ_j.
// Depends on: mesh, green, waves; LAPACK/BLAS (OpenBLAS) and OpenMP in the implementation.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mesh/mesh.hpp"

namespace abreast::bem {

/// One floating body as the solver sees it.
struct Body {
  std::string name;
  mesh::Mesh mesh;                  ///< wetted hull in the GLOBAL frame, normals into the fluid
  Eigen::Vector3d reference_point;  ///< global, m: the point the rotations are about
  /// Active DOFs (surge, sway, heave, roll, pitch, yaw); an inactive DOF has no radiation
  /// problem (its rows/columns of A and B are zero), a body with none still diffracts.
  std::array<bool, 6> dofs{true, true, true, true, true, true};
  /// Optional interior waterplane lid (irregular-frequency removal) given by the user: panels
  /// on z = 0 covering the waterplane, GLOBAL frame. Empty: meshed from the waterline when
  /// SolverOptions::irregular_frequency_lid is on (mesh/lid.hpp).
  mesh::Mesh lid;
};

struct Environment {
  double rho = 1000.0;                                    ///< kg/m³
  double g = 9.81;                                        ///< m/s²
  double depth = std::numeric_limits<double>::infinity();  ///< m (inf: deep water)
};

enum class Formulation { source, direct };
enum class Precision { double_precision, single_precision };

/// How the dense system of each frequency is solved (docs/design/INTERFACES.md `solver:`;
/// bem/fast_solve.hpp has the equations and the measured errors). Every path gives the
/// dense double solution to `tolerance`; the fast paths need precision: double.
enum class SolveMethod {
  dense,  ///< LU of the double matrix (zgetrf), the reference
  mixed,  ///< LU in single precision (cgetrf), iterative refinement with the double matrix
  reuse,  ///< GMRES on all right-hand sides, preconditioned by the single-precision LU of a
          ///< previous frequency; refactored when the iterations exceed refactor_iterations
};
struct LinearSolverOptions {
  SolveMethod method = SolveMethod::dense;
  /// Target relative accuracy: the fast paths iterate until every column's relative
  /// residual ‖b − A x‖₂/‖b‖₂ (double A) is ≤ tolerance/10 (mixed) or 0.3 tolerance (reuse). Measured:
  /// A, B, F within it of the dense double solve (tests/bem/test_bem_fast_solve.cpp).
  double tolerance = 1e-6;
  /// Refinement steps (mixed) or GMRES iterations per attempt (reuse) before the fallback.
  int max_iterations = 30;
  /// reuse: a frequency that needed more GMRES iterations than this refactors for the next;
  /// 0 (default): refactor by the least-mean-cost rule (bem/fast_solve.hpp).
  int refactor_iterations = 0;
};

/// A dissipative patch of free surface (Chen 2005; OrcaWave's damping lid; theory_bem.md
/// §10): on it g ∂φ/∂z − ω²(1 + iε(x, y))φ = 0 (time e^{−iωt}) instead of the plain condition.
/// ε is `epsilon` everywhere, or, when `epsilon_points` is given, piecewise linear along one
/// horizontal axis (a taper towards the gap ends, or ε calibrated per part of the gap).
struct DampingLid {
  enum class Region { gap, polygon };
  /// The coordinate a varying ε is a function of: global x or y of the lid panel centroid.
  enum class Axis { x, y };
  /// gap: the free surface between the facing waterlines of every pair of bodies side by
  /// side (mesh/lid.hpp: the region over their common extent); polygon: `polygon`.
  Region region = Region::gap;
  std::vector<Eigen::Vector2d> polygon;  ///< global x, y (m), for Region::polygon; convex
  double epsilon = 0.02;                 ///< constant ε ≥ 0, dimensionless (AQWA/OrcaWave use 0-0.2)
  /// Varying ε: points (s, ε) with s (m, global `epsilon_along` coordinate) strictly
  /// increasing, ε ≥ 0, at least two; ε is linear between them and constant beyond the end
  /// points. Empty: the constant `epsilon`.
  std::vector<Eigen::Vector2d> epsilon_points;
  Axis epsilon_along = Axis::x;
  double panel_size = 0.0;               ///< m; ≤ 0: the hulls' mean waterline edge

  /// ε at the horizontal point xy (global, m); the profile must be valid (validate_epsilon).
  double epsilon_at(const Eigen::Vector2d& xy) const;
  /// Throws std::invalid_argument naming `what` unless the constant ε (no points) or the
  /// profile (≥ 2 finite points, s strictly increasing, every ε ≥ 0) is valid.
  void validate_epsilon(const std::string& what) const;
};

struct SolverOptions {
  Formulation formulation = Formulation::source;
  Precision precision = Precision::double_precision;
  /// Use the x = 0 / y = 0 planar symmetries of the whole problem when present.
  bool use_symmetry = true;
  /// Irregular-frequency removal (docs/design/INTERFACES.md `irregular_frequency_lid: auto` = true):
  /// every surface-piercing body gets a lid on its interior waterplane (Body::lid, or meshed
  /// from its waterline); bodies without a waterline get none. false = `off`.
  bool irregular_frequency_lid = true;
  /// Panel size of the automatic waterplane lids, m; ≤ 0: each hull's mean waterline edge.
  double lid_panel_size = 0.0;
  /// Frequency-aware lid (theory_bem.md §9): a body's waterplane lid acts only from
  /// ω = lid_onset × ω₁, ω₁ the lower bound of the body's first irregular frequency
  /// (bem/irregular.hpp), at a strength t rising linearly in ν = ω²/g from 0 at the onset to 1 at
  /// ν₁. Source formulation: the lid imposes ∂φ/∂z = (1 − t)νφ under it (lid row −σ + tνSσ = 0):
  /// the plain free surface (no lid) below the onset, below every interior eigenvalue above it,
  /// rigid (∂φ/∂z = 0, the former lid) from ν₁; direct formulation: the lid rows' weight × t.
  /// ≤ 0: the lid acts at full strength at every frequency (∂φ/∂z = 0; before 2026-12-25).
  double lid_onset = 0.9;
  /// `irregular_frequency_lid: auto`: the highest frequency of the case, rad/s; a body gets a
  /// lid only if it would act within the band (lid_onset × ω₁ ≤ this). +inf (`on`): every
  /// surface-piercing body gets one.
  double lid_band_max_omega = std::numeric_limits<double>::infinity();
  /// Curvature correction of the source formulation on flat panels (bem/curvature.hpp,
  /// theory_bem.md §3a): the curved-panel self term and the panels' sag, estimated from the
  /// mesh (neighbour normals), added to the diagonal; turns the source method's O(h) error on
  /// curved hulls into O(h²). No effect on flat faces and creases, nor in the direct
  /// formulation (which converges as O(h²) without it). Only with averaged_normal_derivative = false (std::invalid_argument otherwise: the averaged rule is second order already). YAML `curvature_correction: on`..
  bool curvature_correction = false;
  /// Source formulation: the normal-velocity condition of each hull panel as its mean flux
  /// from the hull and waterplane-lid panels within 4.3 radii (panel-averaged normal
  /// derivative, bem/averaged_normal.hpp; docs/theory_bem.md §4.1) instead of its centroid value. Restores reciprocity (A = Aᵀ to
  /// 1e-3) and B ⪰ 0 on sharp-edged bodies, and makes the source method second order on curved
  /// hulls (Hulme within 0.24 % on 1912 panels). Opt-in (YAML `averaged_normal_derivative: on`):
  /// with a waterplane lid acting it changes the database's consistency between A(ω) and B(ω)
  /// where the lid's strength ramps (theory_bem.md §4.1: the barge of the time-domain tests
  /// meets its database's RAO within 1.46 % at 10 rad/s instead of 0.43 %); false: the centroid rule.
  bool averaged_normal_derivative = false;
  /// Dissipative free-surface patches (docs/design/INTERFACES.md `damping_lid`). Source formulation
  /// only: the direct formulation throws std::invalid_argument when this is not empty.
  std::vector<DampingLid> damping_lids;
  /// The linear solve (dense double LU by default). A fast method with single precision,
  /// or a tolerance outside (0, 0.1), or max_iterations < 1, throws std::invalid_argument.
  LinearSolverOptions linear_solver;
};

/// Results at one frequency. n = 6 × number of bodies; h = number of headings.
struct FrequencyResult {
  double omega = 0.0;          ///< rad/s (0 and +inf accepted: the limits A(0), A(∞))
  Eigen::MatrixXd added_mass;  ///< n × n, A(i, j): influenced DOF i, radiating DOF j
  Eigen::MatrixXd radiation_damping;      ///< n × n
  Eigen::MatrixXcd froude_krylov;         ///< h × n, per unit wave amplitude
  Eigen::MatrixXcd diffraction;           ///< h × n
  Eigen::MatrixXcd excitation() const { return froude_krylov + diffraction; }
};

// ---------------------------------------------------------------------------------------
// Extensions of the contract (bem engineer): the solver itself, the panel-level solution
// the later issues need (free-surface elevation, drift forces), the field evaluation.
// ---------------------------------------------------------------------------------------

/// Panel-level solution at one frequency, one column per problem: first the radiation
/// problems (unit velocity of radiation_dofs[c], in the order of the global DOFs), then one
/// diffraction problem per heading (the scattered potential φ_D, ∂φ_D/∂n = −∂φ₀/∂n).
/// Panels in the order of Solver::panels() (body after body, each mesh expanded).
struct FrequencySolution {
  double omega = 0.0;        ///< rad/s
  double wave_number = 0.0;  ///< k, k tanh kh = ω²/g (ω²/g in deep water), 1/m (0 at ω = 0, +inf at ω = +inf)
  Formulation formulation = Formulation::source;
  std::vector<int> radiation_dofs;  ///< global DOF index 6·body + dof of each radiation column
  std::vector<double> headings;     ///< rad, of the diffraction columns
  Eigen::MatrixXcd normal_velocity;  ///< n_panels × n_problems: ∂φ/∂n imposed at the centroids
  Eigen::MatrixXcd potential;        ///< n_panels × n_problems: φ at the centroids, m²/s
  Eigen::MatrixXcd source;           ///< n_panels × n_problems: σ (source formulation only, else empty)
  /// Lid panels (Solver::lids() order), source formulation: σ and φ at their centroids
  /// (z = 0). Empty without lids or in the direct formulation (whose lid carries no unknowns).
  Eigen::MatrixXcd lid_source;
  Eigen::MatrixXcd lid_potential;

  int n_radiation() const { return static_cast<int>(radiation_dofs.size()); }
  int n_problems() const { return n_radiation() + static_cast<int>(headings.size()); }
  /// Column of the diffraction problem for heading index h.
  int diffraction_column(int h) const { return n_radiation() + h; }
};

/// Wall-clock seconds of the phases of one solve() (for benchmarks and the CLI's log).
struct SolveTimings {
  double assembly = 0.0;       ///< influence matrices (OpenMP over rows)
  double factorisation = 0.0;  ///< LU of every symmetry block
  double solution = 0.0;       ///< right-hand sides, triangular solves, products, forces
  double total = 0.0;
  // What the linear solve did (SolverOptions::linear_solver), over the symmetry blocks.
  SolveMethod method = SolveMethod::dense;
  int factorisations = 0;      ///< LU factorisations done at this ω (single or double), per block
  int iterations = 0;          ///< refinement steps (mixed) or GMRES iterations (reuse), summed over blocks
  double residual = 0.0;       ///< fast paths: largest ‖b − A x‖₂/‖b‖₂ of a column, double A (0: dense)
  int fallbacks = 0;           ///< blocks solved by the double LU because the fast path failed
  bool reused = false;         ///< reuse: a factorisation of an earlier frequency preconditioned a block
  std::string note;            ///< one line on what happened (empty: dense)
};

/// Potential and velocity at field points, one column per problem of a FrequencySolution.
struct FieldValues {
  Eigen::MatrixXcd phi;                ///< n_points × n_problems, m²/s
  std::array<Eigen::MatrixXcd, 3> grad;  ///< ∂φ/∂x, ∂φ/∂y, ∂φ/∂z: n_points × n_problems, m/s
};

struct PanelSet;
struct LidSet;
struct ProblemSymmetry;
struct IrregularFrequencyBound;

/// The BEM solver for N bodies in deep water or finite depth (docs/theory_bem.md). Built
/// once per run: panels, symmetry detection and the deep-water Green-function table; solve()
/// is then called per frequency (const, so frequencies may be solved from several threads,
/// each using its own OpenMP team). In finite depth every solve() (and field()) also builds
/// the finite-depth table of its ν (green::FiniteDepthGreen, 35-85 ms).
class Solver {
 public:
  /// Throws std::invalid_argument for a depth ≤ 0 or NaN, a hull vertex below the sea bed
  /// z = −depth (a hull may stand on it), no bodies, a body without panels, non-physical rho/g, a lid that cannot be meshed (open or concave
  /// waterline, moonpool, no gap between the bodies), a damping lid with ε < 0 (or a bad ε profile) or over a
  /// waterplane, or a damping lid with the direct formulation.
  Solver(std::vector<Body> bodies, Environment environment, SolverOptions options = {});
  ~Solver();
  Solver(Solver&&) noexcept;
  Solver& operator=(Solver&&) noexcept;

  /// Added mass, damping and excitation at ω for the given headings (rad). ω = 0 gives
  /// A(0) (rigid-wall-like free surface ∂φ/∂z = 0), ω = +inf gives A(∞) (φ = 0 on z = 0);
  /// B = 0 at both. Finite depth: A(0) entries coupling DOFs i, j that both displace a net
  /// volume (Q = ∫ n dS ≠ 0: heave, and roll/pitch about a point off the centre of
  /// flotation) are the regular part A⁰ of A(ω) = A⁰ − ρQ_iQ_j ln(kh)/(2πh) + o(1), which
  /// diverges as ω → 0 (theory_bem.md §11; warnings(0) says so); the others are the limit. Excitation at ω = 0: the Froude–Krylov force is the hydrostatic-like
  /// limit −ρg ∫ n_i dS (heave ρ g A_wp per metre of wave), the diffraction force is zero
  /// (it vanishes as ω²); at ω = +inf both are zero. Inactive DOFs: zero rows and columns
  /// of A and B (their excitation is still computed). Throws std::invalid_argument for a
  /// negative or NaN ω.
  FrequencyResult solve(double omega, const std::vector<double>& headings_rad) const;
  /// The same, also returning the panel-level solution and/or the phase timings (either
  /// pointer may be null).
  FrequencyResult solve(double omega, const std::vector<double>& headings_rad, FrequencySolution* solution,
                        SolveTimings* timings = nullptr) const;

  /// φ and ∇φ of every problem of `solution` at points in the fluid (z ≤ 0, off the hull),
  /// from the boundary solution: φ = ∫ σ G dS over hull and lids (source) or
  /// φ = ∫ (G ∂φ/∂n − φ ∂G/∂n_ξ) dS over the hull (direct; its gradient by central
  /// differences of the dipole part, see theory_bem.md). Points on a damping lid (z = 0)
  /// are fine: φ is continuous there, ∂φ/∂z is the value just below.
  FieldValues field(const FrequencySolution& solution, const std::vector<Eigen::Vector3d>& points) const;

  const std::vector<Body>& bodies() const;
  const Environment& environment() const;
  const SolverOptions& options() const;
  const PanelSet& panels() const;
  /// Symmetry of the whole panel set, hull and lid panels (lid panels are numbered after
  /// the hull panels in its orbits).
  const ProblemSymmetry& symmetry() const;
  /// Hull panels (the rows of FrequencySolution::potential).
  int n_panels() const;
  /// Lid panels: interior waterplane lids and damping lids (theory_bem.md §9-10); they add
  /// unknowns (source formulation) or collocation rows (direct formulation).
  const LidSet& lids() const;
  int n_lid_panels() const;
  /// Per body: the lower bound of its first irregular frequency (bem/irregular.hpp), computed
  /// whether or not it has a lid; what `auto` decided from (LidSet::bounds).
  const std::vector<IrregularFrequencyBound>& irregular_frequency_bounds() const;
  /// Physics warnings at ω (see warnings.hpp: panel size vs λ/8 with the finite-depth wave
  /// length, panels above z = 0, overlapping bodies; at ω = 0 in finite depth, which A(0)
  /// entries are regular parts), for the CLI to print and store.
  std::vector<std::string> warnings(double omega) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace abreast::bem
