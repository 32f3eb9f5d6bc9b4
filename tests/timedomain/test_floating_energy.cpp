// Passivity and the energy budget of floating bodies (issue 11, "Done when" 5), on the
// fixture's single barge and the coupled pair, both radiation methods:
//  1. No waves, every DOF of every body released with an initial velocity (1 cm/s,
//     0.01 rad/s; the pair's barges in different directions), the external springs and
//     dampers of tests/timedomain/data, 15 s at h = 5 ms (E falls to < 1e-5 E0): the total
//     energy E = T + V (Simulator::kinetic_energy + potential_energy: ½vᵀ(M + A∞)v of the mass
//     block, gravity, the hydrostatic element's ½ΔxᵀCΔx − F_b·Δc and the springs') never
//     rises from one step to the next by more than round-off, 1e-12 E0 (E sums terms up to
//     m g Δz ≈ 40 E0 that cancel: round-off ~1e-14 E0); E(t) ≤ E0; and the radiation's work
//     from the start, ∫₀ᵗ P_rad dt, is ≤ 0 at every t (passivity in the time domain).
//     Passivity itself guarantees only the last two: the fluid may give back energy it took,
//     and the symplectic Euler step's energy oscillates by O(ωh) (radiation: none, heave and
//     pitch undamped: rises of 4.6e-4 E0 in a step, measured). Here the damping (ζ ≥ 0.12 at the
//     resonances, 2ζ ≫ ωh) dominates both while E > 1e-5 E0; later, over 30 s, the pair's E
//     rises in some steps by ≤ 4e-9 E0 at E ≈ 1e-7-5e-6 E0 (measured, not asserted).
//     The budget E(t) − E0 = ∫ Σ_e P_nc,e dt (docs/multibody.md "Energy and power"; trapezoid
//     over the steps): its worst error over the run is first order in h (the engine's
//     velocities lag by h/2), so it is checked at h and h/2: ≤ 2e-2 E0 and halving (ratio
//     ≥ 1.8). Before the fix of HydrostaticForce::non_conservative_power it was 42 E0.
//  2. The radiation element alone under a prescribed harmonic motion u(t) = Re(V e^{−iωt}) of
//     all DOFs (V random, complex, fixed seed; switched on at t = 0 from rest), fed to it as
//     the engine does (the velocity at t_k − h/2, h = 5 ms, a whole number of steps per
//     period), ω ≈ 1, 3, 5.8, 8, 12 rad/s: the work it does on the bodies over each of 10
//     periods from the start is ≤ 0 (the first period included: passivity holds for every
//     history from rest). For the single barge at 3-8 rad/s, where its B carries the energy,
//     the work of the 10th period equals the frequency domain's −½ Re(Vᴴ B(ω) V) T (B the
//     database's, interpolated) within 2 % (the kernels give B back within 1 %, the
//     state-space fit K within its 1 % L2 tolerance; printed elsewhere).
//  3. The state-space fit of both databases is passive: passivity_margin ≥ −passivity_tolerance.
// Measured: E never rose in a step (all four cases); max ∫₀ᵗP_rad −6e-4 E0 (barge), −3.9e-4 E0
// (pair); budget 1.16e-2 / 5.8e-3 E0 (barge), 1.15e-2 / 5.75e-3 E0 (pair); the largest work of
// a period −0.70 (barge), −0.75 (pair) of the steady one; barge steady work vs −½VᴴBV T:
// convolution ≤ 0.25 %, state space ≤ 0.44 % at 3-8 rad/s (1.1-1.7 % at 1 rad/s, 0.2-0.5 % at
// 12); the pair, printed: convolution −2.6 to +2.7 % at 1-8 rad/s, −9 % at 12; state space
// +6.5 / +8.4 % at 1 / 3 rad/s, −5 % at 12 (the pair's kernels and fit; test_floating.cpp's
// header on its B(ω)); passivity margins −7.6e-4 (barge, at 36 rad/s) and −5.3e-4 (pair, ω = 0),
// tolerance 1e-3.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "timedomain/floating_support.hpp"

