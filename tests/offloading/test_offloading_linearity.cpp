// The reference job's linearity (issue 14, "Done when" 2): in a small regular wave the ships'
// motions equal the coupled frequency-domain RAO with the connections linearised as external
// stiffness, within 3 %.
// Case: examples/offloading/offloading.yaml (coarse database, arms, hawsers, fenders, 8 chains)
// with a regular wave of a = 0.1 m from 165° instead of the JONSWAP sea, ramp 60 s, 1200 s, the
// slow-drift element off (hydrodynamics.drift: false: its mean load ∝ a² is second order, not
// in the RAO, and its onset would ring the slow moored modes, periods of minutes and lightly
// damped, which a fit over a finite window would take up). The run starts from the static
// equilibrium (study/equilibrium.hpp) and the study linearises the connections there
// (study/linearise.hpp: SimulationResult::connection_stiffness).
// Time domain: each DOF's complex amplitude X_TD by least squares, x(t) ≈ Re{a X e^{−iωt}} + c
// over 400–1200 s (the COG's displacement and roll, pitch, yaw of the record's `motion`; the
// database's DOFs are about the COG). Transients: the fit over the last half of that window is
// printed beside it (within 0.3 % on the judged DOFs).
// Frequency domain: hydro::solve_motion with M the database's inertia (mass: displaced — the
// run's bodies take it, timedomain::database_rigid_mass), C the database's hydrostatics, C_ext
// the linearisation, B_ext the bodies' viscous_damping (linear), F = FK + diffraction at the
// database's ω (0.6 and 0.8 rad/s are on its grid: no interpolation on either side) and 165°,
// and two radiations, each asserted: (1) the database's own A(ω), B(ω) (the reference);
// (2) the radiation the time domain represents — A∞ − (1/ω)∫K sin ωt dt, ∫K cos ωt dt (as
// tests/timedomain/test_floating_coupling.cpp) — which isolates the connections from the
// database's consistency. The two agree because the database is Kramers–Kronig consistent with
// the 400 s memory (examples/offloading/bem_coarse.yaml: the gap's resonances near 0.75 rad/s
// resolved by a 0.00625 rad/s step, lids at full strength; docs/offloading.md "Linearity":
// the database of before, 0.1–1.2 rad/s every 0.05 with a 63 s memory, missed its own A, B by
// 20 % and 185 % in the carrier's sway).
// Asserted per ship, per kind (translations, rotations), against each reference Y: DOFs at or
// above kSmall = 5 % of the largest |Y| of their kind on that ship within 3 % in amplitude (the
// issue's tolerance) and 0.03 rad in phase; the others |X_TD − Y| ≤ 3 % of that largest. At
// 0.6 rad/s the connections matter: with C_ext = 0 some judged DOF misses the run by more than
// 3 % (asserted). The wave is small: the fenders stay in contact, the hawsers taut (asserted
// over the whole record).
// Linearisation checked independently: the fenders' sway stiffness on the carrier against
// 4 k n_y² (k = 1.2e6 N/m, the first slope of their curve, n the FLNG's plane normal at rest),
// and the lines' translational block on the FLNG against the analytic stiffness of the elastic
// catenary (the implicit derivative of Jonkman's grounded form, catenary.hpp, plus H/X
// transversally) at each line's settled geometry.
// Measured (2026-12-25, the committed database): ω = 0.6: against the database's A, B worst
// 2.08 % (FLNG roll) / 0.009 rad; against the kernels' 0.88 % (FLNG yaw) / 0.014 rad (FLNG
// pitch); without C_ext 16.6 % (FLNG roll). ω = 0.8: database 1.12 % (FLNG roll) / 0.026 rad
// (FLNG yaw: the tightest margin), kernels 0.80 % (FLNG pitch) / 0.008 rad; without C_ext
// 1.5 %. On the database of before (63 s memory): kernels 1.15 % / 0.59 %, database 20 % /
// 185 % (carrier sway). Fenders 2.3e-12, lines 8.1e-10.
// CPU: about 23 s per frequency on the loaded VM (45 s for the two; the equilibrium's
// relaxation and the run both step the 400 s radiation memory; 13 s with the 63 s one); the
// 0.6 run also carries the checks of the linearisation (one ctest process per test).
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <memory>
#include <utility>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "hydro/motion.hpp"
#include "io/scenario_yaml.hpp"
#include "mbd/curve.hpp"
#include "mooring/catenary.hpp"
#include "mooring/line.hpp"
#include "study/linearise.hpp"
#include "study/simulation_study.hpp"
#include "timedomain/kernels.hpp"

