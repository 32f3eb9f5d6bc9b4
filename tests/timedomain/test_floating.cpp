// Floating bodies in the time domain against the frequency domain (issue 11, "Done when" 1):
// regular waves at 8 frequencies across the band (3-10 rad/s: the barge's roll and pitch
// resonances near 5.8 and 6 rad/s and the pair's gap modes near 7 rad/s included), heading
// 45° so that every DOF moves; the steady-state complex amplitude of every DOF (fitted over
// the last 12 s of 40 s, ramp 5 s) against the frequency-domain RAO for the same masses,
// external springs and dampers (tests/timedomain/data), within 1 % in amplitude and 0.02 rad
// in phase, with the direct convolution and with the state-space memory:
//  - single barge: against the RAO `abreast solve` wrote (the database's own A(ω), B(ω));
//  - the coupled two-barge pair (12 DOFs, 0.12 m gap), convolution: against the RAO
//    `abreast solve` wrote, and against the RAO of the same frequency-domain equation with the
//    radiation coefficients the kernels represent, A∞ − (1/ω)∫K sin ωt dt and ∫K cos ωt dt
//    (separates the stepping from the database's consistency);
//  - the pair, state space: against the RAO `abreast solve` wrote and against the RAO of its
//    fit's K(iω), with state_space_tolerance 0.001 and state_space_max_order 80 (1,866 states;
//    the fit is made once for the 8 runs, state_space.hpp's reuse). The default fit (1 % L2 per
//    kernel entry, at most 24 states) does not converge on the sway kernels (2.6 %) and its RAO
//    is 4.5 % and 0.099 rad off the database's (barge2 roll at 6 rad/s; predicted from the
//    fit's K(iω)); ≤ 60 states: 0.87 % and 0.017 rad (docs/theory_timedomain.md §8).
// The pair's database here is td_two_barges_resolved.nc, tabulated every 0.1 rad/s (0.05 over
// the gap modes): the kernels' memory (26 s) needs π/Δω ≥ 26 s; on td_two_barges.nc (0.2 rad/s
// outside the gap modes, π/Δω = 15.7 s) the convolution misses its database's RAO by 3.2 % and
// 0.023 rad (tests/timedomain/data/td_two_barges_resolved.yaml says why two files).
// DOFs whose RAO is below 1 % of the largest of its kind (translations m/m, rotations rad/m)
// are checked in absolute terms instead (|X − RAO| ≤ 1 % of that largest value).
// Amplitude 1 mm: the engine's kinematics are exact for large rotations, the hydrodynamic
// matrices are not, so at 1 cm the products of pitch and yaw shift roll by 0.5 % (measured).
// Measured (h = 5 ms; docs/theory_timedomain.md §8): single barge worst 0.45 % and 0.004 rad
// (convolution), 0.6 % and 0.016 rad (state space); the pair with the convolution 0.98 % and
// 0.0066 rad against the database's RAO (barge2 yaw at 10 rad/s, from A: Ogilvie's A∞ of the
// yaw coupling drifts by 0.5 kg·m² over 0.4-10 rad/s on a 0.05 rad/s grid, the database's own
// inconsistency; likely the band's end: solved beyond 14 rad/s, the sway B has a peak of
// 300 kg/s near 16 rad/s that the power-law tail cannot know), 0.24 % and 0.002 rad against the
// kernels' RAO; state space 0.94 % and 0.0081 rad against the database's RAO (barge2 surge at
// 5.8 rad/s), 0.26 % and 0.0013 rad against its fit's RAO. CPU: the pair's state-space sweep
// 4.5 s (12.3 s before with the default fit refitted per run, 1.4 s a fit).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hydro/motion.hpp"
#include "timedomain/floating_support.hpp"
#include "timedomain/kernels.hpp"

