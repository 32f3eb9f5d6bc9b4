// The connections' linearised stiffness at a static equilibrium (issue 14, "Done when" 2): the
// 6N × 6N matrix C_ext the frequency-domain equation of motion takes
// (hydro::MotionModel::external_stiffness, hydro/motion.hpp),
//   Z(ω) = −ω²(M + A) − iω(B + B_ext) + C + C_ext,
// for the hawsers, fenders, springs, `linear` elements and mooring lines of a scenario with
// floating bodies, about the rest state the time domain starts from (study/equilibrium.hpp).
//
// Definition and sign. With q the small displacement of the floating bodies' poses (per body:
// the COG's displacement δc, m, and the small rotation vector δθ, rad, global, R → exp([δθ]×) R)
// and f(q) the connections' generalized force on them ([force at the COG; moment about the COG],
// global: the engine's, mbd/force.hpp), C_ext = −∂f/∂q at q = 0, so that f ≈ f₀ − C_ext q: a
// positive entry restores. Everything the engine's moment about the moving COG does is in it —
// the axial tangent stiffness of a line element, its geometric T/L transverse term, the moments
// of the lever arms that rotate with the body and of the preloads carried by them — and nothing
// else (no symmetrisation: with preloads C_ext is not symmetric, and its antisymmetric part is
// what the engine's moments have).
// DOFs: the database's (Database::dof_names: body after body in the database's order; surge,
// sway, heave, roll, pitch, yaw). The database's DOFs are about each body's COG (the time
// domain refuses another reference point: timedomain::database_rigid_mass), which is the point
// the engine's generalized force is about, so no transform is needed: the rows and columns are
// those of the model's floating bodies, moved to their database body's place. A database body the
// scenario does not float has zero rows and columns.
//
// Method. Central finite differences, per element and per floating-body DOF, of the element's
// generalized force at the equilibrium poses displaced by ±h (h_t = 1e-3 m for translations,
// h_r = 1e-5 rad for rotations: ≤ 4 mm at the fairleads and fenders 200 m from the COG), all
// velocities zero (so damping terms drop out):
//  - hawsers, fenders, springs, linear elements: a copy of the run's element (its state at rest,
//    e.g. a hawser's rest length moved by the pretension iteration) evaluated by add_forces;
//  - mooring lines: quasi-static, the elastic catenary (mooring/catenary.hpp) of the line's
//    equivalent uniform line (mooring::equivalent_catenary: exact for one segment) from its
//    anchor to the displaced fairlead, the anchor on a flat seabed through it (the ANCF lines
//    settle onto that catenary within 0.02 %, tests/offloading/test_offloading_statics.cpp); the
//    line's force on its fairlead is H towards the anchor horizontally and V_F downwards. The
//    line's own inertia and drag (the dynamic part of its tension) are not in it.
// A piecewise-linear curve (hawser, fender) has no tangent at a breakpoint: the central
// difference across one gives the mean of the two slopes, which is the equivalent linear stiffness
// of a small harmonic oscillation centred on it (a hawser pretensioned to a breakpoint of its
// curve, as the reference job's are, sits within curve⁻¹ × pretension_tolerance of it; offset δ
// from the breakpoint biases the difference by (k₂ − k₁) δ/(2h) for δ < h).
// Not included (stated in the result): the loading arms — a mechanism of hinged bodies whose joints
// carry no stiffness; what they add is their weight's geometric stiffness (of order W/ℓ, W the
// arm's weight, ℓ its arm lengths: ~2e4 N/m per arm against ~1e7 N/m of fenders and hawsers)
// and their mass (ConnectionStiffness::arm_mass, 124 t on the reference job, 1e-3 of the
// carrier's 1.22e8 kg; the carrier's C_ext in sway is 5.3e6 N/m) — and applied loads (constant, tabulated), which have no stiffness.
// Elements acting on a moving body that is not floating (an arm's body) enter only through
// their floating bodies' rows and columns.
// Measured (tests/offloading/test_offloading_linearity.cpp, the reference job at rest): the
// fenders' sway stiffness on the carrier equals 4 k n_y² (k their curve's slope) within 2.3e-12;
// the lines' translational block on the FLNG equals the analytic catenary stiffness (implicit
// derivative of Jonkman's grounded form plus the transverse H/X term) within 7.7e-10 of its
// largest entry (2.9e5 N/m). With it the coupled RAO matches the time domain in a 0.1 m regular
// wave within 1.15 % and 0.016 rad (0.6 rad/s; 17 % without C_ext) and 0.59 % (0.8 rad/s).
// The loading arms' W/ℓ above is an order-of-magnitude estimate, not measured.
// Depends on: io (the scenario), mbd (simulator, force elements), mooring (line, catenary).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "io/scenario_yaml.hpp"
#include "mbd/simulator.hpp"

namespace abreast::study {

struct LinearisationOptions {
  double translation_step = 1e-3;  ///< h_t, m
  double rotation_step = 1e-5;     ///< h_r, rad
};

/// One element's part of C_ext (same shape and DOFs as the total).
struct ElementStiffness {
  std::string name, type;
  Eigen::MatrixXd stiffness;
};

struct ConnectionStiffness {
  Eigen::MatrixXd stiffness;            ///< C_ext, n × n on Database::dof_names (N/m, N/rad, N·m/m, N·m/rad)
  std::vector<std::string> dof_names;   ///< the database's, n = 6 × its bodies
  std::vector<ElementStiffness> elements;  ///< each element included, in the simulator's order
  double arm_mass = 0.0;                ///< kg of the loading arms' bodies (not in C_ext, nor in any mass)
};

/// C_ext of scenario `s` (with floating bodies) at the state of `sim` (a simulator of s.model,
/// e.g. moved to rest by relax_to_equilibrium; its velocities are not used).
/// @throws std::invalid_argument without floating bodies, or for non-positive steps.
ConnectionStiffness connection_stiffness(const io::Scenario& s, const mbd::Simulator& sim,
                                         const LinearisationOptions& options = {});

}  // namespace abreast::study
