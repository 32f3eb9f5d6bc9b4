// One pair-symmetric assembly (src/bem/assembly.hpp) of the hemisphere without lid, deep water,
// ω = 3 rad/s, symmetry off: the unit of the issue-3 instruction counts. Run under callgrind,
//   valgrind --tool=callgrind --toggle-collect='*fill_pair_symmetric*' build/count_assembly 1000
// (the table build is outside the collected region; two assemblies, divide by 2); prints the
// panel count and wall times. A second argument repeats the fill that many times (for perf:
//   perf record -g build/count_assembly 1000 30).
// Not a benchmark of record (bench_bem BM_FrequencyFull is), a load-independent profile.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "bem/assembly.hpp"
#include "bem/panels.hpp"
#include "bem/solver.hpp"
#include "green/deep_water.hpp"
#include "mesh/generators.hpp"

int main(int argc, char** argv) {
  using namespace abreast;
  const int n_target = argc > 1 ? std::atoi(argv[1]) : 1000;
  // Panel size for about n_target panels (bench_bem's hemisphere_panel_size; first guess only).
  const double h = 0.1 * std::sqrt(756.0 / n_target);
  bem::Body b;
  b.name = "hemisphere";
  b.mesh = mesh::make_sphere(1.0, Eigen::Vector3d::Zero(), h);
  b.reference_point = Eigen::Vector3d::Zero();
  const bem::PanelSet set = bem::make_panel_set({b});
  const green::DeepWaterGreen wave;
  bem::GreenSetup g;
  g.nu = 9.0 / 9.81;
  g.wave = &wave;
  bem::CMatrix<double> s, dn;
  const int n = set.size();
  // Twice: the first fill also pays the page faults of fresh memory (≈ 15 µs per 4 KB page
  // on the benchmark VM, 0.1 s at 1000 panels); a frequency sweep reuses the matrices.
  const int passes = argc > 2 ? std::atoi(argv[2]) : 2;
  for (int pass = 0; pass < passes; ++pass) {
    const auto t0 = std::chrono::steady_clock::now();
    bem::fill_pair_symmetric<double>(set, g, false, n, n, n, s, dn);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%d panels, assembly %d: %.4f s (%.1f ns per entry), S(0,1) = %.6e\n", n, pass + 1, dt,
                1e9 * dt / (double(n) * n), std::abs(s(0, 1)));
  }
  return 0;
}
