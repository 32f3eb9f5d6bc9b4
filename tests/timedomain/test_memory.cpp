// Radiation-memory force (src/timedomain/convolution.*, state_space.*) against the
// closed-form kernel of analytic_kernel.hpp: the steady state of a harmonic velocity equals
// the frequency-domain force Re{[B − iω(A − A∞)] V e^{−iωt}}, direct convolution and state
// space; the two agree for a broadband velocity; the radiated power is never negative; the
// state-space fit is stable and passive; a 12 × 12 two-body kernel keeps its coupling
// blocks; no allocation per step; bad input.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <complex>
#include <functional>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "timedomain/analytic_kernel.hpp"
#include "timedomain/convolution.hpp"
#include "timedomain/kernels.hpp"
#include "timedomain/state_space.hpp"

extern std::atomic<long> g_allocations;
extern std::atomic<bool> g_counting;

namespace td = abreast::timedomain;
using abreast::test_support::AnalyticKernel;
using abreast::test_support::two_mode_kernel;
using cd = std::complex<double>;

namespace {

constexpr double kDt = 0.05;      // s
constexpr double kMemory = 60.0;  // s

td::RetardationKernels kernels_of(const AnalyticKernel& ak, double memory = kMemory) {
  td::KernelOptions o;
  o.time_step = kDt;
  o.memory = memory;
  return td::compute_kernels(ak.data(0.05, 10.0, 0.025), o);
}

// Runs ẋ(t_n) through the memory element for `steps` steps; calls sink(n, ẋ_n, μ_n).
void run(td::RadiationMemory& mem, int steps, const std::function<Eigen::VectorXd(double)>& velocity,
         const std::function<void(int, const Eigen::VectorXd&, const Eigen::VectorXd&)>& sink) {
  Eigen::VectorXd mu(mem.n_dofs());
  for (int n = 0; n < steps; ++n) {
    const Eigen::VectorXd v = velocity(n * mem.time_step());
    mem.force(v, mu);
    sink(n, v, mu);
    mem.push(v);
  }
}

// max over one period after t_start of |μ − Re{amp e^{−iωt}}| / max|amp|.
double harmonic_error(td::RadiationMemory& mem, const AnalyticKernel& ak, double w, const Eigen::VectorXcd& V, double t_start) {
  const Eigen::VectorXcd amp = ak.memory_amplitude(w, V);
  const double period = 2 * std::numbers::pi / w;
  const int steps = static_cast<int>((t_start + period) / mem.time_step()) + 1;
  double worst = 0;
  mem.reset();
  run(
      mem, steps, [&](double t) { return Eigen::VectorXd((V * std::exp(cd(0, -w * t))).real()); },
      [&](int n, const Eigen::VectorXd&, const Eigen::VectorXd& mu) {
        const double t = n * mem.time_step();
        if (t < t_start) return;
        const Eigen::VectorXd ref = (amp * std::exp(cd(0, -w * t))).real();
        worst = std::max(worst, (mu - ref).cwiseAbs().maxCoeff());
      });
  return worst / amp.cwiseAbs().maxCoeff();
}

Eigen::VectorXcd test_amplitude() {
  Eigen::VectorXcd V(2);
  V << cd(0.7, 0.2), cd(-0.3, 0.5);
  return V;
}

}  // namespace

// Harmonic steady state, direct convolution: after the memory T the window holds the whole
// (decayed) kernel; the error is the trapezoid's O(dt²) (dt²|∂²(Kẋ)/∂τ²|/12 ≈ 1e-3 of the force
// at dt = 0.05 s) plus the kernel's own error (the tabulation's smoothing, 0.25 % of B near the
// mode-1 peak; test_kernels.cpp). Tolerance 1 % of the force amplitude, at 6 frequencies
// across the band, on both DOFs with their coupling.
TEST(MemoryForce, DirectConvolutionEqualsTheFrequencyDomainForce) {
  const auto ak = two_mode_kernel();
  td::DirectConvolution dc(kernels_of(ak));
  EXPECT_EQ(dc.window_steps(), 1200);
  for (double w : {0.3, 0.6, 0.8, 1.2, 1.8, 3.0}) {
    const double e = harmonic_error(dc, ak, w, test_amplitude(), kMemory + 5);
    EXPECT_LT(e, 0.01) << "omega " << w;
    RecordProperty("dc_error_w" + std::to_string(w), std::to_string(e));
  }
}

