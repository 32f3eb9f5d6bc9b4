// Closed-hull hydrostatics at one attitude (src/stability/hull.*, issue 13 "Speed"): clip and
// integrate a 20,040-panel closed box (100 × 40 × 43 quadrilaterals) heeled 20° and trimmed
// 1°, on one core. Target: ≤ 2 ms, so that a GZ curve at 1° steps and an equilibrium search
// (a few dozen evaluations each) cost well under a second. Also one GZ point (Newton with
// free trim) and a GZ curve 0-60° at 1°.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "stability/hull.hpp"

namespace st = abreast::stability;

static const st::ClosedHull& hull() {
  static const st::ClosedHull h(st::make_closed_box(200.0, 40.0, 25.0, 100, 40, 43), "box");
  return h;
}

static void BM_ImmersedOneAttitude(benchmark::State& state) {
  const st::ClosedHull& h = hull();
  const st::Attitude a{10.0, 20.0 * M_PI / 180, 1.0 * M_PI / 180};
  for (auto _ : state) benchmark::DoNotOptimize(h.immersed(a));
  state.counters["panels"] = 20040;
  state.counters["triangles"] = h.n_triangles();
}
BENCHMARK(BM_ImmersedOneAttitude)->Unit(benchmark::kMillisecond);

static void BM_GzPointFreeTrim(benchmark::State& state) {
  const st::ClosedHull& h = hull();
  const double V = 200.0 * 40.0 * 10.0;
  for (auto _ : state) benchmark::DoNotOptimize(st::at_heel(h, V, st::Vec3(0, 0, 10.0), 20.0 * M_PI / 180));
}
BENCHMARK(BM_GzPointFreeTrim)->Unit(benchmark::kMillisecond);

static void BM_GzCurve0To60(benchmark::State& state) {
  const st::ClosedHull& h = hull();
  const double V = 200.0 * 40.0 * 10.0;
  std::vector<double> heels;
  for (int k = 0; k <= 60; ++k) heels.push_back(k * M_PI / 180);
  for (auto _ : state) benchmark::DoNotOptimize(st::gz_curve(h, V, st::Vec3(0, 0, 10.0), heels));
}
BENCHMARK(BM_GzCurve0To60)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