namespace {

using abreast::test::database_dir;
using abreast::test::floating_scenario;

constexpr double kAmplitude = 1e-3;         // m: linear regime (see the file header)
constexpr double kDt = 0.005;               // s: 25+ steps per period at 10 rad/s (and 0.05 ωh)
constexpr double kDuration = 40.0, kFitFrom = 28.0;  // s: transients ≤ e^{-12} by 28 s (ζω ≥ 0.5/s)
constexpr double kAmplitudeTol = 0.01, kPhaseTol = 0.02;  // the criterion
constexpr double kSmall = 0.01;             // of the largest RAO of the kind: judged in absolute terms

struct Worst {
  double amplitude = 0, phase = 0;
  std::string where;
};

// database: assert against the database's RAO; kernels: against the kernels' RAO (printing the
// database's); both: assert against both.
enum class Reference { database, kernels, both };

// The RAO (headings × n) of the frequency-domain equation with the radiation coefficients the
// time domain represents at ω (file header), for the scenario's floating bodies.
Eigen::MatrixXcd kernel_rao(const abreast::io::Scenario& sc, const abreast::io::Dataset& d, std::size_t w,
                            const std::string& radiation) {
  const auto& rep = sc.floating->report;
  const double omega = d.omegas[w];
  Eigen::MatrixXd A, B;
  if (radiation == "state_space") {
    const Eigen::MatrixXcd k = rep.fit->transfer(omega);  // B + iω(A − A∞)
    B = k.real();
    A = rep.added_mass_infinite + k.imag() / omega;
  } else {
    B = abreast::timedomain::cosine_transform(rep.kernels, {omega}).front();
    A = rep.added_mass_infinite - abreast::timedomain::sine_transform(rep.kernels, {omega}).front() / omega;
  }
  const int n = d.n_dofs();
  abreast::hydro::MotionModel m = abreast::hydro::make_motion_model(d.inertia_matrix, d.hydrostatic_stiffness);
  for (int k = 0; k < n; ++k) {
    m.external_stiffness(k, k) = abreast::test::kExternalStiffness[k % 6];
    m.external_damping(k, k) = abreast::test::kExternalDamping[k % 6];
  }
  const Eigen::MatrixXcd F = d.froude_krylov[w] + d.diffraction[w];
  return abreast::hydro::solve_motion(m, omega, A, B, F).rao;
}

// Runs the regular wave at ω and compares every DOF with the reference RAO; `assert_it`
// false: only the worst is recorded.
void compare(const std::string& database, const std::vector<std::string>& bodies, const std::string& radiation,
             const std::string& hydro_keys, double omega, double heading_deg, Reference ref, Worst& worst,
             Worst& worst_database) {
  const abreast::io::Dataset d = abreast::io::read_netcdf(database_dir() / database);
  const std::string waves = fmt::format("waves: {{type: regular, amplitude: {}, omega: {}, heading_deg: {}, ramp: 5.0}}\n",
                                        kAmplitude, omega, heading_deg);
  const auto sc = abreast::io::parse_scenario(
      floating_scenario(database, bodies, radiation, kDt, kDuration, waves, {}, hydro_keys), "td_test.yaml");
  const abreast::test::Record r = abreast::test::run(sc, kFitFrom);
  const std::size_t w = abreast::test::omega_index(d, omega), h = abreast::test::heading_index(d, heading_deg);
  ASSERT_NEAR(d.omegas[w], omega, 1e-9) << "the test frequencies are database frequencies";
  ASSERT_EQ(d.rao.size(), d.omegas.size()) << "the database has RAOs";
  ASSERT_EQ(d.n_dofs(), static_cast<int>(6 * bodies.size())) << "every database body floats";
  const Eigen::MatrixXcd kernels = kernel_rao(sc, d, w, radiation);
  const int n = d.n_dofs();
  for (const bool against_database : {true, false}) {
    if (!against_database && ref == Reference::database) continue;
    const bool asserted = ref == Reference::both || against_database == (ref == Reference::database);
    Worst& out = against_database ? worst_database : worst;
    double largest[2] = {0, 0};  // translations, rotations
    const auto rao = [&](int k) { return against_database ? d.rao[w](h, k) : kernels(h, k); };
    for (int k = 0; k < n; ++k) largest[(k % 6) / 3] = std::max(largest[(k % 6) / 3], std::abs(rao(k)));
    for (int k = 0; k < n; ++k) {
      const std::complex<double> fd = rao(k);
      const std::complex<double> td = abreast::test::harmonic(r, k, omega) / kAmplitude;
      const double big = largest[(k % 6) / 3];
      const std::string where = fmt::format("{} ω = {} {} (vs {})", radiation, omega,
                                            d.dof_names[static_cast<std::size_t>(k)],
                                            against_database ? "database RAO" : "kernels' RAO");
      if (std::abs(fd) < kSmall * big) {
        if (asserted) {
          EXPECT_LE(std::abs(td - fd), kAmplitudeTol * big) << where << ": TD " << td << " FD " << fd;
        }
        continue;
      }
      const double da = std::abs(td) / std::abs(fd) - 1.0, dp = std::arg(td / fd);
      if (asserted) {
        EXPECT_LE(std::abs(da), kAmplitudeTol) << where << ": |TD| " << std::abs(td) << " |FD| " << std::abs(fd);
        EXPECT_LE(std::abs(dp), kPhaseTol) << where << ": phase difference " << dp;
      }
      if (std::abs(da) > out.amplitude) out.amplitude = std::abs(da), out.where = where;
      out.phase = std::max(out.phase, std::abs(dp));
    }
  }
}

const std::vector<double> kOmegas = {3.0, 4.0, 5.0, 5.8, 6.0, 7.0, 8.0, 10.0};

void sweep(const std::string& database, const std::vector<std::string>& bodies, const std::string& radiation,
           Reference ref, const std::string& hydro_keys = "") {
  Worst worst, worst_database;
  for (double w : kOmegas) compare(database, bodies, radiation, hydro_keys, w, 45.0, ref, worst, worst_database);
  std::printf("%s, %s: against the database's RAO worst amplitude %.3g %% (%s), phase %.3g rad\n", database.c_str(),
              radiation.c_str(), 100 * worst_database.amplitude, worst_database.where.c_str(), worst_database.phase);
  if (ref != Reference::database)
    std::printf("%s, %s: against the kernels' RAO worst amplitude %.3g %% (%s), phase %.3g rad\n", database.c_str(),
                radiation.c_str(), 100 * worst.amplitude, worst.where.c_str(), worst.phase);
}

TEST(FloatingTimeDomain, SingleBargeEqualsFrequencyDomainWithConvolution) {
  sweep("td_barge.nc", {"barge"}, "convolution", Reference::database);
}

TEST(FloatingTimeDomain, SingleBargeEqualsFrequencyDomainWithStateSpace) {
  sweep("td_barge.nc", {"barge"}, "state_space", Reference::database);
}

TEST(FloatingTimeDomain, CoupledBargesEqualFrequencyDomainWithConvolution) {
  sweep("td_two_barges_resolved.nc", {"barge1", "barge2"}, "convolution", Reference::both);
}

TEST(FloatingTimeDomain, CoupledBargesEqualFrequencyDomainWithStateSpace) {
  sweep("td_two_barges_resolved.nc", {"barge1", "barge2"}, "state_space", Reference::both,
        "state_space_tolerance: 0.001, state_space_max_order: 80");
}

}  // namespace
