// See floating.hpp.
#include "timedomain/floating.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <fmt/format.h>

#include "timedomain/convolution.hpp"
#include "timedomain/hydro_forces.hpp"
#include "waves/dispersion.hpp"
#include "waves/moments.hpp"

namespace abreast::timedomain {
namespace {

using cd = std::complex<double>;

// Finite, positive database frequencies (the band the kernels and the excitation use), sorted.
std::vector<int> finite_band(const hydro::Database& db) {
  std::vector<int> idx;
  for (std::size_t w = 0; w < db.omegas.size(); ++w)
    if (db.omegas[w] > 0 && std::isfinite(db.omegas[w])) idx.push_back(static_cast<int>(w));
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return db.omegas[a] < db.omegas[b]; });
  return idx;
}

int index_of(const hydro::Database& db, double omega) {
  for (std::size_t w = 0; w < db.omegas.size(); ++w)
    if (db.omegas[w] == omega) return static_cast<int>(w);
  return -1;
}

double database_wave_number(const hydro::Database& db, int w) {
  if (db.wave_numbers.size() == db.omegas.size() && std::isfinite(db.wave_numbers[static_cast<std::size_t>(w)]) &&
      db.wave_numbers[static_cast<std::size_t>(w)] > 0)
    return db.wave_numbers[static_cast<std::size_t>(w)];
  return waves::wave_number(db.omegas[static_cast<std::size_t>(w)], db.water_depth, db.g);
}

Eigen::MatrixXd sub(const Eigen::MatrixXd& m, const std::vector<int>& dofs) {
  const auto n = static_cast<Eigen::Index>(dofs.size());
  Eigen::MatrixXd s(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) s(i, j) = m(dofs[static_cast<std::size_t>(i)], dofs[static_cast<std::size_t>(j)]);
  return s;
}

// The two database headings around β and the weight of the second (0 when β is one of
// them). Headings may be in any order; β is tried as given and shifted by ±2π.
struct HeadingBracket {
  int h0 = 0, h1 = 0;
  double w1 = 0.0;
  double beta = 0.0;  // β, shifted into the database's range
};

HeadingBracket bracket_heading(const hydro::Database& db, double beta) {
  if (db.headings.empty()) throw std::invalid_argument("the database has no wave headings");
  constexpr double kSame = 1e-9;  // rad: headings read back from a file in radians
  for (double shift : {0.0, 2 * std::numbers::pi, -2 * std::numbers::pi}) {
    const double b = beta + shift;
    for (std::size_t h = 0; h < db.headings.size(); ++h)
      if (std::abs(db.headings[h] - b) <= kSame) return {static_cast<int>(h), static_cast<int>(h), 0.0, db.headings[h]};
    int lo = -1, hi = -1;
    for (std::size_t h = 0; h < db.headings.size(); ++h) {
      const double v = db.headings[h];
      if (v < b && (lo < 0 || v > db.headings[static_cast<std::size_t>(lo)])) lo = static_cast<int>(h);
      if (v > b && (hi < 0 || v < db.headings[static_cast<std::size_t>(hi)])) hi = static_cast<int>(h);
    }
    if (lo >= 0 && hi >= 0) {
      const double a = db.headings[static_cast<std::size_t>(lo)], c = db.headings[static_cast<std::size_t>(hi)];
      return {lo, hi, (b - a) / (c - a), b};
    }
  }
  std::string list;
  for (double h : db.headings) list += fmt::format("{}{:.6g}", list.empty() ? "" : ", ", h * 180 / std::numbers::pi);
  throw std::invalid_argument(fmt::format("heading {:.6g}° is outside the database's headings ({} deg)",
                                          beta * 180 / std::numbers::pi, list));
}

// Linear interpolation weight of ω in the sorted band: index of the interval and weight.
void bracket_omega(const std::vector<double>& band, double omega, std::size_t& i, double& t) {
  constexpr double kEdge = 1e-9;  // relative: a component on the band's edge
  if (omega < band.front() * (1 - kEdge) || omega > band.back() * (1 + kEdge))
    throw std::invalid_argument(fmt::format("wave component ω = {:.6g} rad/s is outside the database's band "
                                            "{:.6g}-{:.6g} rad/s",
                                            omega, band.front(), band.back()));
  const double w = std::clamp(omega, band.front(), band.back());
  i = static_cast<std::size_t>(std::upper_bound(band.begin(), band.end(), w) - band.begin());
  i = std::clamp<std::size_t>(i, 1, band.size() - 1) - 1;
  t = (w - band[i]) / (band[i + 1] - band[i]);
}

