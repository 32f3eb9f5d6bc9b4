// Shared by the floating-body time-domain tests: the databases the ctest fixture
// `timedomain_databases` writes with `abreast solve` (tests/timedomain/data/*.yaml), a scenario
// run through the library (io::parse_scenario + mbd::Simulator; a callback per recorded step),
// the least-squares fit of a steady harmonic a cos ωt + b sin ωt + c to a record, and the
// database's A(ω), B(ω) interpolated linearly between its frequencies.
#pragma once

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "io/dataset.hpp"
#include "io/scenario_yaml.hpp"
#include "mbd/simulator.hpp"

namespace abreast::test {

/// Folder of the fixture's databases (td_barge.nc, td_two_barges.nc).
inline std::filesystem::path database_dir() { return ABREAST_TD_DATABASES; }

/// The external stiffness and damping both the case files (tests/timedomain/data) and the
/// scenarios use, per barge, diagonal: surge, sway, heave, roll, pitch, yaw.
inline const double kExternalStiffness[6] = {150, 150, 0, 0, 0, 75};
inline const double kExternalDamping[6] = {150, 150, 0, 10, 0, 70};

inline std::string diag6(const double* d) {
  std::string s = "[";
  for (int i = 0; i < 6; ++i) {
    s += i ? ", [" : "[";
    for (int j = 0; j < 6; ++j) s += (j ? ", " : "") + std::to_string(i == j ? d[i] : 0.0);
    s += "]";
  }
  return s + "]";
}

/// Scenario text: the named database bodies floating (same names), the external springs as a
/// `linear` element and the external dampers as viscous damping (both also in the database's
/// RAO), `extra` appended (waves: ..., simulation keys are given here). `body_keys`, when
/// given, adds keys to each body's map in order (e.g. "velocity: [0, 0, 0.01]"; "" for none);
/// `hydro_keys` adds keys to the hydrodynamics map (e.g. "state_space_tolerance: 0.001").
inline std::string floating_scenario(const std::string& database, const std::vector<std::string>& bodies,
                                     const std::string& radiation, double dt, double duration,
                                     const std::string& extra, const std::vector<std::string>& body_keys = {},
                                     const std::string& hydro_keys = "") {
  std::string s = "simulation: {duration: " + std::to_string(duration) + ", time_step: " + std::to_string(dt) +
                  ", output_step: " + std::to_string(dt) + "}\n";
  s += "hydrodynamics: {database: '" + (database_dir() / database).string() + "', radiation: " + radiation +
       (hydro_keys.empty() ? "" : ", " + hydro_keys) + "}\n";
  s += "bodies:\n";
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const std::string more = i < body_keys.size() && !body_keys[i].empty() ? ", " + body_keys[i] : "";
    s += "  - {name: " + bodies[i] + ", hydrodynamic_body: " + bodies[i] + ", viscous_damping: {linear: " +
         diag6(kExternalDamping) + "}" + more + "}\n";
  }
  s += "forces:\n";
  for (const auto& b : bodies)
    s += "  - {type: linear, name: ext_" + b + ", bodies: [" + b + "], stiffness: " + diag6(kExternalStiffness) + "}\n";
  return s + extra;
}

/// Motion of every body (6 DOFs: COG displacement, rotation vector of R R₀ᵀ) at every step.
struct Record {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> x;  // 6 × bodies per time
};

inline Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd a(R);
  return a.angle() * a.axis();
}