// The same for the state space: its error adds the fit's (tolerance 1 % L2 on K): 2 %.
TEST(MemoryForce, StateSpaceEqualsTheFrequencyDomainForce) {
  const auto ak = two_mode_kernel();
  const auto fit = td::fit_state_space(kernels_of(ak));
  EXPECT_TRUE(fit.warnings.empty()) << fit.warnings.front();
  td::StateSpaceMemory ss(fit, kDt);
  for (double w : {0.3, 0.6, 0.8, 1.2, 1.8, 3.0}) {
    const double e = harmonic_error(ss, ak, w, test_amplitude(), kMemory + 5);
    EXPECT_LT(e, 0.02) << "omega " << w;
    RecordProperty("ss_error_w" + std::to_string(w), std::to_string(e));
  }
}

// Broadband velocity (20 components 0.2-3 rad/s, random phases, fixed seed): the state-space
// force equals the direct convolution's within 2 % RMS (the criterion) over 300 s.
TEST(MemoryForce, StateSpaceMatchesDirectConvolutionForABroadbandVelocity) {
  const auto ak = two_mode_kernel();
  const auto k = kernels_of(ak);
  td::DirectConvolution dc(k);
  td::StateSpaceMemory ss(td::fit_state_space(k), kDt);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> phase(0, 2 * std::numbers::pi);
  std::vector<double> w(20), p0(20), p1(20);
  for (int c = 0; c < 20; ++c) w[c] = 0.2 + 2.8 * c / 19.0, p0[c] = phase(rng), p1[c] = phase(rng);
  auto velocity = [&](double t) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(2);
    for (int c = 0; c < 20; ++c) v(0) += 0.1 * std::cos(w[c] * t + p0[c]), v(1) += 0.1 * std::cos(w[c] * t + p1[c]);
    return v;
  };
  const int steps = static_cast<int>(300.0 / kDt);
  std::vector<Eigen::VectorXd> f_dc(steps);
  run(dc, steps, velocity, [&](int n, const Eigen::VectorXd&, const Eigen::VectorXd& mu) { f_dc[n] = mu; });
  Eigen::VectorXd e2 = Eigen::VectorXd::Zero(2), r2 = Eigen::VectorXd::Zero(2);
  run(ss, steps, velocity, [&](int n, const Eigen::VectorXd&, const Eigen::VectorXd& mu) {
    e2 += (mu - f_dc[n]).cwiseAbs2();
    r2 += f_dc[n].cwiseAbs2();
  });
  for (int i = 0; i < 2; ++i) {
    const double rel = std::sqrt(e2(i) / r2(i));
    RecordProperty("ss_vs_dc_rms_dof" + std::to_string(i), std::to_string(rel));
    EXPECT_LT(rel, 0.02) << "DOF " << i;
  }
}

