// The frequency study's peak memory, estimated before it starts (issue 16, "Memory"), and
// the memory it may use. Per process (one MPI rank), resident bytes:
//   matrices  2 · n_blocks · block_rows · block_unknowns · b    the influence matrices S and
//             K/D of every symmetry block, kept between frequencies (bem/solver.cpp Blocks;
//             the LU is in place); b = 16 (complex double) or 8 (complex float, precision:
//             single)
//   rhs       10 · N · m · 16                   right-hand sides, σ, φ, their symmetric
//             components and the solution kept for gauges and drift (≈ 10 N × m complex
//             double matrices alive at once in Solver::solve), N = hull + lid panels,
//             m = radiating DOFs + headings
//   field     6 · n_points · N · 16             the free-surface elevation's influence rows
//             (Solver::field: S, D and their ± differences for the gradient at once),
//             n_points = max(gauges, grid points); 0 without gauges or grid
//   threads   threads · 12 MiB                   OpenBLAS's work buffers (measured below: about
//             8 MiB resident at 1 and at 2 threads; 12 per thread keeps the estimate above)
//   baseline  the process's peak resident set when the estimate is made (meshes,
//             hydrostatics, the solver set up, the program itself)
// It does not count the drift's control-surface field points or a fast solve path's extra
// copies. Measured (ru_maxrss, two bodies without symmetry, 1 frequency, 3 headings, double
// precision; docs/cluster.md "Memory"): N = 1,580: estimate 117 MiB (1 thread) / 129 MiB
// (2 threads) against 110 / 111 MiB measured (+6 % / +16 %); N = 3,020: 326 / 338 MiB
// against 322 / 323 MiB (+1.2 % / +4.6 %). The field term is not measured separately.
// Available: a limit given by the user (FrequencyStudyOptions::max_memory_mb; the CLI's
// --max-memory or ABREAST_MAX_MEMORY), per process; otherwise MemAvailable of /proc/meminfo
// shared by the group's ranks on the machine: (estimate − baseline) · ranks_on_node must fit
// in it (what is resident already is not in MemAvailable).
// Fast linear solves (linear_solver: mixed | reuse, bem/fast_solve.hpp) add their single-precision
// LU per block (8 bytes a complex entry; kept between frequencies) and, for reuse, the Krylov
// bases and the recycled space of the previous solutions (at most (3 max_iterations + 31) × the
// right-hand sides, bem/fast_solve.hpp; the bases grow with the iterations, most solves use < 10):
// measured before the recycled space (reuse, N = 1,124, 1 thread): 95 MiB estimated (18 of them
// this term, then (max_iterations + 3) blocks) against 81 MiB ru_maxrss; without the term the
// estimate, 77 MiB, was below the peak.
// Depends on: study/summary (the solver's sizes), bem/fast_solve (kRecycledSolutions).
#pragma once

#include <string>

#include "study/summary.hpp"

namespace abreast::study {

struct MemoryEstimate {
  double matrices_mb = 0, rhs_mb = 0, field_mb = 0, threads_mb = 0, baseline_mb = 0;
  double fast_solve_mb = 0;  ///< the fast linear solves' single LU and Krylov workspace (0: dense)
  double total_mb() const { return matrices_mb + rhs_mb + field_mb + threads_mb + baseline_mb + fast_solve_mb; }
  /// "1234 MiB (matrices 1100, right-hand sides 20, field 0, threads 64, baseline 50)"
  std::string describe() const;
};

/// The estimate above from the solver's sizes in `f` (describe_solver filled), with
/// `n_points` field points, `threads` OpenMP threads and `baseline_mb` resident already.
MemoryEstimate estimate_solve_memory(const FrequencySummary& f, int n_points, int threads, double baseline_mb);

/// MemAvailable of /proc/meminfo, MiB; NaN when it cannot be read.
double available_memory_mb();

/// A memory size "800M", "1.5G", "2GiB", "512MiB", "100000K", "3e9" (bytes) as MiB
/// (K, M, G, T: powers of 1024, with or without "iB"/"B"). Throws std::invalid_argument
/// naming what was expected.
double parse_memory_size_mb(const std::string& text);

}  // namespace abreast::study
