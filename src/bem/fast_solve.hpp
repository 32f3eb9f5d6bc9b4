// Fast solves of one dense complex system A x = B (B: N × m, every radiation and diffraction
// problem of a frequency) that give the double-precision LU result to a stated tolerance
// (SolverOptions::linear_solver, docs/performance_bem.md "Large problems").
//
// mixed (mixed-precision iterative refinement; Wilkinson 1963, Moler 1967, Langou et al.
//   2006 "Exploiting the performance of 32 bit floating point arithmetic", Higham,
//   "Accuracy and Stability of Numerical Algorithms" 2nd ed. §12.1): M = LU of fl₃₂(A)
//   (cgetrf, half the flops' time of zgetrf); x₀ = M⁻¹b, then r_k = b − A x_k with the
//   double A (zgemm), x_{k+1} = x_k + M⁻¹ r_k. The error contracts by ρ ≈ κ(A)·u₃₂ per step
//   (u₃₂ = 6e-8; the second-kind BEM systems have κ ~ 10-100). Stops when every column's
//   true residual ‖b − A x‖₂ ≤ (tolerance/10)·‖b‖₂ (as reuse below); fails when a step
//   shrinks the largest residual by less than 2 (κ u₃₂ too large) or after max_iterations
//   steps; on failure the double LU (zgetrf) of A solves instead (a fallback).
// reuse (flexible block GMRES in a recycled space; block FGMRES: O'Leary 1980, Saad 1993,
//   Saad 2003 §6.12 and §9.4.1; the recycled space as in GCRO, de Sturler 1999, and GCRO-DR,
//   Parks, de Sturler, Mackey, Johnson & Maiti 2006 §2, but spanned by the previous
//   frequencies' solutions instead of harmonic Ritz vectors): M = the single-precision LU of
//   the matrix of an earlier frequency ω₀ (A(ω) changes smoothly with ω: the wave part of the
//   Green function through ν = ω²/g). U = the last kRecycledSolutions (6) solutions, every
//   column (6m directions), C = A U orthonormal (one zgemm, CholQR2); x₀ = U R⁻¹Cᴴb is the
//   least-squares solution in span(U), then block FGMRES on (I − CCᴴ) A M⁻¹ from r₀ = b − CCᴴb,
//   z_k = M⁻¹v_k kept in double so that A Z = C B + V H̄ holds to double round-off; x = U R⁻¹
//   (Cᴴb − B y) + Z y minimises ‖b − A x‖ over span(U) + span(Z). The products M⁻¹V, A Z, the
//   Gram-Schmidt against [C V] and Z y are BLAS-3 on all m columns. Why: the extrapolation
//   of the previous solutions in ω (the earlier initial guess) left r₀ ≈ 0.2 at N = 7,977
//   (the diffraction solutions turn by k·L ≈ 0.4 rad a step along the 6 m box; quadratic
//   and cubic extrapolation no better), the span of 6 solutions 7e-4…3e-3 (3 solutions:
//   2e-2); the iterations then grow much less with ω − ω₀.
//   Stops when every column's true residual ‖b − A x‖₂ ≤ 0.3·tolerance·‖b‖₂ (0.1 before
//   2026-12-25 afternoon): the errors of A, B and F against the dense solve were measured at
//   0.04-0.25 × the final residual (the sweeps of bench_bem_large at N = 2,016 and 7,977, 23
//   frequencies with a dense solve, bottom, middle and top), so ≤ 0.075·tolerance: a tenfold
//   margin on the tolerance (at 1.0·tolerance, 1.3e-7 at the top of the N = 7,977 sweep, no
//   margin; the raw solution vector's error may reach κ(A) × the residual, A, B, F are
//   integrals of it), the
//   residual formed from the products A U and A Z the iterations computed (b − C(Cᴴb − B y)
//   − (A Z) y; A U = C R), not one more product: equal to a fresh ‖b − A x‖ to 1e-12 in
//   the tests. When to refactor: with
//   refactor_iterations = k > 0, after a frequency that needed more than k iterations; with
//   0 (auto, the default) by the renewal rule of least mean cost per frequency: refactor
//   when a frequency's iterations exceed the cycle's mean cost per frequency, the cycle's
//   cost being the LU's, modelled as N/(9m) iterations ((4/3)N³ flops of cgetrf, at about
//   the rate of zgemm, against 12N²m per iteration: zgemm 8N²m plus cgetrs 8N²m at half the
//   time; m columns), plus its iterations so far. Measured prices are lower (N = 7,977,
//   m = 17: 27 iterations from the idle kernel times, 35-42 from the CPU time of a sweep's
//   frequencies under load, against the model's 52), but the rule's optimum is flat: priced
//   N/(17m) the whole bench sweep took 405 iterations and 8 LUs against 457 and 6, the same
//   cost at 26 iterations an LU and more above (docs/performance_bem.md). No convergence in max_iterations: a
//   fresh single LU at ω and GMRES again; failing that, the double LU. The recycled space
//   drops its oldest solutions while A U's columns are numerically dependent (Gram-Schmidt
//   norm < 1e-6 of the column's), leaves out zero columns, and starts again when the shape
//   changes (the lids' onset); a first block with a zero or dependent column takes the
//   column-wise FGMRES (one basis per column) from x₀.
//   A matrix at ω = 0 or ∞ (another Green function) is never preconditioned by a finite ω's.
// Measured (tolerance 1e-6; error = max |X − X_dense| / max |X_dense| over A, B and F at one
// frequency): two unequal boxes without symmetry, N = 1,950 (tests/bem/test_bem_fast_solve):
// mixed 1 refinement step, 6.8e-15 to 1.3e-14; reuse from a fresh LU 2 iterations, 1.4e-14,
// from the previous frequency's LU (Δω/ω = 2 %, one recycled solution) 2 iterations, 5.3e-9;
// the top 10 of the N = 2,016 sweep with lids (same file): 4 iterations, ≤ 3.7e-8.
// A smooth synthetic family (N = 240, same test file): 1 iteration with 6 recycled solutions
// against 6 without. Benchmark sweeps (bench/bench_bem_large, N = 2,016 to 7,977, panels of
// λ/8 at the top frequency): mixed ≤ 1.5e-10; reuse over the whole 100-frequency sweep at
// N = 2,016 2.29 iterations and 0.06 LUs a frequency, error ≤ 3.1e-8 (16 frequencies
// checked); at N = 7,977 4.57 iterations (5.0 with the residual at tolerance/10) and 0.06 LUs
// a frequency, error ≤ 2.3e-8 (7 checked); the whole sweep 269 s wall on the idle 2 cores
// (2.69 s a frequency: assembly 0.54, LU 0.37, solves 1.77), against 10.7 s a frequency for
// the dense LU (docs/performance_bem.md: where the time goes, what was tried).
// Depends on: linalg (LAPACK/BLAS), solver.hpp's option types.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "bem/linalg.hpp"
#include "bem/solver.hpp"