// Passivity of the discrete memory force: the energy the body loses to radiation,
// ∫ ẋᵀμ dt (trapezoid over the steps), over every full period of a harmonic motion from
// rest is ≥ 0, and so is the running total from t = 0 (the definition of a passive element)
// — direct convolution and state space.
TEST(MemoryForce, RadiatedPowerIsNeverNegative) {
  const auto ak = two_mode_kernel();
  const auto k = kernels_of(ak);
  td::DirectConvolution dc(k);
  td::StateSpaceMemory ss(td::fit_state_space(k), kDt);
  for (td::RadiationMemory* mem : std::initializer_list<td::RadiationMemory*>{&dc, &ss}) {
    for (double w : {0.4, 0.8, 1.5, 2.5}) {
      mem->reset();
      const Eigen::VectorXcd V = test_amplitude();
      const int per_period = static_cast<int>(std::lround(2 * std::numbers::pi / w / kDt));
      double period_energy = 0, total = 0, worst_period = std::numeric_limits<double>::infinity(), worst_total = 0;
      run(
          *mem, 40 * per_period, [&](double t) { return Eigen::VectorXd((V * std::exp(cd(0, -w * t))).real()); },
          [&](int n, const Eigen::VectorXd& v, const Eigen::VectorXd& mu) {
            const double p = v.dot(mu) * kDt;
            period_energy += p, total += p;
            worst_total = std::min(worst_total, total);
            if ((n + 1) % per_period == 0) worst_period = std::min(worst_period, period_energy), period_energy = 0;
          });
      EXPECT_GT(worst_period, 0.0) << "omega " << w;
      EXPECT_GE(worst_total, 0.0) << "omega " << w;
    }
  }
}

// The fit: every pole in the left half plane, Re K_fit(iω) positive semi-definite on the
// fit's grid and on an independent logarithmic grid 1e-3-1e3 rad/s (to −1e-3 of its
// largest eigenvalue), the fitted B within 2 % of the analytic B over the band.
TEST(StateSpace, FitIsStableAndPassive) {
  const auto ak = two_mode_kernel();
  const auto fit = td::fit_state_space(kernels_of(ak));
  EXPECT_TRUE(fit.stable);
  EXPECT_LT(fit.max_sigma, 0.0);
  EXPECT_TRUE(fit.passive);
  EXPECT_LE(fit.max_error, 0.01);
  EXPECT_EQ(fit.entries.size(), 4u);
  for (const auto& e : fit.entries) {
    EXPECT_TRUE(e.converged);
    for (const auto& m : e.modes) EXPECT_LT(m.sigma, 0.0);
  }
  double lo = 0, hi = 0;
  for (int q = 0; q <= 600; ++q) {
    const double w = std::pow(10.0, -3.0 + 6.0 * q / 600);
    const Eigen::MatrixXd H = fit.transfer(w).real();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (H + H.transpose()));
    lo = std::min(lo, es.eigenvalues()(0));
    hi = std::max(hi, es.eigenvalues()(1));
  }
  EXPECT_GE(lo, -1e-3 * hi);
  EXPECT_LT(fit.band_error, 0.02);
  RecordProperty("states", std::to_string(fit.states));
  RecordProperty("max_error", std::to_string(fit.max_error));
  RecordProperty("band_error", std::to_string(fit.band_error));
  RecordProperty("passivity_margin", std::to_string(fit.passivity_margin));
}

// The order follows the tolerance: 30 % is met with fewer states than the two modes need
// (and that crude fit is reported not passive: the check can fail), 0.2 % needs the 4 states
// (two pairs) per entry the analytic kernel has; each entry's error is within its tolerance.
TEST(StateSpace, OrderFollowsTheTolerance) {
  const auto k = kernels_of(two_mode_kernel());
  td::StateSpaceOptions loose, tight;
  loose.tolerance = 0.3;
  tight.tolerance = 0.002;
  const auto a = td::fit_state_space(k, loose), b = td::fit_state_space(k, tight);
  EXPECT_LT(a.states, b.states);
  EXPECT_LE(a.max_error, 0.3);
  EXPECT_LE(b.max_error, 0.002);
  EXPECT_EQ(b.states, 16);
  EXPECT_FALSE(a.passive);
  EXPECT_FALSE(a.warnings.empty());
  EXPECT_TRUE(b.passive);
}