// Mean drift of database DOF d at the components' ω, at heading bracket hb (linear in ω
// and in β; NaN entries of the table skipped by drift_table).
std::vector<double> drift_at(const hydro::Database& db, int d, const HeadingBracket& hb,
                             const std::vector<waves::WaveComponent>& comps) {
  const auto at = [&](int h) {
    const hydro::DriftTable t = hydro::drift_table(db, static_cast<std::size_t>(h), static_cast<std::size_t>(d));
    std::vector<double> v;
    for (const auto& c : comps) {
      std::size_t i = 0;
      double w = 0;
      bracket_omega(t.omega, c.omega, i, w);
      v.push_back((1 - w) * t.drift[i] + w * t.drift[i + 1]);
    }
    return v;
  };
  std::vector<double> v0 = at(hb.h0);
  if (hb.w1 > 0) {
    const std::vector<double> v1 = at(hb.h1);
    for (std::size_t i = 0; i < v0.size(); ++i) v0[i] = (1 - hb.w1) * v0[i] + hb.w1 * v1[i];
  }
  return v0;
}

// Per entry, the median of Ogilvie's A∞ over the band frequencies: robust to the ends of the
// band, where the tail model and an under-resolved mesh dominate the sine transform (two
// barges, sway: 22.8-23.1 kg for ω ≤ 8 rad/s, 27.2 at 14 rad/s; the mean 23.4, the median 22.9).
Eigen::MatrixXd ogilvie_median(const InfiniteFrequencyAddedMass& og) {
  const Eigen::Index n = og.ogilvie_mean.rows();
  Eigen::MatrixXd m(n, n);
  std::vector<double> v(og.ogilvie.size());
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      for (std::size_t k = 0; k < og.ogilvie.size(); ++k) v[k] = og.ogilvie[k](i, j);
      std::sort(v.begin(), v.end());
      const std::size_t h = v.size() / 2;
      m(i, j) = v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
    }
  return m;
}

}  // namespace

const char* to_string(AddedMassInfinite a) {
  switch (a) {
    case AddedMassInfinite::automatic: return "auto";
    case AddedMassInfinite::bem: return "bem";
    case AddedMassInfinite::ogilvie: return "ogilvie";
  }
  return "?";
}

const char* to_string(RadiationMethod m) {
  switch (m) {
    case RadiationMethod::convolution: return "convolution";
    case RadiationMethod::state_space: return "state_space";
    case RadiationMethod::none: return "none";
  }
  return "?";
}

bool FloatingOptions::is_valid(std::string* why) const {
  try {
    KernelOptions k = kernels;
    k.time_step = 1.0;  // the engine's step is set later
    k.validate();
    state_space.validate();
  } catch (const std::invalid_argument& e) {
    if (why) *why = e.what();
    return false;
  }
  if (!(min_steps_per_period >= 2) || !std::isfinite(min_steps_per_period)) {
    if (why) *why = fmt::format("min_steps_per_period = {} (expected ≥ 2)", min_steps_per_period);
    return false;
  }
  return true;
}

double Sea::elevation(double x, double y, double t) const {
  double e = components.elevation(x, y, t);
  for (const auto& d : more_directions) e += d.elevation(x, y, t);
  return e;
}

DirectionalWeights cos2s_directions(double mean_heading, const Spreading& sp) {
  if (!(sp.s > 0) || !std::isfinite(sp.s) || sp.directions < 1)
    throw std::invalid_argument(fmt::format("cos-2s spreading s = {}, {} directions (expected s > 0, ≥ 1 direction)", sp.s,
                                            sp.directions));
  // ∫_{−π}^{π} cos^{2s}(θ/2) dθ = 2√π Γ(s + ½)/Γ(s + 1).
  const double norm = 2 * std::sqrt(std::numbers::pi) * std::exp(std::lgamma(sp.s + 0.5) - std::lgamma(sp.s + 1.0));
  const auto D = [&](double d) { return std::pow(std::cos(0.5 * d), 2 * sp.s) / norm; };
  const double half = std::min(std::numbers::pi, 2 * std::acos(std::pow(1e-3, 1.0 / (2 * sp.s))));
  const double width = 2 * half / sp.directions;
  DirectionalWeights w;
  constexpr int kSimpson = 64;  // sub-intervals per bin (even): D is smooth
  for (int j = 0; j < sp.directions; ++j) {
    const double a = -half + j * width;
    double sum = D(a) + D(a + width);
    for (int k = 1; k < kSimpson; ++k) sum += (k % 2 ? 4.0 : 2.0) * D(a + k * width / kSimpson);
    const double wj = sum * width / (3.0 * kSimpson);
    w.heading.push_back(mean_heading + a + 0.5 * width);
    w.weight.push_back(wj);
    w.fraction += wj;
  }
  return w;
}