/// Runs the scenario, recording every `every`-th step from t ≥ t_from; `each(sim)` is called
/// at every recorded step (after the motion is recorded).
template <class Each>
inline Record run(const io::Scenario& sc, double t_from, int every, Each&& each) {
  mbd::Simulator sim(sc.model, sc.options);
  const auto n_steps = static_cast<long>(std::lround(sc.duration / sc.options.time_step));
  std::vector<Eigen::Vector3d> c0;
  std::vector<Eigen::Matrix3d> R0;
  for (const auto& b : sc.model.bodies) c0.push_back(b.position), R0.push_back(b.orientation.toRotationMatrix());
  Record r;
  const std::size_t nb = sc.model.bodies.size();
  for (long k = 1; k <= n_steps; ++k) {
    sim.step();
    if (sim.time() < t_from - 1e-12 || k % every) continue;
    Eigen::VectorXd x(6 * static_cast<Eigen::Index>(nb));
    for (std::size_t b = 0; b < nb; ++b) {
      const auto& s = sim.state()[b];
      x.segment<3>(6 * static_cast<Eigen::Index>(b)) = s.position - c0[b];
      x.segment<3>(6 * static_cast<Eigen::Index>(b) + 3) = rotation_vector(s.orientation.toRotationMatrix() * R0[b].transpose());
    }
    r.t.push_back(sim.time());
    r.x.push_back(x);
    each(sim);
  }
  return r;
}

inline Record run(const io::Scenario& sc, double t_from, int every = 1) {
  return run(sc, t_from, every, [](const mbd::Simulator&) {});
}

/// Index of the simulator's force element named `name` (−1 if none).
inline int element_index(const mbd::Simulator& sim, const std::string& name) {
  for (int f = 0; f < sim.element_count(); ++f)
    if (sim.element(f).name() == name) return f;
  return -1;
}

/// Complex amplitude X of x(t) ≈ Re{X e^{−iωt}} + c by least squares (X = a + i b for
/// a cos ωt + b sin ωt).
inline std::complex<double> harmonic(const Record& r, int dof, double omega) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(r.t.size()), 3);
  Eigen::VectorXd y(A.rows());
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    const double t = r.t[static_cast<std::size_t>(i)];
    A(i, 0) = std::cos(omega * t);
    A(i, 1) = std::sin(omega * t);
    A(i, 2) = 1.0;
    y[i] = r.x[static_cast<std::size_t>(i)][dof];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(y);
  return {c[0], c[1]};
}

/// Index of the database frequency closest to ω.
inline std::size_t omega_index(const io::Dataset& d, double omega) {
  std::size_t best = 0;
  for (std::size_t w = 0; w < d.omegas.size(); ++w)
    if (std::abs(d.omegas[w] - omega) < std::abs(d.omegas[best] - omega)) best = w;
  return best;
}

/// A database matrix (added_mass, radiation_damping) at ω by linear interpolation between the
/// two finite database frequencies around it (ω inside the finite band).
inline Eigen::MatrixXd interpolate(const io::Dataset& d, const std::vector<Eigen::MatrixXd>& m, double omega) {
  std::size_t lo = d.omegas.size(), hi = d.omegas.size();
  for (std::size_t w = 0; w < d.omegas.size(); ++w) {
    if (!(d.omegas[w] > 0) || !std::isfinite(d.omegas[w])) continue;
    if (d.omegas[w] <= omega && (lo == d.omegas.size() || d.omegas[w] > d.omegas[lo])) lo = w;
    if (d.omegas[w] >= omega && (hi == d.omegas.size() || d.omegas[w] < d.omegas[hi])) hi = w;
  }
  if (lo == d.omegas.size() || hi == d.omegas.size()) throw std::out_of_range("ω outside the database's band");
  if (lo == hi) return m[lo];
  const double t = (omega - d.omegas[lo]) / (d.omegas[hi] - d.omegas[lo]);
  return (1 - t) * m[lo] + t * m[hi];
}

inline std::size_t heading_index(const io::Dataset& d, double heading_deg) {
  std::size_t best = 0;
  for (std::size_t h = 0; h < d.headings.size(); ++h)
    if (std::abs(d.headings[h] - heading_deg * M_PI / 180) < std::abs(d.headings[best] - heading_deg * M_PI / 180)) best = h;
  return best;
}

}  // namespace abreast::test