// The in-process reuse of the last fit (state_space.hpp, fit_state_space): the same kernels
// and options give a copy (reused, equal modes); one kernel sample changed by 1e-12 relative,
// or one option changed, is fitted again (not reused), and the refit equals a fresh fit.
TEST(StateSpace, LastFitIsReusedOnlyForEqualKernelsAndOptions) {
  const auto k = kernels_of(two_mode_kernel());
  const auto first = td::fit_state_space(k);
  const auto again = td::fit_state_space(k);
  EXPECT_TRUE(again.reused);
  ASSERT_EQ(again.entries.size(), first.entries.size());
  for (std::size_t e = 0; e < first.entries.size(); ++e) {
    ASSERT_EQ(again.entries[e].modes.size(), first.entries[e].modes.size());
    for (std::size_t q = 0; q < first.entries[e].modes.size(); ++q) {
      EXPECT_EQ(again.entries[e].modes[q].sigma, first.entries[e].modes[q].sigma);
      EXPECT_EQ(again.entries[e].modes[q].a, first.entries[e].modes[q].a);
    }
  }
  auto changed = k;
  changed.K[3](0, 0) *= 1.0 + 1e-12;
  const auto refit = td::fit_state_space(changed);
  EXPECT_FALSE(refit.reused) << "a kernel sample differs";
  td::StateSpaceOptions loose;
  loose.tolerance = 0.3;
  const auto other = td::fit_state_space(changed, loose);
  EXPECT_FALSE(other.reused) << "an option differs";
  EXPECT_LT(other.states, refit.states) << "the looser tolerance's own fit, not the previous one";
  EXPECT_TRUE(td::fit_state_space(changed, loose).reused);
}

// Two bodies, 12 DOFs: body 1's DOF i couples with body 2's DOF i (P_m with the off-diagonal
// blocks 0.3·diag), and within a body surge with pitch. Moving only body 1's surge, body 2's
// surge feels the coupling force the analytic 12 × 12 kernel gives (1 %, direct
// convolution; 2 %, state space), and the state space keeps entries in the coupling blocks.
TEST(MemoryForce, TwoBodyCouplingBlocksAreKept) {
  AnalyticKernel ak;
  ak.a_inf = 1e5 * Eigen::MatrixXd::Identity(12, 12);
  Eigen::MatrixXd P1 = Eigen::MatrixXd::Identity(12, 12), P2 = Eigen::MatrixXd::Identity(12, 12);
  for (int i = 0; i < 6; ++i) P1(i, i + 6) = P1(i + 6, i) = 0.3, P2(i, i + 6) = P2(i + 6, i) = -0.2;
  P1(0, 4) = P1(4, 0) = P1(6, 10) = P1(10, 6) = 0.1;
  ak.modes = {{0.8, 0.3, 1.0e5, P1}, {1.5, 0.2, 0.5e5, P2}};
  const auto k = kernels_of(ak);
  EXPECT_GT(std::abs(k.K[0](6, 0)), 0.1 * k.K[0](0, 0));
  td::DirectConvolution dc(k);
  const auto fit = td::fit_state_space(k);
  td::StateSpaceMemory ss(fit, kDt);
  EXPECT_TRUE(fit.stable);
  EXPECT_TRUE(fit.passive);
  int coupling_entries = 0;
  for (const auto& e : fit.entries) coupling_entries += (e.row < 6) != (e.col < 6);
  EXPECT_EQ(coupling_entries, 12);  // (i, i + 6) and (i + 6, i), i = 0 … 5
  int within = 0;
  for (const auto& e : fit.entries) within += (e.row == 0 && e.col == 4) || (e.row == 10 && e.col == 6);
  EXPECT_EQ(within, 2);
  Eigen::VectorXcd V = Eigen::VectorXcd::Zero(12);
  V(0) = 1.0;
  const double w = 0.8;
  const Eigen::VectorXcd amp = ak.memory_amplitude(w, V);
  ASSERT_GT(std::abs(amp(6)), 0.1 * std::abs(amp(0)));
  for (auto [mem, tol] : {std::pair<td::RadiationMemory*, double>{&dc, 0.01}, {&ss, 0.02}}) {
    mem->reset();
    double worst = 0;
    const int steps = static_cast<int>((kMemory + 10) / kDt);
    run(
        *mem, steps, [&](double t) { return Eigen::VectorXd((V * std::exp(cd(0, -w * t))).real()); },
        [&](int n, const Eigen::VectorXd&, const Eigen::VectorXd& mu) {
          const double t = n * kDt;
          if (t < kMemory) return;
          const Eigen::VectorXd ref = (amp * std::exp(cd(0, -w * t))).real();
          worst = std::max(worst, std::abs(mu(6) - ref(6)) / std::abs(amp(6)));
          worst = std::max(worst, std::abs(mu(10) - ref(10)) / std::abs(amp(6)));
        });
    EXPECT_LT(worst, tol);
  }
}

