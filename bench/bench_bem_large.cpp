// Large two-body problems without symmetry (issue 16): the cost per frequency of the dense
// double LU against the fast linear solves (bem/fast_solve.hpp: mixed precision, and GMRES
// preconditioned by a reused single-precision factorisation), with the breakdown
// assembly / factorisation / solves, and the error of each fast path against the dense
// solve (max |X − X_dense| / max |X_dense| over A, B and F at each frequency; the worst).
// Results: docs/performance_bem.md, "Large problems without symmetry".
//
// The problem: box A 6 × 1.2 × 0.4 m at the origin and box B 4 × 0.9 × 0.3 m at (0.8, 1.6)
// (no symmetry plane; the 430 m FLNG and 295 m carrier of the issue in ratio), with their
// waterplane lids (acting above their onset frequency: below it the system is the hull's
// alone, bem/solver.cpp); the panel size h is searched so that hull + lid panels ≈ the first
// argument. The frequencies are those of the sweep scaled to the mesh: 100 from
// 0.133 ω_max to ω_max, where λ(ω_max) = 8 h (panels of λ/8 at the top, as the issue's
// 1.5 rad/s for 27 m waves), 5 headings (0-180° by 45°), 12 radiation problems.
// Second argument, which frequencies: 0 the 4 highest of the sweep (the hardest for reuse:
// the kernel changes fastest there), 1 the 4 around its middle, 2 all 100, 3 all 100 with
// reuse alone (the sweep end to end; dense only at 4 of them, for the error).
// 4 frequencies per window (2 at N = 8,000). reuse solves the 6 frequencies before the window
// first (bem::kRecycledSolutions), untimed, so that the window starts as inside a sweep: from
// an earlier frequency's factorisation, with the recycled space of the previous solutions.
// Window 3 prints one line per frequency to stderr (assembly, factorisation, solve, CPU,
// iterations, factorisations, residual) and counts sweep_s (the sweep's wall time).
// Counters per method (dense_, mixed_, reuse_), means per frequency: asm_s, lu_s, sol_s,
// tot_s (wall, SolveTimings), cpu_s (process CPU, both threads); fast methods also iter
// (refinement steps or block-GMRES iterations), lus (factorisations), fallbacks (count),
// err (worst band error vs dense), res (largest relative residual).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <cstdio>

#include "bem/fast_solve.hpp"
#include "bem/linalg.hpp"
#include "bem/solver.hpp"
#include "reference/bodies.hpp"
#include "mesh/generators.hpp"

