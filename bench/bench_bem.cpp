// Timing of the BEM solver per frequency (src/bem): assembly, LU and solves as reported by
// Solver::solve's SolveTimings, zgetrf alone on a matrix of the same size for comparison,
// 1 and 2 threads (OpenMP for the assembly, OpenBLAS for the LU; set in turn, never both
// running at once), peak resident memory (getrusage). The Green-function evaluations are
// benchmarked by bench_green. Results: docs/performance_bem.md.
#include <benchmark/benchmark.h>
#include <omp.h>
#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "bem/linalg.hpp"
#include "bem/solver.hpp"
#include "reference/bodies.hpp"
#include "bem/symmetry.hpp"
#include "mesh/generators.hpp"

namespace {

using namespace abreast;

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

void set_threads(int n) {
  omp_set_num_threads(n);
  bem::set_blas_threads(n);
}

// Hemisphere panel size giving about n panels (measured: 756 at 0.1, 1408 at 0.07).
double hemisphere_panel_size(int n) { return 0.1 * std::sqrt(756.0 / n); }

using test_support::make_body;

void report(benchmark::State& state, const bem::SolveTimings& t, int n_panels) {
  state.counters["panels"] = n_panels;
  state.counters["assembly_s"] = t.assembly;
  state.counters["lu_s"] = t.factorisation;
  state.counters["solve_s"] = t.solution;
  state.counters["total_s"] = t.total;
  state.counters["peak_rss_MB"] = peak_rss_mb();
}

// zgetrf alone (as lu_factor calls it) on a diagonally dominant random matrix of size n,
// seconds, on a fresh copy each time.
double time_zgetrf(int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  bem::CMatrix<double> a0(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) a0(i, j) = {u(rng) / n, u(rng) / n};
  a0.diagonal().array() += 1.0;
  bem::CMatrix<double> a = a0;
  std::vector<int> piv;
  const auto t0 = std::chrono::steady_clock::now();
  bem::lu_factor<double>(a, piv);
  benchmark::DoNotOptimize(a.data());
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Peak resident memory since the last reset_peak_rss(), MB (Linux: /proc/self/clear_refs
// "5" resets VmHWM; elsewhere the process-wide getrusage peak).
void reset_peak_rss() {
  if (std::FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
    std::fputs("5", f);
    std::fclose(f);
  }
}
double peak_rss_since_reset_mb() {
  if (std::FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f)) {
      long kb = 0;
      if (std::sscanf(line, "VmHWM: %ld kB", &kb) == 1) {
        std::fclose(f);
        return double(kb) / 1024.0;
      }
    }
    std::fclose(f);
  }
  return peak_rss_mb();
}

// Hemisphere mesh with about n panels: the panel size is searched (the count is a step
// function of it) so that the count is within a few percent of n.
mesh::Mesh hemisphere_with_about(int n) {
  double h = hemisphere_panel_size(n);
  mesh::Mesh best = mesh::make_sphere(1.0, Eigen::Vector3d::Zero(), h);
  for (int it = 0; it < 12; ++it) {
    const double ratio = double(best.expanded().n_panels()) / n;
    if (std::abs(ratio - 1.0) < 0.02) break;
    h *= std::sqrt(ratio);
    mesh::Mesh m = mesh::make_sphere(1.0, Eigen::Vector3d::Zero(), h);
    if (std::abs(double(m.expanded().n_panels()) / n - 1.0) < std::abs(ratio - 1.0)) best = std::move(m);
  }
  return best;
}

// One frequency, full solve (symmetry off, no lid: the matrix is N × N for N hull panels),
// 6 radiation + 1 diffraction problems, then zgetrf alone on a random N × N matrix with the
// same threads, in the same repetition (so that both see the same machine load). Counters:
// the phases, zgetrf_s, ratio = total / zgetrf (the target of issue 3: ≤ 1.5 from 1000
// panels), asm_solve_over_lu = (assembly + solves) / LU (target ≤ 0.5), and peak memory
// against the two complex N × N matrices (2 × 16 N² bytes).
// Third argument: 1 = with the waterplane lid (N = hull + lid panels), for information.
// Fourth argument: 1 = precision: single (complex float matrices and cgetrf; the ratio is still
// taken against the double zgetrf).
void BM_FrequencyFull(benchmark::State& state) {
  const int n_target = int(state.range(0));
  const int threads = int(state.range(1));
  set_threads(threads);
  reset_peak_rss();
  bem::SolverOptions opt;
  opt.use_symmetry = false;
  opt.irregular_frequency_lid = state.range(2) != 0;
  const bool single = state.range(3) != 0;
  if (single) opt.precision = bem::Precision::single_precision;
  const bem::Solver solver({make_body("hemisphere", hemisphere_with_about(n_target), Eigen::Vector3d::Zero())},
                           bem::Environment{}, opt);
  const int n = solver.n_panels() + solver.n_lid_panels();
  bem::SolveTimings t;
  solver.solve(3.0, {0.0});  // warm-up: the matrices' memory is then reused (steady state)
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.solve(3.0, {0.0}, nullptr, &t));
  }
  const double rss = peak_rss_since_reset_mb();
  const double lu_alone = time_zgetrf(n);
  report(state, t, solver.n_panels());
  state.counters["unknowns"] = n;
  state.counters["threads"] = threads;
  state.counters["zgetrf_s"] = lu_alone;
  state.counters["ratio"] = t.total / lu_alone;
  state.counters["asm_solve_over_lu"] = (t.assembly + t.solution) / t.factorisation;
  state.counters["peak_rss_MB"] = rss;
  state.counters["matrices_MB"] = (single ? 8.0 : 16.0) * 2.0 * double(n) * double(n) / (1024.0 * 1024.0);
}