Sea short_crested(const waves::Spectrum& spectrum, waves::FrequencyBand band, int n, double mean_heading,
                  std::uint64_t seed, const Spreading& sp, const waves::SynthesisOptions& options, double ramp) {
  const DirectionalWeights dw = cos2s_directions(mean_heading, sp);
  Sea sea{waves::WaveComponents({}, mean_heading), ramp, {}};
  for (std::size_t j = 0; j < dw.heading.size(); ++j) {
    const waves::WaveComponents full =
        waves::WaveComponents::from_spectrum(spectrum, band, n, dw.heading[j], seed + j, options);
    std::vector<waves::WaveComponent> scaled = full.components();
    for (auto& c : scaled) c.amplitude *= std::sqrt(dw.weight[j]);
    waves::WaveComponents d(std::move(scaled), dw.heading[j], options.depth, options.g);
    if (j == 0) sea.components = std::move(d);
    else sea.more_directions.push_back(std::move(d));
  }
  return sea;
}

double ramp_factor(double t, double ramp) {
  if (!(ramp > 0) || t >= ramp) return 1.0;
  if (t <= 0) return 0.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * t / ramp));
}

int database_body_index(const hydro::Database& db, const std::string& name) {
  for (std::size_t b = 0; b < db.body_names.size(); ++b)
    if (db.body_names[b] == name) return static_cast<int>(b);
  return -1;
}

mbd::Vec3 database_cog(const hydro::Database& db, int body) {
  const auto b = static_cast<std::size_t>(body);
  mbd::Vec3 p = b < db.body_positions.size() ? db.body_positions[b] : mbd::Vec3::Zero();
  if (b < db.body_centers_of_gravity.size()) p += db.body_centers_of_gravity[b];
  return p;
}

void database_rigid_mass(const hydro::Database& db, int body, double& mass, mbd::Mat3& inertia) {
  const Eigen::Index a = 6 * body;
  if (db.inertia_matrix.rows() < a + 6 || db.inertia_matrix.cols() < a + 6)
    throw std::invalid_argument(fmt::format("the database has no inertia_matrix for body '{}'",
                                            db.body_names[static_cast<std::size_t>(body)]));
  const Eigen::Matrix<double, 6, 6> M = db.inertia_matrix.block<6, 6>(a, a);
  mass = M(0, 0);
  inertia = M.block<3, 3>(3, 3);
  // About the COG the translation-rotation blocks vanish; m [r]× there means another point.
  constexpr double kCoupling = 1e-9;  // relative to m · (a length scale of the inertia)
  const double scale = std::max(mass, 1e-300) * std::sqrt(std::max(inertia.trace() / std::max(mass, 1e-300), 1e-300));
  if (M.block<3, 3>(0, 3).cwiseAbs().maxCoeff() > kCoupling * scale || M.block<3, 3>(3, 0).cwiseAbs().maxCoeff() > kCoupling * scale)
    throw std::invalid_argument(fmt::format("body '{}': the database's inertia_matrix couples translation and rotation "
                                            "(its DOFs are about a point other than the centre of gravity; expected "
                                            "the COG as reference point)",
                                            db.body_names[static_cast<std::size_t>(body)]));
  if (!(mass > 0) || !std::isfinite(mass))
    throw std::invalid_argument(fmt::format("body '{}': mass {} in the database (expected > 0)",
                                            db.body_names[static_cast<std::size_t>(body)], mass));
}