namespace abreast::bem {

/// reuse: how many previous solutions span the recycled space (6 × the right-hand sides).
inline constexpr std::size_t kRecycledSolutions = 6;

/// Per symmetry block, kept between frequencies: the single-precision factorisation.
struct FastBlockState {
  CMatrix<float> lu;
  std::vector<int> pivots;
  double omega = std::numeric_limits<double>::quiet_NaN();  ///< the ω of lu (NaN: none)
  bool refactor_next = false;
  /// Cost of the current factorisation's cycle in GMRES iterations (the LU's modelled cost
  /// plus the iterations since) and the frequencies it served (refactor_iterations = 0).
  double cycle_cost = 0.0;
  int cycle_frequencies = 0;
  /// reuse: the solutions of the last frequencies solved (newest first, finite ω > 0, all of
  /// one shape), whose span is the recycled space of the next solve.
  std::vector<CMatrix<double>> previous;
  std::vector<double> previous_omega;
};

/// What one block's fast solve did (accumulated into SolveTimings by the solver).
struct FastSolveReport {
  int factorisations = 0;
  int iterations = 0;
  double residual = 0.0;
  int fallbacks = 0;
  bool reused = false;
  double lu_seconds = 0.0;  ///< time in LU factorisations (also inside solve's fallbacks)
};

/// Prepares the preconditioner of block matrix `a` assembled at ω: mixed, a fresh single LU;
/// reuse, the state's LU unless there is none, it is flagged for refactoring, or one of ω
/// and the state's ω is 0 or ∞ while the other is not (then a fresh one).
void fast_prepare(const LinearSolverOptions& o, double omega, const CMatrix<double>& a, FastBlockState& s,
                  FastSolveReport& r);

/// Solves a x = b in place in b (every column), to the options' tolerance. `a` is left as
/// it is, except on a fallback to the double LU (then it holds the LU factors).
void fast_solve(const LinearSolverOptions& o, double omega, CMatrix<double>& a, FastBlockState& s, CMatrix<double>& b,
                FastSolveReport& r);

}  // namespace abreast::bem