namespace {

using namespace abreast;

using test_support::make_body;

std::vector<bem::Body> two_unequal_boxes(double h) {
  return {make_body("A", mesh::make_box(6.0, 1.2, 0.4, h), Eigen::Vector3d::Zero()),
          make_body("B", mesh::make_box(4.0, 0.9, 0.3, h).translated({0.8, 1.6, 0.0}), Eigen::Vector3d(0.8, 1.6, 0.0))};
}

int unknowns(double h) {
  const bem::Solver s(two_unequal_boxes(h), bem::Environment{}, {});
  return s.n_panels() + s.n_lid_panels();
}

// Panel size giving within 3 % of n unknowns (N ~ 1/h²).
double panel_size_for(int n) {
  double h = 0.13 * std::sqrt(1919.0 / n);
  for (int it = 0; it < 8; ++it) {
    const double ratio = double(unknowns(h)) / n;
    if (std::abs(ratio - 1.0) < 0.03) break;
    h *= std::sqrt(ratio);
  }
  return h;
}

double band_error(const Eigen::MatrixXd& x, const Eigen::MatrixXd& ref) {
  return (x - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}
double band_error(const Eigen::MatrixXcd& x, const Eigen::MatrixXcd& ref) {
  return (x - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}

// Process CPU time (all threads), s: on a machine shared with other jobs the wall times
// stretch by the load, the CPU time much less.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Totals {
  double cpu = 0, assembly = 0, factorisation = 0, solution = 0, total = 0, iterations = 0, factorisations = 0, fallbacks = 0;
  double error = 0, residual = 0;
};

void BM_LargeTwoBody(benchmark::State& state) {
  const int n_target = int(state.range(0));
  const int window = int(state.range(1));
  omp_set_num_threads(2);
  bem::set_blas_threads(2);
  const double h = panel_size_for(n_target);
  const double g = 9.81;
  const double omega_max = std::sqrt(g * 2 * std::numbers::pi / (8 * h));
  const double omega_min = 0.133 * omega_max;
  std::vector<double> sweep(100);
  for (int i = 0; i < 100; ++i) sweep[std::size_t(i)] = omega_min + (omega_max - omega_min) * i / 99.0;
  const bool whole = window >= 2;
  const bool sweep_alone = window == 3;  // reuse only; dense at a few frequencies
  const int first = window == 0 ? 96 : window == 1 ? 48 : 0;
  const int count = whole ? 100 : n_target >= 8000 ? 2 : 4;
  const auto checked = [&](int i) { return !sweep_alone || i % 33 == 0; };  // 0, 33, 66, 99
  const std::vector<double> headings{0.0, std::numbers::pi / 4, std::numbers::pi / 2, 3 * std::numbers::pi / 4,
                                     std::numbers::pi};
  const bem::SolveMethod methods[3] = {bem::SolveMethod::dense, bem::SolveMethod::mixed, bem::SolveMethod::reuse};
  Totals tot[3];
  std::vector<bem::FrequencyResult> dense(100);
  int n = 0;
  double sweep_wall = 0;
  for (auto _ : state) {
    for (int k = 0; k < 3; ++k) {
      if (sweep_alone && k == 1) continue;  // no mixed
      bem::SolverOptions opt;
      opt.linear_solver.method = methods[k];
      const bem::Solver solver(two_unequal_boxes(h), bem::Environment{}, opt);
      n = solver.n_panels() + solver.n_lid_panels();
      // reuse: start as inside a sweep (an earlier factorisation, the recycled solutions).
      if (first > 0 && methods[k] == bem::SolveMethod::reuse)
        for (int i = std::max(0, first - int(bem::kRecycledSolutions)); i < first; ++i)
          solver.solve(sweep[std::size_t(i)], headings);
      const double w0 = omp_get_wtime();
      for (int i = first; i < first + count; ++i) {
        if (k == 0 && !checked(i)) continue;
        bem::SolveTimings t;
        const double c0 = cpu_seconds();
        bem::FrequencyResult r = solver.solve(sweep[std::size_t(i)], headings, nullptr, &t);
        Totals& a = tot[k];
        a.cpu += cpu_seconds() - c0;
        a.assembly += t.assembly;
        a.factorisation += t.factorisation;
        a.solution += t.solution;
        a.total += t.total;
        a.iterations += t.iterations;
        a.factorisations += t.factorisations;
        a.fallbacks += t.fallbacks;
        a.residual = std::max(a.residual, t.residual);
        if (sweep_alone && k == 2) {
          std::fprintf(stderr,
                       "reuse %3d omega %.4f: asm %.2f lu %.2f solve %.2f total %.2f s, cpu %.2f s, %d iterations, "
                       "%d LUs, residual %.1e\n",
                       i, sweep[std::size_t(i)], t.assembly, t.factorisation,
                       t.solution, t.total, cpu_seconds() - c0, t.iterations, t.factorisations, t.residual);
        }
        if (k == 0) {
          dense[std::size_t(i)] = std::move(r);
        } else if (checked(i)) {
          const bem::FrequencyResult& d = dense[std::size_t(i)];
          a.error = std::max({a.error, band_error(r.added_mass, d.added_mass),
                              band_error(r.radiation_damping, d.radiation_damping),
                              band_error(r.excitation(), d.excitation())});
        }
      }
      if (k == 2) sweep_wall = omp_get_wtime() - w0;
    }
  }
  state.counters["unknowns"] = n;
  if (sweep_alone) state.counters["sweep_s"] = sweep_wall;
  state.counters["panel_size_m"] = h;
  state.counters["omega_first"] = sweep[std::size_t(first)];
  state.counters["omega_last"] = sweep[std::size_t(first + count - 1)];
  const char* names[3] = {"dense", "mixed", "reuse"};
  for (int k = 0; k < 3; ++k) {
    if (sweep_alone && k == 1) continue;
    const std::string p = std::string(names[k]) + "_";
    const Totals& a = tot[k];
    const int solved = sweep_alone && k == 0 ? 4 : count;
    state.counters[p + "asm_s"] = a.assembly / solved;
    state.counters[p + "lu_s"] = a.factorisation / solved;
    state.counters[p + "sol_s"] = a.solution / solved;
    state.counters[p + "tot_s"] = a.total / solved;
    state.counters[p + "cpu_s"] = a.cpu / solved;
    if (k > 0) {
      state.counters[p + "iter"] = a.iterations / solved;
      state.counters[p + "lus"] = a.factorisations / solved;
      state.counters[p + "fallbacks"] = a.fallbacks;
      state.counters[p + "err"] = a.error;
      state.counters[p + "res"] = a.residual;
    }
  }
}

}  // namespace

// One repetition each: N = 8,000 takes ~15 s per dense LU on 2 cores.
BENCHMARK(BM_LargeTwoBody)
    ->ArgsProduct({{2000, 5000, 8000}, {0, 1}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(BM_LargeTwoBody)->Args({2000, 2})->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
// The speed target end to end (~5 min of an idle machine; --benchmark_filter=/8000/3/):
BENCHMARK(BM_LargeTwoBody)->ArgsProduct({{2000, 8000}, {3}})->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

BENCHMARK_MAIN();