// zgetrf alone, for the record (BM_FrequencyFull measures it beside each solve).
void BM_Zgetrf(benchmark::State& state) {
  set_threads(int(state.range(1)));
  for (auto _ : state) state.SetIterationTime(time_zgetrf(int(state.range(0))));
}

// Hemisphere with both symmetry planes (4 blocks), 6 radiation + 1 diffraction; third
// argument: waterplane lid (irregular-frequency removal) on (1) or off (0).
void BM_HemisphereSymmetric(benchmark::State& state) {
  set_threads(int(state.range(1)));
  bem::SolverOptions opt;
  opt.irregular_frequency_lid = state.range(2) != 0;
  const bem::Solver solver(
      {make_body("hemisphere", mesh::make_sphere(1.0, Eigen::Vector3d::Zero(), hemisphere_panel_size(int(state.range(0)))),
            Eigen::Vector3d::Zero())},
      bem::Environment{}, opt);
  bem::SolveTimings t;
  solver.solve(3.0, {0.0});  // warm-up
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve(3.0, {0.0}, nullptr, &t));
  report(state, t, solver.n_panels());
  state.counters["lid_panels"] = solver.n_lid_panels();
  state.counters["blocks"] = solver.symmetry().n_elements;
}

// Direct formulation, the same hemisphere: the lid adds least-squares rows (QR instead of LU).
void BM_HemisphereDirect(benchmark::State& state) {
  set_threads(1);
  bem::SolverOptions opt;
  opt.formulation = bem::Formulation::direct;
  opt.irregular_frequency_lid = state.range(0) != 0;
  const bem::Solver solver(
      {make_body("hemisphere", mesh::make_sphere(1.0, Eigen::Vector3d::Zero(), hemisphere_panel_size(2000)),
            Eigen::Vector3d::Zero())},
      bem::Environment{}, opt);
  bem::SolveTimings t;
  solver.solve(3.0, {0.0});  // warm-up
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve(3.0, {0.0}, nullptr, &t));
  report(state, t, solver.n_panels());
  state.counters["lid_panels"] = solver.n_lid_panels();
}

// Two barges 2.47 × 0.6 × 0.1 m side by side (gap 0.12 m), ~1500 panels each (0.039 m: 1504), both
// symmetry planes, 12 radiation + 4 diffraction problems.
// Second argument: 0 no lids, 1 waterplane lids, 2 waterplane lids + the gap damping lid.
void BM_TwoBarges(benchmark::State& state) {
  set_threads(int(state.range(0)));
  const mesh::Mesh b = mesh::make_box(2.47, 0.6, 0.1, 0.039);
  bem::SolverOptions opt;
  opt.irregular_frequency_lid = state.range(1) >= 1;
  // The lids acting (lid_onset 0), as they do from 0.9 × their first irregular frequency (9.3 rad/s
  // here; below it a lid costs nothing: the hull-only solve, theory_bem.md §9).
  opt.lid_onset = 0.0;
  if (state.range(1) == 2) opt.damping_lids.push_back(bem::DampingLid{});
  const bem::Solver solver({make_body("barge1", b.translated(Eigen::Vector3d(0, -0.36, 0)), Eigen::Vector3d(0, -0.36, 0)),
                            make_body("barge2", b.translated(Eigen::Vector3d(0, 0.36, 0)), Eigen::Vector3d(0, 0.36, 0))},
                           bem::Environment{}, opt);
  bem::SolveTimings t;
  const std::vector<double> headings{0.0, 0.5236, 1.0472, 1.5708};
  solver.solve(7.0, headings);  // warm-up
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve(7.0, headings, nullptr, &t));
  report(state, t, solver.n_panels());
  state.counters["lid_panels"] = solver.n_lid_panels();
  state.counters["blocks"] = solver.symmetry().n_elements;
}