// The partitioned convolution is the direct one's sum regrouped (convolution.hpp): the same
// μ_n to round-off. A coupled 2 × 2 analytic kernel, 60 s = 1200 steps, a broadband velocity
// (three incommensurate sines and a ramp), 2.5 windows, at blocks 4 … 256 (the default 64;
// 1200 is no multiple of 128 or 256, so the last partition is part-filled). Tolerance 1e-12
// of max|μ|: each tail entry is a sum of ≈ N products through two FFTs of 2L points, whose
// rounding is ≈ 1e-16·log₂(2L) relative each (Higham 2002, §24.1); measured ≤ 2.1e-15.
TEST(MemoryForce, PartitionedConvolutionEqualsDirectConvolution) {
  const auto k = kernels_of(two_mode_kernel());
  td::DirectConvolution dc(k);
  EXPECT_EQ(td::PartitionedConvolution::default_block(1200), 64);
  auto velocity = [](double t) {
    Eigen::VectorXd v(2);
    v << 0.4 * std::sin(0.71 * t) + 0.2 * std::sin(2.3 * t + 1) + 0.01 * t, 0.3 * std::cos(1.37 * t) - 0.1 * std::sin(5.1 * t);
    return v;
  };
  std::vector<Eigen::VectorXd> ref;
  double scale = 0;
  const int steps = 3000;
  run(dc, steps, velocity, [&](int, const Eigen::VectorXd&, const Eigen::VectorXd& mu) {
    ref.push_back(mu);
    scale = std::max(scale, mu.cwiseAbs().maxCoeff());
  });
  for (int L : {4, 16, 64, 128, 256}) {
    td::PartitionedConvolution pc(k, L);
    EXPECT_EQ(pc.partitions(), 1200 / L);
    double worst = 0;
    run(pc, steps, velocity, [&](int n, const Eigen::VectorXd&, const Eigen::VectorXd& mu) {
      worst = std::max(worst, (mu - ref[static_cast<std::size_t>(n)]).cwiseAbs().maxCoeff());
    });
    EXPECT_LT(worst / scale, 1e-12) << "block " << L;
    RecordProperty("partitioned_rel_error_L" + std::to_string(L), fmt::format("{:.2e}", worst / scale));
  }
  EXPECT_EQ(dynamic_cast<td::PartitionedConvolution*>(td::make_convolution(k).get()) != nullptr, true);
  EXPECT_EQ(dynamic_cast<td::DirectConvolution*>(td::make_convolution(kernels_of(two_mode_kernel(), 4.0)).get()) != nullptr,
            true);  // 80 steps: below kPartitionedMinSteps
  EXPECT_EQ(dynamic_cast<td::PartitionedConvolution*>(td::make_convolution(kernels_of(two_mode_kernel(), 10.0)).get()) != nullptr,
            true);  // 200 steps ≥ kPartitionedMinSteps
}