Eigen::MatrixXcd interpolate_excitation(const hydro::Database& db, const std::vector<int>& dofs,
                                        const std::vector<double>& omega, double heading) {
  const std::vector<int> band_idx = finite_band(db);
  if (band_idx.size() < 2) throw std::invalid_argument("the database has fewer than 2 finite frequencies");
  if (db.froude_krylov.size() != db.omegas.size() || db.diffraction.size() != db.omegas.size())
    throw std::invalid_argument("the database has no excitation forces");
  std::vector<double> band;
  for (int w : band_idx) band.push_back(db.omegas[static_cast<std::size_t>(w)]);
  const HeadingBracket hb = bracket_heading(db, heading);
  const auto n = static_cast<Eigen::Index>(dofs.size());
  Eigen::MatrixXcd out(static_cast<Eigen::Index>(omega.size()), n);
  // F̃(ω_k, h, d) = F e^{−ik(x cos β_h + y sin β_h)}: the phase of the wave at the DOF's body removed.
  const auto referred = [&](int w, int h, int d) {
    const auto wi = static_cast<std::size_t>(w);
    const cd F = db.froude_krylov[wi](h, d) + db.diffraction[wi](h, d);
    const mbd::Vec3 p = database_cog(db, d / 6);
    const double b = db.headings[static_cast<std::size_t>(h)];
    const double k = database_wave_number(db, w);
    return F * std::exp(cd(0.0, -k * (p.x() * std::cos(b) + p.y() * std::sin(b))));
  };
  for (std::size_t c = 0; c < omega.size(); ++c) {
    std::size_t i = 0;
    double t = 0;
    bracket_omega(band, omega[c], i, t);
    const double k = waves::wave_number(omega[c], db.water_depth, db.g);
    for (Eigen::Index j = 0; j < n; ++j) {
      const int d = dofs[static_cast<std::size_t>(j)];
      const auto at = [&](int h) { return (1 - t) * referred(band_idx[i], h, d) + t * referred(band_idx[i + 1], h, d); };
      cd F = at(hb.h0);
      if (hb.w1 > 0) F = (1 - hb.w1) * F + hb.w1 * at(hb.h1);
      const mbd::Vec3 p = database_cog(db, d / 6);
      out(static_cast<Eigen::Index>(c), j) =
          F * std::exp(cd(0.0, k * (p.x() * std::cos(hb.beta) + p.y() * std::sin(hb.beta))));
    }
  }
  return out;
}

