// See solve_memory.hpp.
#include "study/solve_memory.hpp"
#include "bem/fast_solve.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace abreast::study {

std::string MemoryEstimate::describe() const {
  return fmt::format("{:.0f} MiB (matrices {:.0f}, right-hand sides {:.0f}, field points {:.0f}, threads {:.0f}, "
                     "baseline {:.0f}{})",
                     total_mb(), matrices_mb, rhs_mb, field_mb, threads_mb, baseline_mb,
                     fast_solve_mb > 0 ? fmt::format(", fast linear solve {:.0f}", fast_solve_mb) : std::string());
}

MemoryEstimate estimate_solve_memory(const FrequencySummary& f, int n_points, int threads, double baseline_mb) {
  constexpr double MiB = 1024.0 * 1024.0;
  const double b = f.precision == "single" ? 8.0 : 16.0;
  const double n = double(f.n_panels) + double(f.n_lid_panels);
  const double m = double(f.n_radiating_dofs) + double(f.n_headings);
  MemoryEstimate e;
  e.matrices_mb = 2.0 * f.n_symmetry_blocks * double(f.block_rows) * double(f.block_unknowns) * b / MiB;
  e.rhs_mb = 10.0 * n * m * 16.0 / MiB;
  e.field_mb = 6.0 * double(n_points) * n * 16.0 / MiB;
  e.threads_mb = 12.0 * std::max(threads, 1);
  e.baseline_mb = baseline_mb;
  if (f.linear_solver != "dense") {
    const double single_lu = f.n_symmetry_blocks * double(f.block_rows) * double(f.block_unknowns) * 8.0 / MiB;
    // reuse at most: the bases V, Z and A Z (3 max_iterations + 1 blocks of the right-hand
    // sides' size), the previous solutions and the recycled space's transients (5 × kRecycledSolutions).
    const double blocks = 3.0 * f.linear_solver_max_iterations + 1.0 + 5.0 * double(bem::kRecycledSolutions);
    const double krylov = f.linear_solver == "reuse" ? blocks * n * m * 16.0 / MiB : 0.0;
    e.fast_solve_mb = single_lu + krylov;
  }
  return e;
}

double available_memory_mb() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb / 1024.0;
  return NAN;
}

double parse_memory_size_mb(const std::string& text) {
  const auto bad = [&] {
    return std::invalid_argument("memory size '" + text +
                                 "' (expected a number with K, M, G or T (powers of 1024, e.g. 800M, 1.5GiB), or bytes)");
  };
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    throw bad();
  }
  std::string unit = text.substr(used);
  for (auto& ch : unit) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  if (unit.size() > 1 && (unit.substr(1) == "IB" || unit.substr(1) == "B")) unit = unit.substr(0, 1);
  double scale = 0;  // bytes per unit
  if (unit.empty() || unit == "B") scale = 1;
  else if (unit == "K") scale = 1024.0;
  else if (unit == "M") scale = 1024.0 * 1024.0;
  else if (unit == "G") scale = 1024.0 * 1024.0 * 1024.0;
  else if (unit == "T") scale = 1024.0 * 1024.0 * 1024.0 * 1024.0;
  else throw bad();
  if (!(v > 0) || !std::isfinite(v)) throw bad();
  return v * scale / (1024.0 * 1024.0);
}

}  // namespace abreast::study
