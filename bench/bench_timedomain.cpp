// One step of the 12 × 12 radiation-memory force of two coupled ships (issue 11's speed
// target: dt = 0.05 s, 60 s memory; ≥ 1,000× real time with direct convolution, ≥ 10,000×
// with state space for the whole step): force() + push(), direct convolution against the
// state-space realisation and the partitioned (FFT) convolution, and the set-up (kernels from 200 frequencies, the fit).
// The kernel: two passive modes (ω = 0.5, 0.9 rad/s) with dense 12 × 12 weights, so every
// one of the 144 entries is non-zero (the worst case for the state space: 144 systems).
// Counter x_real_time = simulated seconds per wall-clock second. Results: docs/performance.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <random>

#include <Eigen/Core>
#include <Eigen/QR>

#include "timedomain/convolution.hpp"
#include "timedomain/kernels.hpp"
#include "timedomain/state_space.hpp"

namespace td = abreast::timedomain;

namespace {

constexpr double kDt = 0.05, kMemory = 60.0;

// Dense symmetric positive definite 12 × 12: Q diag(d) Qᵀ with a random orthogonal Q.
Eigen::MatrixXd dense_spd(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd R(12, 12);
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) R(i, j) = u(rng);
  const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(R).householderQ();
  Eigen::VectorXd d(12);
  for (int i = 0; i < 12; ++i) d(i) = 0.2 + 0.8 * (u(rng) + 1) / 2;
  return Q * d.asDiagonal() * Q.transpose();
}

td::RadiationData two_ships() {
  const Eigen::MatrixXd P1 = 1e7 * dense_spd(1), P2 = 5e6 * dense_spd(2);
  td::RadiationData d;
  for (int k = 1; k <= 200; ++k) {
    const double w = 0.02 * k;  // 0.02-4 rad/s
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(12, 12), A = Eigen::MatrixXd::Zero(12, 12);
    for (auto [w0, z, P] : {std::tuple{0.5, 0.3, P1}, std::tuple{0.9, 0.2, P2}}) {
      const double s = z * w0, D = std::pow(w0 * w0 - w * w, 2) + std::pow(2 * s * w, 2);
      B += P * (2 * s * w * w / D);
      A += P * ((w0 * w0 - w * w) / D);
    }
    d.omega.push_back(w);
    d.damping.push_back(B);
    d.added_mass.push_back(A);
  }
  return d;
}

const td::RetardationKernels& kernels(double memory = kMemory) {
  static std::map<double, td::RetardationKernels> cache;
  auto it = cache.find(memory);
  if (it == cache.end()) {
    td::KernelOptions o;
    o.time_step = kDt;
    o.memory = memory;
    it = cache.emplace(memory, td::compute_kernels(two_ships(), o)).first;
  }
  return it->second;
}

void step_loop(benchmark::State& state, td::RadiationMemory& mem) {
  Eigen::VectorXd v(12), mu(12);
  double t = 0;
  for (auto _ : state) {
    for (int i = 0; i < 12; ++i) v(i) = std::sin(0.3 * t + i);
    mem.force(v, mu);
    mem.push(v);
    benchmark::DoNotOptimize(mu.data());
    t += kDt;
  }
  state.counters["x_real_time"] = benchmark::Counter(static_cast<double>(state.iterations()) * kDt, benchmark::Counter::kIsRate);
}

// Arg: the memory in s (5: 100 steps; 60: issue 11's case; 400: the reference job's since its database
// resolves the gap's resonances, docs/offloading.md).
void BM_DirectConvolution12(benchmark::State& state) {
  td::DirectConvolution dc(kernels(static_cast<double>(state.range(0))));
  state.counters["window_steps"] = dc.window_steps();
  step_loop(state, dc);
}
BENCHMARK(BM_DirectConvolution12)->Arg(5)->Arg(60)->Arg(400)->Unit(benchmark::kMicrosecond);

// Args: the memory in s, the block L (0: PartitionedConvolution::default_block). Equal to
// the direct sum to round-off (tests/timedomain/test_memory.cpp).
void BM_PartitionedConvolution12(benchmark::State& state) {
  td::PartitionedConvolution pc(kernels(static_cast<double>(state.range(0))), static_cast<int>(state.range(1)));
  state.counters["window_steps"] = pc.window_steps();
  state.counters["block"] = pc.block();
  step_loop(state, pc);
}
BENCHMARK(BM_PartitionedConvolution12)
    ->ArgsProduct({{5, 60, 400}, {0, 16, 32, 64, 128, 256}})
    ->Unit(benchmark::kMicrosecond);

void BM_StateSpace12(benchmark::State& state) {
  const td::StateSpaceFit fit = td::fit_state_space(kernels());
  td::StateSpaceMemory ss(fit, kDt);
  state.counters["states"] = fit.states;
  state.counters["max_fit_error"] = fit.max_error;
  step_loop(state, ss);
}
BENCHMARK(BM_StateSpace12)->Unit(benchmark::kMicrosecond);

void BM_KernelSetup12(benchmark::State& state) {
  const td::RadiationData d = two_ships();
  td::KernelOptions o;
  o.time_step = kDt;
  o.memory = kMemory;
  for (auto _ : state) benchmark::DoNotOptimize(td::compute_kernels(d, o).K.data());
}
BENCHMARK(BM_KernelSetup12)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_StateSpaceFit12(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(td::fit_state_space(kernels()).states);
}
BENCHMARK(BM_StateSpaceFit12)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
