// Floating bodies in the multibody engine: the Cummins equation of N coupled hulls from a
// frequency-domain database (hydro::Database, the results of `abreast solve`), written as a
// mass block and mbd::Force elements (docs/theory_timedomain.md §8; docs/design/THEORY.md §2):
//   (M + A∞) ẍ + ∫₀ᵗ K(t−τ) ẋ(τ) dτ + C x = F_exc(t) + F_drift(t) + F_visc + F_connections.
// x: the 6 DOFs of each floating body about its reference point, which must be its centre of
// gravity (abreast's databases put it there; the engine's DOFs are the COG velocity and the
// angular velocity, global axes). All matrices are constant in the global frame: the model is
// linear about the mean position (small rotations; yaw and large horizontal offsets do not turn
// or move the coefficients; docs/theory_timedomain.md §8 "What the model assumes").
//  - Mass block: diag(m, I_G) of every floating body plus the full coupled A∞, one block
//    over all floating bodies: the BEM's ω = ∞ result when Ogilvie's relation over the band
//    agrees with it within 2 % (the band's B then accounts for A(∞) − A(ω)), else Ogilvie's
//    (per entry the median over the band frequencies, robust to the band's ends), which makes
//    the time domain's A(ω) = A∞ − (1/ω)∫K sin ωt dt the database's; warnings say which.
//  - `radiation` element: −μ(t), μ = ∫K ẋ by direct convolution (trapezoid over the memory
//    window) or the state-space fit (kernels.hpp, convolution.hpp, state_space.hpp). The
//    engine evaluates forces at the start of a step: μ_k = history(ẋ_{k−1}, …) + ½dt K₀ ẋ_k.
//  - `added_mass_antisymmetric` element: −A_a ẍ for the antisymmetric part of A∞ (a BEM's
//    reciprocity error; the mass block takes the symmetric part).
//  - `hydrostatic` element: −C Δx plus the buoyancy at rest, −m·gravity at the COG (C about
//    the COG includes the weight's −m g z_G terms, so gravity acting at the COG is balanced,
//    not counted twice).
//  - `wave_excitation` element: ramp(t) Re Σ_i Â_i F(ω_i, β) e^{−iω_i t}, F interpolated
//    linearly in ω (and in β between the two nearest database headings) after referring each
//    body's phase to its own position: F̃ = F e^{−ik(x_b cos β + y_b sin β)} varies slowly with ω
//    where F does not, and F = F̃ e^{+ik(ω_i)(…)} afterwards.
//  - `wave_drift` element: mean drift (regular waves) or Newman's slow drift (irregular),
//    hydro::newman_slow_drift, from the database's drift_force table, ramp² times.
//  - `viscous_damping` element: −D_l ẋ − D_q (|ẋ| ∘ ẋ) per body (6 × 6 each, about the COG).
// Ramp: r(t) = ½(1 − cos πt/T_r) for t < T_r, 1 after.
// Depends on: mbd (Force, Model), waves (components, spectra), hydro (Database, drift),
// timedomain (kernels, memory).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hydro/database.hpp"
#include "mbd/force.hpp"
#include "mbd/model.hpp"
#include "timedomain/kernels.hpp"
#include "timedomain/state_space.hpp"
#include "waves/synthesis.hpp"