namespace {

using abreast::mbd::Vec3;
using cd = std::complex<double>;

constexpr double kAmplitude = 0.1;     // m: the small wave
constexpr double kHeadingDeg = 165.0;  // the reference job's
constexpr double kTolerance = 0.03;    // the 3 %
constexpr double kPhaseTolerance = 0.03;  // rad
constexpr double kSmall = 0.05;        // DOFs below this fraction of their kind's largest: judged absolutely
constexpr double kDuration = 1200.0, kRamp = 60.0, kFitFrom = 400.0;  // s

std::string read_case() {
  const std::string file = std::string(ABREAST_SOURCE_DIR) + "/examples/offloading/offloading.yaml";
  std::ifstream in(file);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

void replace(std::string& text, const std::string& what, const std::string& with) {
  const std::size_t at = text.find(what);
  if (at == std::string::npos) throw std::runtime_error("offloading.yaml: no '" + what + "'");
  text.replace(at, what.size(), with);
}

// The reference case with a regular wave of ω (rad/s) instead of the JONSWAP sea, the
// slow-drift element off, run for `duration` s with the wave ramped over `ramp` s.
abreast::io::Scenario regular_case(double omega, double duration, double ramp) {
  std::string text = read_case();
  replace(text, "duration: 600.0", fmt::format("duration: {}", duration));
  replace(text, "  radiation: convolution\n", "  radiation: convolution\n  drift: false\n");
  const std::size_t w0 = text.find("\nwaves:"), w1 = text.find("\noutput_points:");
  if (w0 == std::string::npos || w1 == std::string::npos) throw std::runtime_error("offloading.yaml: no waves section");
  text.replace(w0, w1 - w0,
               fmt::format("\nwaves: {{type: regular, amplitude: {}, omega: {}, heading_deg: {}, ramp: {}}}", kAmplitude, omega,
                           kHeadingDeg, ramp));
  return abreast::io::parse_scenario(text, std::string(ABREAST_SOURCE_DIR) + "/examples/offloading/offloading.yaml");
}

// Least-squares fit of x(t) ≈ Re{X e^{−iωt}} + c over the records with t ≥ t_from.
cd harmonic(const abreast::io::SimulationRecord& r, std::size_t nb, std::size_t i, double omega, double t_from) {
  std::vector<std::size_t> rows;
  for (std::size_t k = 0; k < r.time.size(); ++k)
    if (r.time[k] >= t_from) rows.push_back(k);
  Eigen::MatrixXd A(static_cast<Eigen::Index>(rows.size()), 3);
  Eigen::VectorXd y(A.rows());
  for (Eigen::Index j = 0; j < A.rows(); ++j) {
    const std::size_t k = rows[static_cast<std::size_t>(j)];
    A(j, 0) = std::cos(omega * r.time[k]);
    A(j, 1) = std::sin(omega * r.time[k]);
    A(j, 2) = 1.0;
    y[j] = r.motion[k * nb * 6 + i];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(y);
  return {c[0], c[1]};
}

std::size_t nearest(const std::vector<double>& v, double x) {
  std::size_t best = 0;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (std::abs(v[k] - x) < std::abs(v[best] - x)) best = k;
  return best;
}

// One run of the regular wave at ω (cached: the equilibrium is most of its cost).
struct CaseRun {
  abreast::io::Scenario scenario;
  abreast::study::SimulationResult result;
};
const CaseRun& run_at(double omega) {
  static std::vector<std::pair<double, std::unique_ptr<CaseRun>>> cache;
  for (const auto& [w, r] : cache)
    if (w == omega) return *r;
  abreast::io::Scenario sc = regular_case(omega, kDuration, kRamp);
  abreast::study::SimulationResult res = abreast::study::run_simulation(sc);
  auto r = std::make_unique<CaseRun>(CaseRun{std::move(sc), std::move(res)});
  cache.emplace_back(omega, std::move(r));
  return *cache.back().second;
}

// Index of the record's force element `name`.
std::size_t element_of(const abreast::io::SimulationRecord& r, const std::string& name) {
  const auto it = std::find(r.force_elements.begin(), r.force_elements.end(), name);
  if (it == r.force_elements.end()) throw std::runtime_error("no force element " + name);
  return static_cast<std::size_t>(it - r.force_elements.begin());
}

void linearity(double omega, bool connections_matter) {
  const CaseRun& run = run_at(omega);
  const abreast::io::Scenario& sc = run.scenario;
  const abreast::study::SimulationResult& res = run.result;
  for (const auto& w : res.summary.warnings) EXPECT_EQ(w.find("equilibrium"), std::string::npos) << w;
  ASSERT_TRUE(res.connection_stiffness.has_value());
  const auto& db = sc.floating->database;
  const int n = db.n_dofs();
  ASSERT_EQ(n, 12);
  const std::size_t w = nearest(db.omegas, omega), h = nearest(db.headings, kHeadingDeg * M_PI / 180);
  ASSERT_NEAR(db.omegas[w], omega, 1e-9) << "a database frequency (no interpolation on either side)";
  ASSERT_NEAR(db.headings[h], kHeadingDeg * M_PI / 180, 1e-6);
  for (std::size_t fb = 0; fb < sc.floating->bodies.size(); ++fb)
    ASSERT_EQ(sc.floating->bodies[fb].database_body, static_cast<int>(fb)) << "floating bodies in database order";

  // The contacts stay closed and the hawsers taut over the whole record (else the wave is not small).
  const abreast::io::SimulationRecord& r = res.record;
  const std::size_t ne = r.force_elements.size(), nt = r.time.size();
  for (const char* name : {"fender1", "fender2", "fender3", "fender4", "breast_fwd", "spring_fwd", "spring_aft", "breast_aft"}) {
    const std::size_t e = element_of(r, name);
    double lo = INFINITY, hi = 0;
    for (std::size_t k = 0; k < nt; ++k) lo = std::min(lo, r.element_force[k * ne + e]), hi = std::max(hi, r.element_force[k * ne + e]);
    std::printf("w %.2f %-10s force %.4g ... %.4g N\n", omega, name, lo, hi);
    EXPECT_GT(lo, 0.0) << name << " leaves contact / goes slack";
  }

  // Frequency domain: Z(ω) X = F with M, C of the database, C_ext linearised, B_ext the
  // viscous damping; the radiation the time domain represents (kernels and A∞) and, printed,
  // the database's A(ω), B(ω); and without C_ext (what the connections change).
  abreast::hydro::MotionModel m = abreast::hydro::make_motion_model(db.inertia_matrix, db.hydrostatic_stiffness);
  m.external_stiffness = res.connection_stiffness->stiffness;
  for (const auto& b : sc.floating->bodies)
    m.external_damping.block<6, 6>(6 * b.database_body, 6 * b.database_body) = b.linear_damping;
  const Eigen::MatrixXcd F = (db.froude_krylov[w] + db.diffraction[w]).row(static_cast<Eigen::Index>(h));
  const auto& rep = sc.floating->report;
  const Eigen::MatrixXd Bk = abreast::timedomain::cosine_transform(rep.kernels, {omega}).front();
  const Eigen::MatrixXd Ak = rep.added_mass_infinite - abreast::timedomain::sine_transform(rep.kernels, {omega}).front() / omega;
  const Eigen::MatrixXcd X = abreast::hydro::solve_motion(m, omega, Ak, Bk, F).rao;
  // How far the time domain's radiation is from the database's at ω (the carrier's sway row and the FLNG's roll, yaw).
  for (int i : {1 + 6, 3, 5})
    std::printf("w %.2f radiation row %-11s: max |A_k - A_db| %.3g of max |A_db| %.3g; max |B_k - B_db| %.3g of max |B_db| %.3g\n", omega,
                db.dof_names[static_cast<std::size_t>(i)].c_str(), (Ak.row(i) - db.added_mass[w].row(i)).cwiseAbs().maxCoeff(),
                db.added_mass[w].row(i).cwiseAbs().maxCoeff(), (Bk.row(i) - db.radiation_damping[w].row(i)).cwiseAbs().maxCoeff(),
                db.radiation_damping[w].row(i).cwiseAbs().maxCoeff());
  const Eigen::MatrixXcd Xdb = abreast::hydro::solve_motion(m, omega, db.added_mass[w], db.radiation_damping[w], F).rao;
  abreast::hydro::MotionModel m0 = m;
  m0.external_stiffness.setZero();
  const Eigen::MatrixXcd X0 = abreast::hydro::solve_motion(m0, omega, Ak, Bk, F).rao;

  // Judged against each reference RAO Y (the kernels' X and the database's Xdb), per ship and
  // kind, the kind's largest |Y| setting which DOFs are judged relatively.
  const std::size_t nb = r.bodies.size();
  struct Worst {
    double amplitude = 0, phase = 0;
  };
  auto judge = [&](const Eigen::MatrixXcd& Y, const char* against) {
    Worst wst;
    for (const auto& b : sc.floating->bodies) {
      double largest[2] = {0, 0};
      for (int k = 0; k < 6; ++k) largest[k / 3] = std::max(largest[k / 3], std::abs(Y(0, 6 * b.database_body + k)));
      for (int k = 0; k < 6; ++k) {
        const int i = 6 * b.database_body + k;
        const std::size_t col = static_cast<std::size_t>(b.model_body) * 6 + static_cast<std::size_t>(k);
        const cd td = harmonic(r, nb, col, omega, kFitFrom) / kAmplitude, fd = Y(0, i);
        const std::string where = fmt::format("ω = {} {} against {}", omega, db.dof_names[static_cast<std::size_t>(i)], against);
        if (std::abs(fd) < kSmall * largest[k / 3]) {
          EXPECT_LE(std::abs(td - fd), kTolerance * largest[k / 3]) << where << ": TD " << td << " FD " << fd;
          continue;
        }
        const double da = std::abs(td) / std::abs(fd) - 1, dp = std::arg(td / fd);
        EXPECT_LE(std::abs(da), kTolerance) << where << ": |TD| " << std::abs(td) << " |FD| " << std::abs(fd);
        EXPECT_LE(std::abs(dp), kPhaseTolerance) << where << ": phase difference " << dp;
        wst.amplitude = std::max(wst.amplitude, std::abs(da));
        wst.phase = std::max(wst.phase, std::abs(dp));
      }
    }
    return wst;
  };
  double worst_without = 0;
  for (const auto& b : sc.floating->bodies) {
    double largest[2] = {0, 0};
    for (int k = 0; k < 6; ++k) largest[k / 3] = std::max(largest[k / 3], std::abs(X(0, 6 * b.database_body + k)));
    for (int k = 0; k < 6; ++k) {
      const int i = 6 * b.database_body + k;
      const std::size_t col = static_cast<std::size_t>(b.model_body) * 6 + static_cast<std::size_t>(k);
      const cd td = harmonic(r, nb, col, omega, kFitFrom) / kAmplitude;
      const cd td2 = harmonic(r, nb, col, omega, 0.5 * (kFitFrom + kDuration)) / kAmplitude;
      const cd fd = X(0, i);
      const double rel = std::abs(fd) / largest[k / 3];
      const double da = std::abs(td) / std::abs(fd) - 1, dp = std::arg(td / fd);
      const double d0 = std::abs(td) / std::abs(X0(0, i)) - 1, ddb = std::abs(td) / std::abs(Xdb(0, i)) - 1;
      std::printf("w %.2f %-12s |X_FD| %.4g (%.3f of kind max) |X_TD| %.4g: %+.3f %% %+.4f rad (last half %+.3f %%); "
                  "without C_ext %+.2f %%; vs database A, B %+.2f %% %+.4f rad\n",
                  omega, db.dof_names[static_cast<std::size_t>(i)].c_str(), std::abs(fd), rel, std::abs(td), 100 * da, dp,
                  100 * (std::abs(td2) / std::abs(fd) - 1), 100 * d0, 100 * ddb, std::arg(td / Xdb(0, i)));
      if (rel >= kSmall) worst_without = std::max(worst_without, std::abs(d0));
    }
  }
  const Worst wk = judge(X, "the kernels' A, B"), wdb = judge(Xdb, "the database's A(ω), B(ω)");
  std::printf("w %.2f: worst %.3g %% / %.3g rad (kernels' A, B); %.3g %% / %.3g rad (database's A(w), B(w)); "
              "with C_ext = 0 worst %.3g %%\n",
              omega, 100 * wk.amplitude, wk.phase, 100 * wdb.amplitude, wdb.phase, 100 * worst_without);
  // Where the connections matter, without them some judged DOF misses the run by more than the tolerance.
  if (connections_matter) {
    EXPECT_GT(worst_without, kTolerance);
  }
}

// ∂(X, Z)/∂(H, V_F) of Jonkman's elastic catenary resting on a frictionless bed (catenary.hpp):
// X = L − V/w + (H/w) asinh(V/H) + H L/EA, Z = (H/w)(√(1 + (V/H)²) − 1) + V²/(2 EA w).
Eigen::Matrix2d catenary_jacobian(const abreast::mooring::CatenaryLine& c, double H, double V) {
  const double s = V / H, q = std::sqrt(1 + s * s), w = c.weight;
  Eigen::Matrix2d J;
  J(0, 0) = (std::asinh(s) - s / q) / w + c.length / c.EA;
  J(0, 1) = (1 / q - 1) / w;
  J(1, 0) = (1 / q - 1) / w;
  J(1, 1) = s / q / w + V / (c.EA * w);
  return J;
}

// The linearisation at rest against the fenders' slope and the analytic catenary (run at any ω: the rest state is calm).
void check_connection_stiffness(const CaseRun& run) {
  const abreast::io::Scenario& sc = run.scenario;
  const abreast::study::SimulationResult& res = run.result;
  ASSERT_TRUE(res.connection_stiffness.has_value());
  const auto& cs = *res.connection_stiffness;
  const abreast::io::SimulationRecord& r = res.record;
  const int flng = sc.model.body_index("flng"), lngc = sc.model.body_index("lngc");
  ASSERT_EQ(sc.floating->bodies[static_cast<std::size_t>(flng)].database_body, 0);
  ASSERT_EQ(sc.floating->bodies[static_cast<std::size_t>(lngc)].database_body, 1);
  std::printf("loading arms' mass (not in C_ext): %.4g kg\n", cs.arm_mass);

  // Fenders: the carrier's sway stiffness is the curve's first slope (5.4e5 N / 0.45 m in
  // offloading.yaml) × n_y² each, n the FLNG's plane normal (y, tilted by the rest heel only).
  Eigen::MatrixXd fenders = Eigen::MatrixXd::Zero(12, 12), lines = fenders, all = fenders;
  int n_fenders = 0, n_lines = 0;
  for (const auto& e : cs.elements) {
    all += e.stiffness;
    if (e.type == "fender") fenders += e.stiffness, ++n_fenders;
    if (e.type == "mooring_line") lines += e.stiffness, ++n_lines;
  }
  ASSERT_EQ(n_fenders, 4);
  ASSERT_EQ(n_lines, 8);
  EXPECT_EQ(cs.elements.size(), 16u) << "4 hawsers, 4 fenders, 8 lines";
  EXPECT_LE((all - cs.stiffness).cwiseAbs().maxCoeff(), 1e-9 * cs.stiffness.cwiseAbs().maxCoeff());
  for (const char* name : {"fender1", "fender2", "fender3", "fender4"})  // record t = 0: the rest state
    ASSERT_LT(r.element_force[element_of(r, name)], 5.4e5) << name << " on the curve's first segment at rest";
  const double k_fender = 5.4e5 / 0.45;
  const std::size_t fi = static_cast<std::size_t>(flng);
  const double ny = abreast::mbd::Quat(r.orientation[4 * fi], r.orientation[4 * fi + 1], r.orientation[4 * fi + 2],
                                       r.orientation[4 * fi + 3]).toRotationMatrix()(1, 1);  // the plane normal's y at rest
  const double k_yy = fenders(6 + 1, 6 + 1), expected = 4 * k_fender * ny * ny;
  std::printf("fenders: carrier sway stiffness %.9g N/m, 4 k n_y^2 %.9g N/m (%.2e; n_y^2 - 1 = %.2e)\n", k_yy, expected,
              k_yy / expected - 1, ny * ny - 1);
  // Tolerance: the central difference's round-off, ≈ 1e-16 × 5e4 N / 1e-3 m ≈ 1e-11 of k (the curve is linear there).
  EXPECT_NEAR(k_yy, expected, 1e-9 * expected);

  // Lines: the FLNG's translational block against the analytic catenary stiffness at each
  // line's settled anchor–fairlead geometry (the record at t = 0: the rest state):
  // K = u uᵀ ∂H/∂X + u e_zᵀ ∂H/∂Z + e_z uᵀ ∂V/∂X + e_z e_zᵀ ∂V/∂Z + (H/X)(I − u uᵀ − e_z e_zᵀ),
  // u the horizontal unit vector from the anchor to the fairlead, [∂(H, V)/∂(X, Z)] = J⁻¹.
  Eigen::Matrix3d analytic = Eigen::Matrix3d::Zero();
  const std::size_t nn = r.node_line.size();
  int l = 0;
  for (const auto& e : sc.model.elements) {
    const auto* line = dynamic_cast<const abreast::mooring::MooringLine*>(e.get());
    if (!line) continue;
    std::size_t first = nn, last = 0;
    for (std::size_t k = 0; k < nn; ++k)
      if (r.node_line[k] == l) first = std::min(first, k), last = k;
    ++l;
    const Vec3 a(r.node_position[3 * first], r.node_position[3 * first + 1], r.node_position[3 * first + 2]);
    const Vec3 f(r.node_position[3 * last], r.node_position[3 * last + 1], r.node_position[3 * last + 2]);
    const double X = std::hypot(f.x() - a.x(), f.y() - a.y()), Z = f.z() - a.z();
    const auto cat = abreast::mooring::equivalent_catenary(line->spec());
    const auto sol = abreast::mooring::solve_catenary(cat, X, Z);
    ASSERT_GT(sol.grounded_length, 0.0) << "the analytic Jacobian is the grounded form's";
    ASSERT_EQ(cat.seabed_friction, 0.0);
    const Eigen::Matrix2d D = catenary_jacobian(cat, sol.H, sol.V_fairlead).inverse();
    const Vec3 u(Vec3(f.x() - a.x(), f.y() - a.y(), 0.0) / X), ez = Vec3::UnitZ();
    analytic += u * u.transpose() * D(0, 0) + u * ez.transpose() * D(0, 1) + ez * u.transpose() * D(1, 0) +
                ez * ez.transpose() * D(1, 1) + (sol.H / X) * (Eigen::Matrix3d::Identity() - u * u.transpose() - ez * ez.transpose());
  }
  const Eigen::Matrix3d fd = lines.block<3, 3>(0, 0);
  const double err = (fd - analytic).cwiseAbs().maxCoeff() / analytic.cwiseAbs().maxCoeff();
  std::printf("lines: FLNG translational stiffness (N/m)\n  finite differences [%.6g %.6g %.6g; %.6g %.6g %.6g; %.6g %.6g %.6g]\n"
              "  analytic           [%.6g %.6g %.6g; %.6g %.6g %.6g; %.6g %.6g %.6g]\n  max difference %.2e of the largest entry\n",
              fd(0, 0), fd(0, 1), fd(0, 2), fd(1, 0), fd(1, 1), fd(1, 2), fd(2, 0), fd(2, 1), fd(2, 2), analytic(0, 0),
              analytic(0, 1), analytic(0, 2), analytic(1, 0), analytic(1, 1), analytic(1, 2), analytic(2, 0), analytic(2, 1),
              analytic(2, 2), err);
  EXPECT_LT(err, 1e-5);
  // The whole matrix, printed (N/m, N/rad, N·m/m, N·m/rad).
  for (int i = 0; i < 12; ++i) {
    std::printf("C_ext %-12s", cs.dof_names[static_cast<std::size_t>(i)].c_str());
    for (int j = 0; j < 12; ++j) std::printf(" %10.3e", cs.stiffness(i, j));
    std::printf("\n");
  }
}

// One ctest process per test: the 0.6 run carries the checks of the linearisation too.
TEST(OffloadingLinearity, ConnectionStiffnessMatchesFendersAndCatenaryAndRegularWaveAt0_6MatchesCoupledRao) {
  check_connection_stiffness(run_at(0.6));
  linearity(0.6, true);
}
TEST(OffloadingLinearity, RegularWaveAt0_8MatchesCoupledRaoWithLinearisedConnections) { linearity(0.8, false); }

}  // namespace