namespace {

using abreast::test::database_dir;

constexpr double kDecayDuration = 15.0;   // s
constexpr double kRoundOff = 1e-12;        // of E0 (file header)
constexpr double kBudgetTol = 2e-2;        // of E0 at h = 5 ms (first order; file header)
constexpr double kBudgetRatio = 1.8;       // halving h at least nearly halves the budget error
constexpr double kSteadyPowerTol = 0.02;   // file header
constexpr double kPowerStep = 0.005;       // s: ≥ 100 steps per period up to 12 rad/s
constexpr int kPeriods = 10;

struct Pair {
  std::string database;
  std::vector<std::string> bodies;
  std::vector<std::string> initial;  // body keys
};

const Pair kBarge{"td_barge.nc", {"barge"}, {"velocity: [0.01, 0.01, 0.01], angular_velocity: [0.01, 0.01, 0.01]"}};
const Pair kTwo{"td_two_barges.nc",
                {"barge1", "barge2"},
                {"velocity: [0.01, 0.01, 0.01], angular_velocity: [0.01, 0.01, 0.01]",
                 "velocity: [-0.01, 0.005, -0.01], angular_velocity: [0.01, -0.01, 0.005]"}};

struct Budget {
  double E0 = 0, worst_rise = 0, worst_budget = 0, end = 0;
  double highest = 0;        // max E(t) / E0 − 1
  double radiation_work = 0; // max over t of ∫₀ᵗ P_rad dt / E0
  int rises = 0;
};

Budget energy(const Pair& p, const std::string& radiation, double dt) {
  const double duration = kDecayDuration;
  const auto sc = abreast::io::parse_scenario(
      abreast::test::floating_scenario(p.database, p.bodies, radiation, dt, duration, "", p.initial), "energy.yaml");
  abreast::mbd::Simulator sim(sc.model, sc.options);
  const int rad = abreast::test::element_index(sim, "radiation");
  const auto E = [&] { return sim.kinetic_energy() + sim.potential_energy(); };
  const auto Pnc = [&] {
    double s = 0;
    for (int f = 0; f < sim.element_count(); ++f) s += sim.element_non_conservative_power(f);
    return s;
  };
  Budget b;
  b.E0 = E();
  double prev = b.E0, P0 = Pnc(), W = 0, R0 = sim.element_non_conservative_power(rad), WR = 0;
  b.radiation_work = -1e300;
  const long n = std::lround(duration / dt);
  for (long k = 0; k < n; ++k) {
    sim.step();
    const double e = E(), P1 = Pnc(), R1 = sim.element_non_conservative_power(rad);
    W += 0.5 * dt * (P0 + P1);
    WR += 0.5 * dt * (R0 + R1);
    P0 = P1;
    R0 = R1;
    if (e > prev) ++b.rises, b.worst_rise = std::max(b.worst_rise, (e - prev) / b.E0);
    b.highest = std::max(b.highest, e / b.E0 - 1);
    b.radiation_work = std::max(b.radiation_work, WR / b.E0);
    b.worst_budget = std::max(b.worst_budget, std::abs(e - b.E0 - W) / b.E0);
    prev = e;
  }
  b.end = prev / b.E0;
  return b;
}

// `halve`: also at h/2, for the budget's order (the pair's state-space fit costs several
// seconds of CPU per step size, so that case runs at h only).
void energy_never_rises(const Pair& p, const std::string& radiation, bool halve) {
  const Budget b = energy(p, radiation, 0.005), fine = halve ? energy(p, radiation, 0.0025) : b;
  std::printf("%s, %s: E0 = %.4g J, E(%g s) = %.2g E0, max E/E0 − 1 = %.2g, max ∫₀ᵗP_rad = %.2g E0; steps where E rose "
              "%d (worst %.2g E0); budget |E − E0 − ∫P_nc| ≤ %.3g E0 (h = 5 ms)",
              p.database.c_str(), radiation.c_str(), b.E0, kDecayDuration, b.end, b.highest, b.radiation_work, b.rises,
              b.worst_rise, b.worst_budget);
  if (halve) std::printf(", %.3g E0 (2.5 ms)", fine.worst_budget);
  std::printf("\n");
  for (const Budget* r : {&b, &fine}) {
    EXPECT_LE(r->worst_rise, kRoundOff) << "E rose in a step";
    EXPECT_LE(r->highest, kRoundOff) << "E(t) ≤ E0";
    EXPECT_LE(r->radiation_work, kRoundOff) << "∫₀ᵗ P_rad dt ≤ 0";
  }
  EXPECT_LT(b.end, 1e-4) << "the motion is damped out";
  EXPECT_LE(b.worst_budget, kBudgetTol) << "E − E0 = ∫ Σ P_nc dt";
  if (halve) {
    EXPECT_GE(b.worst_budget / fine.worst_budget, kBudgetRatio) << "the budget's error is first order in h";
  }
}

TEST(FloatingEnergy, BargeEnergyNeverRisesWithConvolution) { energy_never_rises(kBarge, "convolution", true); }
TEST(FloatingEnergy, BargeEnergyNeverRisesWithStateSpace) { energy_never_rises(kBarge, "state_space", true); }
TEST(FloatingEnergy, CoupledBargesEnergyNeverRisesWithConvolution) { energy_never_rises(kTwo, "convolution", true); }
TEST(FloatingEnergy, CoupledBargesEnergyNeverRisesWithStateSpace) { energy_never_rises(kTwo, "state_space", false); }

// The radiation element of one scenario (step kPowerStep), driven by a prescribed motion
// (file header, 2); the state-space fit's passivity margin when it has one (3).
void radiation_passivity(const Pair& p, const std::string& radiation, bool compare_with_database) {
  const abreast::io::Dataset d = abreast::io::read_netcdf(database_dir() / p.database);
  const auto n = static_cast<Eigen::Index>(6 * p.bodies.size());
  const auto sc = abreast::io::parse_scenario(
      abreast::test::floating_scenario(p.database, p.bodies, radiation, kPowerStep, 1.0, ""), "power.yaml");
  const double h = sc.options.time_step;
  if (radiation == "state_space") {
    ASSERT_TRUE(sc.floating->report.fit.has_value());
    const auto& fit = *sc.floating->report.fit;
    const double tol = sc.floating->options.state_space.passivity_tolerance;
    std::printf("%s: state-space passivity margin %.3g at ω = %.3g rad/s (tolerance %g)\n", p.database.c_str(),
                fit.passivity_margin, fit.passivity_omega, tol);
    EXPECT_GE(fit.passivity_margin, -tol) << p.database;
    EXPECT_TRUE(fit.passive) << p.database;
  }
  std::unique_ptr<abreast::mbd::Force> proto;
  for (const auto& el : sc.model.elements)
    if (el->name() == "radiation") proto = el->clone();
  ASSERT_TRUE(proto) << "the scenario has a radiation element";
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst_ratio = -1e300;  // worst period work / |steady|
  for (const double omega : {1.0, 3.0, 5.8, 8.0, 12.0}) {
    const std::size_t w = abreast::test::omega_index(d, omega);
    ASSERT_NEAR(d.omegas[w], omega, 1e-9);
    // A whole number of steps per period: ω shifted by less than h/(2T) ≤ 0.5 % (B is smooth).
    const int steps = static_cast<int>(std::lround(2 * M_PI / omega / h));
    const double T = steps * h, om = 2 * M_PI / T;
    Eigen::VectorXcd V(n);
    for (Eigen::Index k = 0; k < n; ++k) V[k] = {0.01 * u(rng), 0.01 * u(rng)};  // m/s, rad/s
    const Eigen::MatrixXd B = abreast::test::interpolate(d, d.radiation_damping, om);
    const double fd = -0.5 * (V.adjoint() * B * V)(0, 0).real() * T;  // work per period, J
    const auto velocity = [&](double t) -> Eigen::VectorXd { return (V * std::exp(std::complex<double>(0, -om * t))).real(); };
    const std::size_t nb = p.bodies.size();
    std::vector<abreast::mbd::Pose> poses(nb);
    std::vector<abreast::mbd::BodyState> states(nb);
    std::vector<int> adr(nb);
    for (std::size_t b = 0; b < nb; ++b) poses[b].c = sc.model.bodies[b].position, adr[b] = static_cast<int>(6 * b);
    const auto set = [&](double t) {  // the engine's velocity at step time t_k is that of t_k − h/2
      const Eigen::VectorXd v = t > 0 ? velocity(t - 0.5 * h) : Eigen::VectorXd::Zero(n);
      for (std::size_t b = 0; b < nb; ++b) {
        states[b].velocity = v.segment<3>(static_cast<Eigen::Index>(6 * b));
        states[b].angular_velocity = v.segment<3>(static_cast<Eigen::Index>(6 * b + 3));
      }
    };
    const std::unique_ptr<abreast::mbd::Force> e = proto->clone();
    set(0);
    e->setup(abreast::mbd::ForceState(0.0, poses, states), h);
    Eigen::VectorXd f(n);
    std::vector<double> work(kPeriods, 0.0);
    for (int k = 0; k < kPeriods * steps; ++k) {
      const double t = (k + 1) * h;  // the motion starts at t = 0: the first step sees v(h/2)
      set(t);
      const abreast::mbd::ForceState s(t, poses, states);
      f.setZero();
      abreast::mbd::GeneralizedForce g(f, poses, adr);
      e->add_forces(s, g);
      e->advance(s, h);
      work[static_cast<std::size_t>(k / steps)] += h * f.dot(velocity(t));
    }
    const double steady = work.back();
    for (int q = 0; q < kPeriods; ++q) {
      EXPECT_LE(work[static_cast<std::size_t>(q)], 0.0) << p.database << " " << radiation << " ω = " << omega << ": period "
                                                        << q << " work " << work[static_cast<std::size_t>(q)] << " J";
      worst_ratio = std::max(worst_ratio, work[static_cast<std::size_t>(q)] / std::abs(steady));
    }
    const double rel = steady / fd - 1;
    std::printf("  %s %s ω = %.4g: work in period 1 %.4g J, in period %d %.4g J; −½VᴴB(ω)V·T = %.4g J (%+.2f %%)\n",
                p.database.c_str(), radiation.c_str(), om, work.front(), kPeriods, steady, fd, 100 * rel);
    if (compare_with_database && omega >= 3 && omega <= 8) {
      EXPECT_LE(std::abs(rel), kSteadyPowerTol) << p.database << " " << radiation << " ω = " << omega;
    }
  }
  std::printf("%s, %s: the largest work of a period / |steady| = %.3g\n", p.database.c_str(), radiation.c_str(), worst_ratio);
}

TEST(FloatingPassivity, BargeRadiationDissipatesOverEveryPeriodWithConvolution) {
  radiation_passivity(kBarge, "convolution", true);
}
TEST(FloatingPassivity, BargeStateSpaceIsPassiveAndDissipatesOverEveryPeriod) {
  radiation_passivity(kBarge, "state_space", true);
}
TEST(FloatingPassivity, CoupledBargesRadiationDissipatesOverEveryPeriodWithConvolution) {
  radiation_passivity(kTwo, "convolution", false);
}
TEST(FloatingPassivity, CoupledBargesStateSpaceIsPassiveAndDissipatesOverEveryPeriod) {
  radiation_passivity(kTwo, "state_space", false);
}

}  // namespace