// Source formulation, panel-averaged normal derivative (SolverOptions::averaged_normal_derivative,
// theory_bem.md §4.1) off (0, the centroid rule) and on (1), 1 thread, ω = 3 rad/s, heading 0.
// First argument: 0 the unsymmetric reciprocity pair of tests/bem/test_bem_validation.cpp
// (box + cylinder, 0.035 m, 2179 panels, no lid); 1 the two barges of examples/ (0.05 m
// panels, 1696 + 1152 lid panels, both symmetry planes); 2 the same at 0.039 m (3008 + 1792).
// Counters construct_s, construct_cpu_s: the Solver's constructor, wall and CPU time of this
// thread (the averaged rule's Rankine table is built there, once per solver); the phases are
// per frequency (wall). On a loaded machine compare the CPU column (this thread's CPU time
// per solve: with 1 thread all of the work).
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
void BM_AveragedNormal(benchmark::State& state) {
  set_threads(1);
  bem::SolverOptions opt;
  opt.averaged_normal_derivative = state.range(1) != 0;
  std::vector<bem::Body> bodies;
  if (state.range(0) == 0) {
    opt.irregular_frequency_lid = false;
    bodies = {make_body("box", mesh::make_box(1.0, 0.5, 0.3, 0.035).translated(Eigen::Vector3d(0.13, -0.71, 0)),
                   Eigen::Vector3d(0.13, -0.71, -0.05)),
              make_body("cylinder", mesh::make_cylinder(0.3, 0.4, 0.035).translated(Eigen::Vector3d(0.37, 0.52, 0)),
                   Eigen::Vector3d(0.37, 0.52, -0.1))};
  } else {
    const mesh::Mesh b = mesh::make_box(2.47, 0.6, 0.1, state.range(0) == 1 ? 0.05 : 0.039);
    bodies = {make_body("barge1", b.translated(Eigen::Vector3d(0, -0.36, 0)), Eigen::Vector3d(0, -0.36, 0)),
              make_body("barge2", b.translated(Eigen::Vector3d(0, 0.36, 0)), Eigen::Vector3d(0, 0.36, 0))};
  }
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_s();
  const bem::Solver solver(bodies, bem::Environment{}, opt);
  const double construct_cpu = thread_cpu_s() - c0;
  const double construct = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  bem::SolveTimings t;
  solver.solve(3.0, {0.0});  // warm-up
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve(3.0, {0.0}, nullptr, &t));
  report(state, t, solver.n_panels());
  state.counters["construct_s"] = construct;
  state.counters["construct_cpu_s"] = construct_cpu;
  state.counters["lid_panels"] = solver.n_lid_panels();
  state.counters["blocks"] = solver.symmetry().n_elements;
}

}  // namespace

// The issue-3 table: median of 5 (500-2000 panels) and 3 (4000) repetitions, 1 and 2 threads.
BENCHMARK(BM_FrequencyFull)
    ->ArgsProduct({{500, 1000, 2000}, {1, 2}, {0}, {0}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();
BENCHMARK(BM_FrequencyFull)
    ->ArgsProduct({{4000}, {1, 2}, {0}, {0}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();
// With the waterplane lid (the default of SolverOptions): 2000 hull panels + the lid; and
// precision: single, for its speed against double (its accuracy: test_bem_unit SinglePrecision*).
BENCHMARK(BM_FrequencyFull)
    ->Args({2000, 1, 1, 0})
    ->Args({2000, 2, 1, 0})
    ->ArgsProduct({{1000, 2000, 4000}, {1, 2}, {0}, {1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();
BENCHMARK(BM_Zgetrf)
    ->ArgsProduct({{500, 1000, 2000, 4000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->UseManualTime();
BENCHMARK(BM_HemisphereSymmetric)
    ->ArgsProduct({{2000}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();
BENCHMARK(BM_HemisphereDirect)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK(BM_AveragedNormal)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK(BM_TwoBarges)->ArgsProduct({{1, 2}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();

// BENCHMARK_MAIN with the OpenBLAS threading in the context (the pthread build competes with
// the assembly's OpenMP threads: CMakeLists.txt selects the OpenMP build).
int main(int argc, char** argv) {
  benchmark::AddCustomContext("openblas_threading", bem::blas_threading());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