// A checkpoint in the middle of a block (and a copy made there) continues bit for bit.
TEST(MemoryForce, PartitionedConvolutionResumesBitForBit) {
  const auto k = kernels_of(two_mode_kernel(), 20.0);
  auto velocity = [](double t) {
    Eigen::VectorXd v(2);
    v << std::sin(0.9 * t), 0.5 * std::cos(2.1 * t);
    return v;
  };
  td::PartitionedConvolution whole(k, 16), first(k, 16);
  std::vector<Eigen::VectorXd> ref;
  run(whole, 1000, velocity, [&](int, const Eigen::VectorXd&, const Eigen::VectorXd& mu) { ref.push_back(mu); });
  const int cut = 16 * 20 + 7;
  run(first, cut, velocity, [](int, const Eigen::VectorXd&, const Eigen::VectorXd&) {});
  std::vector<double> saved;
  first.save_state(saved);
  td::PartitionedConvolution resumed(k, 16);
  std::span<const double> in(saved);
  resumed.load_state(in);
  EXPECT_TRUE(in.empty());
  auto copy = first.clone();
  Eigen::VectorXd mu(2), mu_copy(2);
  for (int n = cut; n < 1000; ++n) {
    const Eigen::VectorXd v = velocity(n * kDt);
    resumed.force(v, mu);
    copy->force(v, mu_copy);
    ASSERT_EQ(mu, ref[static_cast<std::size_t>(n)]) << "step " << n;
    ASSERT_EQ(mu_copy, ref[static_cast<std::size_t>(n)]) << "step " << n;
    resumed.push(v);
    copy->push(v);
  }
  std::vector<double> shortened(saved.begin(), saved.end() - 1);
  std::span<const double> short_in(shortened);
  EXPECT_THROW(resumed.load_state(short_in), std::invalid_argument);
}

// Nothing allocates in a step (force and push), either method.
TEST(MemoryForce, StepsDoNotAllocate) {
  const auto k = kernels_of(two_mode_kernel(), 20.0);
  td::DirectConvolution dc(k);
  td::PartitionedConvolution pc(k, 16);
  td::StateSpaceMemory ss(td::fit_state_space(k), kDt);
  Eigen::VectorXd v = Eigen::VectorXd::Constant(2, 0.3), mu(2);
  g_allocations = 0;
  g_counting = true;
  for (int n = 0; n < 100; ++n) {
    dc.force(v, mu);
    dc.push(v);
    pc.force(v, mu);
    pc.push(v);
    ss.force(v, mu);
    ss.push(v);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

TEST(MemoryForce, BadInputThrowsWithAClearMessage) {
  auto msg = [](const std::function<void()>& f) -> std::string {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no exception)";
  };
  td::RetardationKernels one;
  one.time_step = 0.1;
  one.K = {Eigen::MatrixXd::Identity(2, 2)};
  EXPECT_NE(msg([&] { td::DirectConvolution d(one); }).find("1 kernel samples, expected ≥ 2"), std::string::npos);
  EXPECT_NE(msg([&] { td::PartitionedConvolution d(one); }).find("1 kernel samples, expected ≥ 2"), std::string::npos);
  EXPECT_NE(msg([&] { td::PartitionedConvolution d(kernels_of(two_mode_kernel(), 5.0), 12); })
                .find("block 12, expected a power of two ≥ 2"),
            std::string::npos);
  EXPECT_NE(msg([&] { td::fit_state_space(one); }).find("expected ≥ 8"), std::string::npos);
  const auto k = kernels_of(two_mode_kernel(), 5.0);
  td::StateSpaceOptions o;
  o.tolerance = 0;
  EXPECT_NE(msg([&] { td::fit_state_space(k, o); }).find("tolerance = 0, expected a value in (0, 1)"), std::string::npos);
  o = {};
  o.max_order = 0;
  EXPECT_NE(msg([&] { td::fit_state_space(k, o); }).find("max_order = 0"), std::string::npos);
  const auto fit = td::fit_state_space(k);
  EXPECT_NE(msg([&] { td::StateSpaceMemory s(fit, 0.0); }).find("dt = 0, expected a finite step > 0 s"), std::string::npos);
}