namespace abreast::timedomain {

enum class RadiationMethod { convolution, state_space, none };
const char* to_string(RadiationMethod m);

/// One floating body: its index in the database and in the multibody model, its viscous
/// damping (6 × 6 about the COG, global axes; zero matrices for none).
struct FloatingBody {
  int database_body = 0;
  int model_body = 0;
  Eigen::Matrix<double, 6, 6> linear_damping = Eigen::Matrix<double, 6, 6>::Zero();     ///< N·s/m, N·m·s/rad …
  Eigen::Matrix<double, 6, 6> quadratic_damping = Eigen::Matrix<double, 6, 6>::Zero();  ///< N·s²/m², …
};

/// The sea: long-crested components (one for a regular wave) and the ramp; a short-crested
/// sea adds the components of its other directions (each set with its own heading and
/// amplitudes a_i √w_j of its direction's weight: short_crested()).
struct Sea {
  waves::WaveComponents components;
  double ramp = 0.0;       ///< s, ≥ 0
  std::vector<waves::WaveComponents> more_directions;
  /// η(x, y, t) of all directions, without the ramp, m.
  double elevation(double x, double y, double t) const;
};

/// cos-2s spreading (Longuet-Higgins, Cartwright & Smith 1963; DNV-RP-C205 (2019) §3.5.8):
/// D(θ) = C(s) cos^{2s}((θ − θ₀)/2), |θ − θ₀| ≤ π, ∫D dθ = 1. The directions are the centres
/// of `directions` equal bins over |θ − θ₀| ≤ Δ, Δ = 2 acos(10^{−3/(2s)}) (where D falls to
/// 1e-3 of its peak; at most π), each with the weight w_j = ∫_bin D dθ; `fraction` =
/// Σ w_j (the spectrum's share the bins hold). Each direction gets its own random phases and
/// frequencies (seed + j).
struct Spreading {
  double s = 0.0;       ///< > 0
  int directions = 11;  ///< ≥ 1, odd keeps θ₀ itself
};
struct DirectionalWeights {
  std::vector<double> heading, weight;  ///< rad, and Σ weight = fraction
  double fraction = 0.0;
};
DirectionalWeights cos2s_directions(double mean_heading, const Spreading& sp);
/// A short-crested irregular sea: every direction of cos2s_directions a set of `n`
/// components of the spectrum scaled by its weight (S w_j), seeds seed, seed + 1, …
Sea short_crested(const waves::Spectrum& spectrum, waves::FrequencyBand band, int n, double mean_heading,
                  std::uint64_t seed, const Spreading& sp, const waves::SynthesisOptions& options, double ramp);

/// Which A∞ goes into the mass block.
enum class AddedMassInfinite {
  automatic,  ///< the BEM's A(∞) when Ogilvie's agrees with it within kOgilvieConsistency, else Ogilvie's
  bem,        ///< the database's ω = ∞ result (an error without one)
  ogilvie,    ///< Ogilvie's relation at every band frequency, the median per entry
};
const char* to_string(AddedMassInfinite a);

/// Ogilvie's A∞ and the BEM's agree within this (relative to the diagonal, the 2 %):
/// the band's B(ω) and its tail are then consistent with A(∞). Beyond it the kernels imply
/// an A(ω) = A∞ − (1/ω)∫K sin ωt dt that misses the database's by the difference at every ω;
/// Ogilvie's A∞ (spread over the band reported) reproduces A(ω) instead (docs/theory_timedomain.md §8).
inline constexpr double kOgilvieConsistency = 0.02;

/// The explicit antisymmetric added-mass force (hydro_forces.hpp) feeds back the acceleration
/// extrapolated from the last two steps: alone, M_s a_k = −A_a(2a_{k−1} − a_{k−2}) has the
/// roots of λ² + 2μλ − μ = 0 for each eigenvalue μ = ±iρ of M_s⁻¹A_a, |λ| = 0.72 at ρ = 0.25
/// and 1.01 at ρ = 0.4 (unstable). A BEM A∞ with ρ ≥ 0.25 is refused (measured: 0.017 on the
/// test barge with 0.1 m panels, 0.0036 with 0.05 m; `added_mass_asymmetry` in the summary).
inline constexpr double kMaxAsymmetryGain = 0.25;

struct FloatingOptions {
  RadiationMethod radiation = RadiationMethod::convolution;
  AddedMassInfinite added_mass_infinite = AddedMassInfinite::automatic;
  KernelOptions kernels;         ///< time_step is set to the engine's step
  StateSpaceOptions state_space;
  bool drift = true;             ///< mean / slow drift when the database has a drift table
  /// Refuse a time step with fewer than this many steps per period of the highest wave
  /// component (the excitation would be aliased and the phase error ~ π/steps).
  double min_steps_per_period = 10.0;
  bool is_valid(std::string* why) const;
};

/// What add_floating_bodies used and found (for the run summary and the output file).
struct FloatingReport {
  int n_bodies = 0, n_dofs = 0;
  bool added_mass_infinite_from_bem = false;  ///< the A∞ used is the database's ω = ∞ result
  bool database_has_infinite = false;        ///< the database has an ω = ∞ result
  double ogilvie_relative_spread = 0.0;      ///< of Ogilvie's A∞ over the band
  double ogilvie_relative_difference = 0.0;  ///< Ogilvie mean vs the BEM's A(∞) (when it has one)
  Eigen::MatrixXd added_mass_infinite;       ///< the A∞ used (n × n)
  double added_mass_asymmetry = 0.0;         ///< ρ(M_s⁻¹ A_a): spectral radius of the antisymmetric part's gain
  RetardationKernels kernels;                ///< K(t) (empty with radiation none)
  int convolution_block = 0;                 ///< L of the partitioned convolution; 0: direct (or no convolution)
  std::optional<StateSpaceFit> fit;          ///< with state_space
  double band_lo = 0.0, band_hi = 0.0;       ///< rad/s: the database's finite band
  int n_components = 0;                      ///< all directions
  int n_directions = 0;
  double wave_variance = 0.0;                ///< m², Σ a_i²/2 of the components
  double spectrum_fraction_in_band = 1.0;    ///< m0 inside the band / m0 of the spectrum (irregular)
  bool drift_used = false;
  double setup_time_s = 0.0;                 ///< s: kernels, fit, interpolation (the set-up's wall time)
  std::vector<std::string> warnings;
};

/// The DOF reference of the database: index of a body by name (−1 if none).
int database_body_index(const hydro::Database& db, const std::string& name);

/// Adds the floating bodies' mass block and force elements to `model` (whose bodies
/// `b.model_body` must exist, at the database's COG position and unrotated: the caller sets
/// mass and inertia from the database or checks them). `sea` empty: calm water.
/// `spectrum` (irregular seas only) gives spectrum_fraction_in_band.
/// Throws std::invalid_argument naming what is wrong (a database without finite frequencies,
/// a heading outside the database's, a wave component outside the band, a time step too long
/// for the highest component, a body reference point that is not its COG, …).
FloatingReport add_floating_bodies(const hydro::Database& db, const std::vector<FloatingBody>& bodies,
                                   const std::optional<Sea>& sea, const waves::Spectrum* spectrum,
                                   const FloatingOptions& options, double time_step, mbd::Model& model);

/// Mass (kg) and inertia about the COG (kg·m², body = global axes at rest) of a database body,
/// from its inertia_matrix block. Throws when the block couples translation and rotation
/// (a reference point other than the COG).
void database_rigid_mass(const hydro::Database& db, int body, double& mass, mbd::Mat3& inertia);

/// Global COG of a database body at rest: position + centre_of_gravity (m).
mbd::Vec3 database_cog(const hydro::Database& db, int body);

/// The component amplitudes of F(ω_i, β) per unit wave amplitude for every DOF of `dofs`
/// (database DOF indices), phase-referenced interpolation (file header); rows: components.
/// Throws std::invalid_argument for a component outside the finite band or a heading
/// outside the database's.
Eigen::MatrixXcd interpolate_excitation(const hydro::Database& db, const std::vector<int>& dofs,
                                        const std::vector<double>& omega, double heading);

/// Ramp factor r(t) (file header).
double ramp_factor(double t, double ramp);

}  // namespace abreast::timedomain
