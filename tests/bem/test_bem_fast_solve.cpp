// The fast linear solves of the BEM (bem/fast_solve.hpp, SolverOptions::linear_solver) on a
// two-body problem without symmetry (issue 16, Done-when 1): two boxes of different size
// side by side, the smaller shifted along x (N ≈ 2,000 unknowns, no symmetry plane applies;
// without waterplane lids, which since the lid onset rule act only near the boxes' first
// irregular frequency, ~5.5 rad/s, and would leave a hull-only system at these ω anyway). Every path must match the dense double solve within
// its tolerance, and the fallbacks must give the dense result.
//
// Error measure: for each of A, B and the excitation F at one frequency,
// max over entries |X_fast − X_dense| / max over entries |X_dense|, i.e. relative to the
// largest entry of that quantity at that frequency. Not per entry: entries that physics
// makes tiny (couplings ~1e-6 of the diagonal between unrelated DOFs) carry round-off of
// the large ones and have no relative accuracy in any solve; the band maximum is what a
// user reads from the curves (issue 16: "1e-6 relative on A, B, F").
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "bem/fast_solve.hpp"
#include "bem/solver.hpp"
#include "bem/symmetry.hpp"
#include "mesh/generators.hpp"
#include "reference/bodies.hpp"

namespace abreast::bem {
namespace {

using test_support::make_body;

// Box A 6 × 1.2 × 0.4 m at the origin, box B 4 × 0.9 × 0.3 m at (0.8, 1.6): no plane x = 0
// or y = 0 maps the pair onto itself. 0.1 m panels: 1,296 + 654 = 1,950 hull panels
// (printed by the first test).
std::vector<Body> two_unequal_boxes(double h = 0.10) {
  return {make_body("A", mesh::make_box(6.0, 1.2, 0.4, h)),
          make_body("B", mesh::make_box(4.0, 0.9, 0.3, h).translated({0.8, 1.6, 0.0}), {0.8, 1.6, 0.0})};
}

double band_error(const Eigen::MatrixXd& x, const Eigen::MatrixXd& ref) {
  return (x - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}
double band_error(const Eigen::MatrixXcd& x, const Eigen::MatrixXcd& ref) {
  return (x - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}
double worst_error(const FrequencyResult& r, const FrequencyResult& ref) {
  return std::max({band_error(r.added_mass, ref.added_mass), band_error(r.radiation_damping, ref.radiation_damping),
                   band_error(r.excitation(), ref.excitation())});
}

SolverOptions no_lid() {
  SolverOptions o;
  o.irregular_frequency_lid = false;
  return o;
}

SolverOptions with(SolveMethod m, double tolerance = 1e-6, int max_iterations = 30) {
  SolverOptions o = no_lid();
  o.linear_solver.method = m;
  o.linear_solver.tolerance = tolerance;
  o.linear_solver.max_iterations = max_iterations;
  return o;
}

// Two neighbouring frequencies of a 100-frequency sweep to 1.5 rad/s scaled to these boxes
// (Δω/ω ≈ 2 %), one heading oblique so that every DOF is excited.
const std::vector<double> kOmegas = {2.5, 2.55};
const std::vector<double> kHeadings = {0.0, 0.6};

struct Reference {
  Solver solver{two_unequal_boxes(), Environment{}, no_lid()};
  std::vector<FrequencyResult> results;
  Reference() {
    for (double w : kOmegas) results.push_back(solver.solve(w, kHeadings));
  }
};
const Reference& reference() {
  static const Reference r;
  return r;
}

TEST(BemFastSolve, TheTwoBoxesHaveNoSymmetryAndAboutTwoThousandUnknowns) {
  const Solver& s = reference().solver;
  EXPECT_EQ(s.symmetry().n_elements, 1);
  EXPECT_EQ(s.n_lid_panels(), 0);
  const int n = s.n_panels();
  std::printf("two unequal boxes: %d hull panels = unknowns\n", n);
  EXPECT_GT(n, 1800);
  EXPECT_LT(n, 2300);
}

// Mixed precision: every frequency within 1e-6 of the dense double solve, a few
// refinement steps each, no fallback, one single-precision LU per frequency.
TEST(BemFastSolve, MixedPrecisionMatchesDenseDouble) {
  const Solver s(two_unequal_boxes(), Environment{}, with(SolveMethod::mixed));
  for (std::size_t i = 0; i < kOmegas.size(); ++i) {
    SolveTimings t;
    const FrequencyResult r = s.solve(kOmegas[i], kHeadings, nullptr, &t);
    const double err = worst_error(r, reference().results[i]);
    std::printf("mixed, omega %.3g: %d refinement steps, residual %.2e, error vs dense %.2e\n", kOmegas[i],
                t.iterations, t.residual, err);
    EXPECT_LE(err, 1e-6);
    EXPECT_EQ(t.fallbacks, 0);
    EXPECT_EQ(t.factorisations, 1);
    EXPECT_GE(t.iterations, 1);
    EXPECT_LE(t.iterations, 5) << "κ u32 ~ 1e-5: a few steps reach 1e-6";
  }
}

// Reuse: the first frequency factors (single precision) and iterates, the second is
// preconditioned by the first frequency's factors (no LU), both within 1e-6 of dense.
TEST(BemFastSolve, ReusedFactorisationGmresMatchesDenseDouble) {
  const Solver s(two_unequal_boxes(), Environment{}, with(SolveMethod::reuse));
  for (std::size_t i = 0; i < kOmegas.size(); ++i) {
    SolveTimings t;
    const FrequencyResult r = s.solve(kOmegas[i], kHeadings, nullptr, &t);
    const double err = worst_error(r, reference().results[i]);
    std::printf("reuse, omega %.3g: %d factorisations, %d GMRES iterations (all columns), residual %.2e, "
                "error vs dense %.2e\n",
                kOmegas[i], t.factorisations, t.iterations, t.residual, err);
    EXPECT_LE(err, 1e-6);
    EXPECT_LE(t.residual, 3e-7) << "the stopping rule: 0.3 tolerance";
    EXPECT_EQ(t.fallbacks, 0);
    EXPECT_EQ(t.factorisations, i == 0 ? 1 : 0);
    EXPECT_EQ(t.reused, i != 0);
  }
}

// The top of a sweep, where the kernel changes fastest and reuse iterates most: the two
// boxes with their waterplane lids acting (panels of 0.127 m, N ≈ 2,000 hull + lid unknowns:
// bench/bench_bem_large's N = 2,000 case), the last 10 of its 100 frequencies (panels of λ/8
// at the last), one Solver through them as in a sweep. The default tolerance 1e-6 stops at a
// residual of 3e-7 (fast_solve.hpp); A, B and F must be within 1e-6 of the dense solve, and
// within 1e-7: the tenfold margin the stopping rule was chosen for (measured over the whole
// 100-frequency sweep: ≤ 4.3e-8 here, ≤ 5.3e-8 at N = 7,977; error/residual ≤ 0.25).
TEST(BemFastSolve, ReuseAtTheTopOfASweepWithLidsMatchesDenseDouble) {
  const double h = 0.1273, g = 9.81;
  const double omega_max = std::sqrt(g * 2 * std::numbers::pi / (8 * h)), omega_min = 0.133 * omega_max;
  const std::vector<double> headings{0.0, std::numbers::pi / 4, std::numbers::pi / 2, 3 * std::numbers::pi / 4,
                                     std::numbers::pi};
  SolverOptions fast;
  fast.linear_solver.method = SolveMethod::reuse;
  const Solver dense(two_unequal_boxes(h), Environment{}, SolverOptions{}), reuse(two_unequal_boxes(h), Environment{}, fast);
  const int n = reuse.n_panels() + reuse.n_lid_panels();
  EXPECT_GT(n, 1800);
  EXPECT_LT(n, 2300);
  bool reused = false;
  for (int i = 90; i < 100; ++i) {
    const double w = omega_min + (omega_max - omega_min) * i / 99.0;
    SolveTimings t;
    const FrequencyResult r = reuse.solve(w, headings, nullptr, &t);
    EXPECT_LE(t.residual, 3e-7) << i;
    EXPECT_EQ(t.fallbacks, 0) << i;
    reused = reused || t.reused;
    if (i % 3 != 0) continue;  // dense at 90, 93, 96, 99
    SolveTimings td;
    const FrequencyResult d = dense.solve(w, headings, nullptr, &td);
    const double err = worst_error(r, d);
    std::printf("reuse at the top, omega %.3f (N = %d): %d iterations, %d LUs, residual %.2e, error vs dense %.2e\n", w,
                n, t.iterations, t.factorisations, t.residual, err);
    EXPECT_GT(td.factorisations, 0);
    EXPECT_LE(err, 1e-6) << i;
    EXPECT_LE(err, 1e-7) << i << ": the stopping rule's tenfold margin";
  }
  EXPECT_TRUE(reused) << "an earlier frequency's factorisation preconditioned at least one";
}

// The fallbacks: a tolerance the iterations cannot reach in one step makes mixed fall back
// to the double LU (the dense result to round-off), and reuse first refactor at ω, then
// fall back too; both say so.
TEST(BemFastSolve, FallbacksToTheDoubleLuAreTakenAndReported) {
  const Solver mixed(two_unequal_boxes(), Environment{}, with(SolveMethod::mixed, 1e-15, 1));
  SolveTimings t;
  FrequencyResult r = mixed.solve(kOmegas[0], kHeadings, nullptr, &t);
  EXPECT_EQ(t.fallbacks, 1);
  EXPECT_EQ(t.factorisations, 2) << "single, then double";
  // The same double LU of the same matrix as the dense solve: equal to round-off.
  EXPECT_LE(worst_error(r, reference().results[0]), 1e-13);

  const Solver reuse(two_unequal_boxes(), Environment{}, with(SolveMethod::reuse, 1e-15, 1));
  reuse.solve(kOmegas[0], kHeadings, nullptr, &t);  // factors at ω₀ (then falls back)
  r = reuse.solve(kOmegas[1], kHeadings, nullptr, &t);
  EXPECT_EQ(t.fallbacks, 1);
  EXPECT_EQ(t.factorisations, 2) << "a fresh single LU at ω, then the double LU";
  EXPECT_LE(worst_error(r, reference().results[1]), 1e-13);
}

// reuse's recycled space (fast_solve.hpp), on a smooth family of second-kind systems
// A(ω) = I + K₀ + ω K₁ + ω² K₂ (N = 240, complex Gaussian K scaled so that ‖K(ω)‖ ≲ 0.9:
// κ(A) ≲ 20, as the BEM's) with right-hand sides b(ω) = B₀ + ω B₁ + e^{3iω} B₂ (m = 6), solved
// directly by fast_prepare / fast_solve as the solver does, one state through the sweep.
struct SmoothFamily {
  static constexpr int n = 240, m = 6;
  CMatrix<double> k0, k1, k2, b0, b1, b2;
  SmoothFamily() {
    std::mt19937 gen(16);
    std::normal_distribution<double> normal;
    const auto gaussian = [&](int rows, int cols, double scale) {
      CMatrix<double> x(rows, cols);
      for (Eigen::Index j = 0; j < cols; ++j)
        for (Eigen::Index i = 0; i < rows; ++i) x(i, j) = scale * std::complex<double>(normal(gen), normal(gen));
      return x;
    };
    const double s = 1.0 / std::sqrt(2.0 * n);  // entries of unit variance / 2n: ‖K‖ ≈ 2 × scale
    k0 = gaussian(n, n, 0.2 * s);
    k1 = gaussian(n, n, 0.1 * s);
    k2 = gaussian(n, n, 0.03 * s);
    b0 = gaussian(n, m, 1.0);
    b1 = gaussian(n, m, 0.5);
    b2 = gaussian(n, m, 0.3);
  }
  CMatrix<double> a(double w) const {
    return CMatrix<double>::Identity(n, n) + k0 + w * k1 + (w * w) * k2;
  }
  CMatrix<double> b(double w) const { return b0 + w * b1 + std::exp(std::complex<double>(0.0, 3.0 * w)) * b2; }
};

LinearSolverOptions reuse_options() {
  LinearSolverOptions o;
  o.method = SolveMethod::reuse;
  o.refactor_iterations = 1000;  // one factorisation for the whole family (what is tested is the recycling)
  return o;
}

double relative_error(const CMatrix<double>& x, const CMatrix<double>& ref) {
  double e = 0;
  for (Eigen::Index j = 0; j < x.cols(); ++j) e = std::max(e, (x.col(j) - ref.col(j)).norm() / ref.col(j).norm());
  return e;
}
double explicit_residual(const CMatrix<double>& a, const CMatrix<double>& x, const CMatrix<double>& b) {
  double e = 0;
  for (Eigen::Index j = 0; j < x.cols(); ++j)
    if (b.col(j).norm() > 0) e = std::max(e, (b.col(j) - a * x.col(j)).norm() / b.col(j).norm());
  return e;
}

// Each frequency within the tolerance of the double LU solve; the residual the solve reports
// (from the products A U, A Z it computed) equal to a fresh ‖b − A x‖ to round-off; the state
// keeps the last kRecycledSolutions solutions; and at the last frequency the recycled space
// saves iterations against the same preconditioner without it.
TEST(BemFastSolve, RecycledSpaceOfThePreviousSolutionsMatchesTheDoubleSolve) {
  const SmoothFamily f;
  const LinearSolverOptions o = reuse_options();
  FastBlockState s;
  for (int i = 0; i < 9; ++i) {
    const double w = 1.0 + 0.05 * i;
    CMatrix<double> a = f.a(w), x = f.b(w);
    const CMatrix<double> rhs = x, dense = a.partialPivLu().solve(rhs);
    FastSolveReport r;
    fast_prepare(o, w, a, s, r);
    FastBlockState without = s;  // the same factors, no recycled space
    without.previous.clear();
    without.previous_omega.clear();
    fast_solve(o, w, a, s, x, r);
    const double err = relative_error(x, dense), res = explicit_residual(a, x, rhs);
    std::printf("recycled, omega %.2f: %d iterations, residual %.2e (fresh product %.2e), error vs LU %.2e\n", w,
                r.iterations, r.residual, res, err);
    EXPECT_LE(err, 1e-6);
    EXPECT_LE(res, 3e-7) << "the stopping rule: 0.3 tolerance";
    // Round-off of the products' sums against one product: u₆₄ × ‖A‖‖x‖/‖b‖ × a few hundred.
    EXPECT_NEAR(r.residual, res, 1e-12);
    EXPECT_EQ(r.fallbacks, 0);
    EXPECT_EQ(r.factorisations, i == 0 ? 1 : 0);
    EXPECT_EQ(s.previous.size(), std::min<std::size_t>(std::size_t(i) + 1, kRecycledSolutions));
    if (i == 8) {
      CMatrix<double> a2 = f.a(w), x2 = rhs;
      FastSolveReport r2;
      fast_solve(o, w, a2, without, x2, r2);
      std::printf("  without the recycled space: %d iterations, error vs LU %.2e\n", r2.iterations,
                  relative_error(x2, dense));
      EXPECT_LT(r.iterations, r2.iterations);
      EXPECT_LE(relative_error(x2, dense), 1e-6);
    }
  }
}

// The recycled space's degenerate cases are handled, not failures: solutions that depend on
// each other (A and b independent of ω: every previous solution the same) are reduced to
// independent ones, the same ω solved again keeps one solution, a zero right-hand side
// column (the block breaks down: the column-wise GMRES) gives a zero column and leaves the
// other columns recycled, and a change of shape starts the history again.
TEST(BemFastSolve, RecycledSpaceFallsBackOnDependentOrZeroColumns) {
  const SmoothFamily f;
  const LinearSolverOptions o = reuse_options();
  FastBlockState s;
  const CMatrix<double> a0 = f.a(1.0), b0 = f.b(1.0), dense = a0.partialPivLu().solve(b0);
  for (int i = 0; i < 4; ++i) {
    const double w = 1.0 + 0.05 * i;  // distinct ω, the same system
    CMatrix<double> a = a0, x = b0;
    FastSolveReport r;
    fast_prepare(o, w, a, s, r);
    fast_solve(o, w, a, s, x, r);
    EXPECT_LE(relative_error(x, dense), 1e-6) << i;
    EXPECT_EQ(r.fallbacks, 0) << i;
    EXPECT_LE(explicit_residual(a0, x, b0), 3e-7) << i;
  }
  EXPECT_EQ(s.previous.size(), 4u);
  {  // the same ω again
    CMatrix<double> a = a0, x = b0;
    FastSolveReport r;
    fast_prepare(o, 1.15, a, s, r);
    fast_solve(o, 1.15, a, s, x, r);
    EXPECT_EQ(s.previous.size(), 4u);
    EXPECT_LE(relative_error(x, dense), 1e-6);
  }
  {  // a zero column
    const double w = 1.3;
    CMatrix<double> a = f.a(w), x = f.b(w);
    x.col(2).setZero();
    const CMatrix<double> rhs = x, ref = a.partialPivLu().solve(rhs);
    FastSolveReport r;
    fast_prepare(o, w, a, s, r);
    fast_solve(o, w, a, s, x, r);
    EXPECT_EQ(x.col(2).norm(), 0.0);
    EXPECT_EQ(r.fallbacks, 0);
    for (Eigen::Index j : {0, 1, 3, 4, 5}) EXPECT_LE((x.col(j) - ref.col(j)).norm() / ref.col(j).norm(), 1e-6) << j;
    // The next frequency recycles the nonzero columns of that solution.
    CMatrix<double> a2 = f.a(w + 0.05), x2 = f.b(w + 0.05);
    const CMatrix<double> ref2 = a2.partialPivLu().solve(x2);
    FastSolveReport r2;
    fast_prepare(o, w + 0.05, a2, s, r2);
    fast_solve(o, w + 0.05, a2, s, x2, r2);
    EXPECT_LE(relative_error(x2, ref2), 1e-6);
    EXPECT_EQ(r2.fallbacks, 0);
  }
  {  // fewer right-hand sides: the history starts again
    const double w = 1.4;
    CMatrix<double> a = f.a(w), x = f.b(w).leftCols(4);
    const CMatrix<double> ref = a.partialPivLu().solve(x);
    FastSolveReport r;
    fast_prepare(o, w, a, s, r);
    fast_solve(o, w, a, s, x, r);
    EXPECT_LE(relative_error(x, ref), 1e-6);
    EXPECT_EQ(s.previous.size(), 1u);
  }
}

TEST(BemFastSolve, BadOptionsAreRefused) {
  EXPECT_THROW(Solver(two_unequal_boxes(0.5), Environment{}, with(SolveMethod::mixed, 0.0)), std::invalid_argument);
  EXPECT_THROW(Solver(two_unequal_boxes(0.5), Environment{}, with(SolveMethod::reuse, 1e-6, 0)),
               std::invalid_argument);
  SolverOptions single = with(SolveMethod::mixed);
  single.precision = Precision::single_precision;
  EXPECT_THROW(Solver(two_unequal_boxes(0.5), Environment{}, single), std::invalid_argument);
}

}  // namespace
}  // namespace abreast::bem