FloatingReport add_floating_bodies(const hydro::Database& db, const std::vector<FloatingBody>& bodies,
                                   const std::optional<Sea>& sea, const waves::Spectrum* spectrum,
                                   const FloatingOptions& options, double time_step, mbd::Model& model) {
  if (std::string why; !options.is_valid(&why)) throw std::invalid_argument("floating bodies: " + why);
  if (!(time_step > 0) || !std::isfinite(time_step))
    throw std::invalid_argument(fmt::format("time step {} s (expected > 0)", time_step));
  if (bodies.empty()) throw std::invalid_argument("no floating bodies");
  const auto t0 = std::chrono::steady_clock::now();
  FloatingReport rep;
  rep.n_bodies = static_cast<int>(bodies.size());
  rep.n_dofs = 6 * rep.n_bodies;
  std::vector<int> dofs, model_bodies;
  for (const FloatingBody& b : bodies) {
    if (b.database_body < 0 || b.database_body >= static_cast<int>(db.body_names.size()))
      throw std::invalid_argument(fmt::format("database body index {} (the database has {})", b.database_body,
                                              db.body_names.size()));
    if (b.model_body < 0 || b.model_body >= static_cast<int>(model.bodies.size()))
      throw std::invalid_argument(fmt::format("model body index {}", b.model_body));
    for (const int m : model_bodies)
      if (m == b.model_body) throw std::invalid_argument("a floating body is listed twice");
    model_bodies.push_back(b.model_body);
    for (int k = 0; k < 6; ++k) dofs.push_back(6 * b.database_body + k);
  }
  if (db.n_dofs() < 6 * static_cast<int>(db.body_names.size()))
    throw std::invalid_argument(fmt::format("the database has {} DOFs for {} bodies (expected 6 per body)", db.n_dofs(),
                                            db.body_names.size()));
  const std::vector<int> band_idx = finite_band(db);
  if (band_idx.size() < 2)
    throw std::invalid_argument(fmt::format("the database has {} finite frequencies (expected at least 2)", band_idx.size()));
  rep.band_lo = db.omegas[static_cast<std::size_t>(band_idx.front())];
  rep.band_hi = db.omegas[static_cast<std::size_t>(band_idx.back())];

  // Radiation data of the floating DOFs.
  RadiationData rd;
  for (int w : band_idx) {
    rd.omega.push_back(db.omegas[static_cast<std::size_t>(w)]);
    rd.added_mass.push_back(sub(db.added_mass[static_cast<std::size_t>(w)], dofs));
    rd.damping.push_back(sub(db.radiation_damping[static_cast<std::size_t>(w)], dofs));
  }
  if (const int w = index_of(db, std::numeric_limits<double>::infinity()); w >= 0)
    rd.added_mass_infinite = sub(db.added_mass[static_cast<std::size_t>(w)], dofs);
  if (const int w = index_of(db, 0.0); w >= 0) rd.added_mass_zero = sub(db.added_mass[static_cast<std::size_t>(w)], dofs);
  rd.validate();

  KernelOptions ko = options.kernels;
  ko.time_step = time_step;
  // A∞ (FloatingOptions::added_mass_infinite). Ogilvie's relation with kernels over the
  // longest time the tabulation resolves (kernels.hpp).
  const InfiniteFrequencyAddedMass og = infinite_frequency_added_mass(rd, ko);
  rep.database_has_infinite = rd.added_mass_infinite.has_value();
  rep.ogilvie_relative_spread = og.relative_spread;
  rep.ogilvie_relative_difference = og.relative_difference;
  for (const auto& w : og.warnings)
    if (w.rfind("A(∞) not computed", 0) != 0) rep.warnings.push_back("A∞: " + w);  // said below, once
  switch (options.added_mass_infinite) {
    case AddedMassInfinite::bem:
      if (!rep.database_has_infinite)
        throw std::invalid_argument("added_mass_infinite: bem, but the database has no ω = ∞ result");
      rep.added_mass_infinite_from_bem = true;
      break;
    case AddedMassInfinite::ogilvie: rep.added_mass_infinite_from_bem = false; break;
    case AddedMassInfinite::automatic:
      rep.added_mass_infinite_from_bem = rep.database_has_infinite && rep.ogilvie_relative_difference <= kOgilvieConsistency;
      break;
  }
  rep.added_mass_infinite = rep.added_mass_infinite_from_bem ? *rd.added_mass_infinite : ogilvie_median(og);
  if (!rep.database_has_infinite)
    rep.warnings.push_back(fmt::format("the database has no ω = ∞ result: A∞ from Ogilvie's relation over "
                                       "{:.4g}-{:.4g} rad/s (spread over the band {:.2g} of the diagonal)",
                                       rep.band_lo, rep.band_hi, og.relative_spread));
  else if (rep.ogilvie_relative_difference > kOgilvieConsistency)
    rep.warnings.push_back(fmt::format(
        "Ogilvie's A∞ over {:.4g}-{:.4g} rad/s differs from the database's ω = ∞ result by {:.3g} of the diagonal "
        "(more than {:g}): B(ω) over the band and its tail do not account for A(∞) − A(ω); {} (spread over the band "
        "{:.2g}; a finer mesh or a longer band makes them agree)",
        rep.band_lo, rep.band_hi, rep.ogilvie_relative_difference, kOgilvieConsistency,
        rep.added_mass_infinite_from_bem ? "the database's A(∞) is used as asked, so the time domain's A(ω) misses the "
                                           "database's by about this much"
                                         : "Ogilvie's A∞ is used, which reproduces the database's A(ω)",
        og.relative_spread));

  // Mass block: rigid masses plus the coupled A∞.
  mbd::MassBlock block;
  block.bodies = model_bodies;
  block.matrix = rep.added_mass_infinite;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const mbd::Body& b = model.bodies[static_cast<std::size_t>(bodies[i].model_body)];
    const auto k = static_cast<Eigen::Index>(6 * i);
    block.matrix.block<3, 3>(k, k) += b.mass * mbd::Mat3::Identity();
    const mbd::Mat3 R = b.orientation.toRotationMatrix();
    block.matrix.block<3, 3>(k + 3, k + 3) += R * b.inertia * R.transpose();
  }
  // The mass block must be symmetric: its antisymmetric part (the BEM's reciprocity error in
  // A∞) becomes a force of its own, so that the time domain's A(ω) stays the database's.
  const Eigen::MatrixXd antisymmetric = 0.5 * (rep.added_mass_infinite - rep.added_mass_infinite.transpose());
  block.matrix = 0.5 * (block.matrix + block.matrix.transpose()).eval();
  {
    // ρ(M_s⁻¹ A_a) = ‖L⁻¹ A_a L⁻ᵀ‖₂ (M_s = L Lᵀ; the similar matrix is antisymmetric, so normal):
    // scale-free, unlike a norm of M_s⁻¹A_a, which mixes kg and kg·m².
    const Eigen::LLT<Eigen::MatrixXd> llt(block.matrix);
    const Eigen::MatrixXd Li = llt.matrixL().solve(Eigen::MatrixXd::Identity(block.matrix.rows(), block.matrix.cols()));
    const Eigen::MatrixXd S = Li * antisymmetric * Li.transpose();
    rep.added_mass_asymmetry = S.size() ? Eigen::JacobiSVD<Eigen::MatrixXd>(S).singularValues()(0) : 0.0;
  }
  if (rep.added_mass_asymmetry >= kMaxAsymmetryGain)
    throw std::invalid_argument(fmt::format("A∞ is far from symmetric (ρ(M_s⁻¹ A_a) = {:.3g}, expected < {:g}): the BEM "
                                            "result is not reciprocal; refine the mesh",
                                            rep.added_mass_asymmetry, kMaxAsymmetryGain));
  model.mass_blocks.push_back(block);
  if (!antisymmetric.isZero(0))
    model.elements.push_back(std::make_shared<AntisymmetricAddedMassForce>("added_mass_antisymmetric", model_bodies, antisymmetric));

  // Hydrostatics.
  if (db.hydrostatic_stiffness.rows() != db.n_dofs() || db.hydrostatic_stiffness.cols() != db.n_dofs())
    throw std::invalid_argument("the database has no hydrostatic_stiffness");
  std::vector<mbd::Vec3> buoyancy;
  for (const FloatingBody& b : bodies) buoyancy.push_back(-model.bodies[static_cast<std::size_t>(b.model_body)].mass * model.gravity);
  model.elements.push_back(std::make_shared<HydrostaticForce>("hydrostatics", model_bodies, sub(db.hydrostatic_stiffness, dofs), buoyancy));

  // Radiation memory.
  if (options.radiation != RadiationMethod::none) {
    rep.kernels = compute_kernels(rd, ko);
    for (const auto& w : rep.kernels.warnings) rep.warnings.push_back("K(t): " + w);
    std::unique_ptr<RadiationMemory> memory;
    if (options.radiation == RadiationMethod::convolution) {
      memory = make_convolution(rep.kernels);  // direct or partitioned: the same sum (convolution.hpp)
      if (const auto* p = dynamic_cast<const PartitionedConvolution*>(memory.get())) rep.convolution_block = p->block();
    } else {
      rep.fit = fit_state_space(rep.kernels, options.state_space);
      rep.warnings.insert(rep.warnings.end(), rep.fit->warnings.begin(), rep.fit->warnings.end());  // "state space: …"
      memory = std::make_unique<StateSpaceMemory>(*rep.fit, time_step);
    }
    model.elements.push_back(std::make_shared<RadiationForce>("radiation", model_bodies, std::move(memory)));
  }

  // Viscous damping.
  std::vector<ViscousDampingForce::Mat6> lin, quad;
  bool any_viscous = false;
  for (const FloatingBody& b : bodies) {
    lin.push_back(b.linear_damping);
    quad.push_back(b.quadratic_damping);
    any_viscous = any_viscous || !b.linear_damping.isZero(0) || !b.quadratic_damping.isZero(0);
  }
  if (any_viscous) model.elements.push_back(std::make_shared<ViscousDampingForce>("viscous_damping", model_bodies, lin, quad));

  // Waves: the components of every direction of the sea (one for a long-crested sea).
  if (sea) {
    std::vector<const waves::WaveComponents*> directions = {&sea->components};
    for (const auto& d : sea->more_directions) directions.push_back(&d);
    double w_max = 0;
    std::vector<double> omega;
    Eigen::MatrixXcd H(0, static_cast<Eigen::Index>(dofs.size()));
    rep.wave_variance = 0;
    for (const waves::WaveComponents* dir : directions) {
      const auto& comps = dir->components();
      if (comps.empty()) throw std::invalid_argument("the sea has no wave components");
      std::vector<double> om;
      for (const auto& c : comps) {
        om.push_back(c.omega);
        w_max = std::max(w_max, c.omega);
      }
      Eigen::MatrixXcd h;
      try {
        h = interpolate_excitation(db, dofs, om, dir->heading());
      } catch (const std::invalid_argument& e) {
        if (directions.size() == 1) throw;
        double lo = directions.front()->heading(), hi = lo;
        for (const auto* x : directions) lo = std::min(lo, x->heading()), hi = std::max(hi, x->heading());
        throw std::invalid_argument(fmt::format("{}: a spread sea needs the database's headings to cover {:.4g}° to "
                                                "{:.4g}° (its {} directions)",
                                                e.what(), lo * 180 / std::numbers::pi, hi * 180 / std::numbers::pi,
                                                directions.size()));
      }
      for (std::size_t c = 0; c < comps.size(); ++c) h.row(static_cast<Eigen::Index>(c)) *= dir->complex_amplitude(c);
      H.conservativeResize(H.rows() + h.rows(), Eigen::NoChange);
      H.bottomRows(h.rows()) = h;
      omega.insert(omega.end(), om.begin(), om.end());
      rep.wave_variance += dir->variance();
    }
    const double steps = 2 * std::numbers::pi / (w_max * time_step);
    if (steps < options.min_steps_per_period)
      throw std::invalid_argument(fmt::format("time step {} s is too long for the highest wave component "
                                              "(ω = {:.6g} rad/s, period {:.4g} s: {:.3g} steps per period, fewer than the "
                                              "{:g} required)",
                                              time_step, w_max, 2 * std::numbers::pi / w_max, steps,
                                              options.min_steps_per_period));
    model.elements.push_back(std::make_shared<WaveExcitationForce>("wave_excitation", model_bodies, omega, H, sea->ramp));
    rep.n_components = static_cast<int>(omega.size());
    rep.n_directions = static_cast<int>(directions.size());
    if (spectrum) {
      const waves::SpectralMoments all = waves::spectrum_moments(*spectrum);
      const std::vector<double> grid{rep.band_lo, rep.band_hi}, ones{1.0, 1.0};
      const waves::SpectralMoments in = waves::response_moments(grid, ones, *spectrum, std::nullopt, 400);
      rep.spectrum_fraction_in_band = all.m0 > 0 ? in.m0 / all.m0 : 1.0;
      if (rep.spectrum_fraction_in_band < 0.99)
        rep.warnings.push_back(fmt::format("{:.1f} % of the spectrum's m0 lies inside the database's band {:.4g}-{:.4g} "
                                           "rad/s; the rest is not simulated",
                                           100 * rep.spectrum_fraction_in_band, rep.band_lo, rep.band_hi));
    }
    // Drift: Newman's approximation per direction (pairs of components of different
    // directions are left out: the database has no bidirectional drift).
    if (options.drift && db.drift_force.size() == db.omegas.size() && !db.drift_force.empty()) {
      for (std::size_t k = 0; k < directions.size(); ++k) {
        const auto& comps = directions[k]->components();
        const double beta = directions[k]->heading();
        const HeadingBracket hb = bracket_heading(db, beta);
        Eigen::MatrixXd D(static_cast<Eigen::Index>(comps.size()), static_cast<Eigen::Index>(dofs.size()));
        for (std::size_t j = 0; j < dofs.size(); ++j) {
          const std::vector<double> v = drift_at(db, dofs[j], hb, comps);
          for (std::size_t c = 0; c < comps.size(); ++c) D(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(j)) = v[c];
        }
        std::vector<std::vector<hydro::WaveComponent>> per_body;
        for (const FloatingBody& b : bodies) {
          const mbd::Vec3 p = database_cog(db, b.database_body);
          std::vector<hydro::WaveComponent> cs;
          for (const auto& c : comps)
            cs.push_back({c.omega, c.amplitude, c.phase - c.k * (p.x() * std::cos(beta) + p.y() * std::sin(beta))});
          per_body.push_back(std::move(cs));
        }
        const std::string name = k == 0 ? "wave_drift" : fmt::format("wave_drift_{}", k + 1);
        model.elements.push_back(std::make_shared<WaveDriftForce>(name, model_bodies, per_body, D, sea->ramp));
      }
      rep.drift_used = true;
    }
  }
  rep.setup_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

}  // namespace abreast::timedomain
