// The block-tridiagonal Cholesky of a mooring line's step matrix (mooring/block_tridiagonal.hpp)
// against Eigen's dense Cholesky of the same matrix.
// Matrix: 21 nodes of 6 coordinates (the reference job's chains: 20 elements), the sum of random
// symmetric positive definite 12 × 12 element blocks X Xᵀ + 12 I over consecutive node pairs,
// as the line's assembly adds them (add_lower_block).
// Tolerances: Cholesky is backward stable, so the solution's relative error is at most about
// κ₂(A) · c n u (Higham 2002, Accuracy and Stability of Numerical Algorithms, 2nd ed., Thm 10.4 and
// §7.1: backward error γ_{3n+1} |Lᵀ||L|); κ₂ is computed here and the tolerance is 4 n u κ₂
// (n = 126, u = 2⁻⁵³); both factorisations sit within it. Measured (2026-12-25): solve 2.4e-16,
// the last block of A⁻¹ 1.2e-16, against tolerances of 2.0–2.1e-13 (κ₂ ≈ 3.6–3.8).
// solve_last (the fairlead impulse: a right-hand side zero before the last block) is asserted
// bit for bit against solve() of the zero-padded right-hand side: its skipped forward steps
// produce exact zeros there, so both run the same arithmetic on the last block and backwards.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Dense>

#include "mooring/block_tridiagonal.hpp"

namespace abreast::mooring {
namespace {

constexpr int kNodes = 21, kN = 6 * kNodes;

struct Pair {
  BlockTridiagonalSpd banded;
  Eigen::MatrixXd dense;
};

Pair random_spd(unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Pair p;
  p.banded.resize(kN);
  p.dense.setZero(kN, kN);
  for (int e = 0; e + 1 < kNodes; ++e) {
    Eigen::Matrix<double, 12, 12> X;
    for (int i = 0; i < 144; ++i) X.data()[i] = u(gen);
    const Eigen::Matrix<double, 12, 12> K = X * X.transpose() + 12.0 * Eigen::Matrix<double, 12, 12>::Identity();
    p.banded.add_lower_block(6 * e, K);
    p.dense.block<12, 12>(6 * e, 6 * e) += K;
  }
  return p;
}

double tolerance(const Eigen::MatrixXd& A) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A, Eigen::EigenvaluesOnly);
  const double kappa = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
  return 4.0 * kN * std::numeric_limits<double>::epsilon() / 2.0 * kappa;
}

TEST(BlockTridiagonal, SolveMatchesTheDenseCholeskyWithinItsErrorBound) {
  for (unsigned seed : {1u, 2u, 3u}) {
    Pair p = random_spd(seed);
    const double tol = tolerance(p.dense);
    Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(kN, -1.0, 2.0).array().sin();
    const Eigen::VectorXd x_dense = p.dense.llt().solve(b);
    ASSERT_TRUE(p.banded.factorize());
    Eigen::VectorXd x = b;
    p.banded.solve(x.data());
    EXPECT_LE((x - x_dense).norm() / x_dense.norm(), tol) << "seed " << seed;
    // Two right-hand sides at once: each column as alone.
    Eigen::MatrixXd B(kN, 2);
    B.col(0) = b;
    B.col(1) = b.reverse();
    p.banded.solve(B.data(), 2);
    EXPECT_EQ(B.col(0), x);
    const Eigen::VectorXd x1 = p.dense.llt().solve(b.reverse());
    EXPECT_LE((B.col(1) - x1).norm() / x1.norm(), tol) << "seed " << seed;
  }
}

TEST(BlockTridiagonal, SolveLastIsSolveOfTheZeroPaddedRightHandSideBitForBit) {
  Pair p = random_spd(4);
  ASSERT_TRUE(p.banded.factorize());
  BlockTridiagonalSpd::Vec6 b_last;
  b_last << 1.0, -2.0, 0.5, 0.25, -0.125, 3.0;
  Eigen::VectorXd padded = Eigen::VectorXd::Zero(kN);
  padded.tail<6>() = b_last;
  p.banded.solve(padded.data());
  Eigen::VectorXd x(kN);
  p.banded.solve_last(b_last, x.data());
  EXPECT_EQ(x, padded);
}

TEST(BlockTridiagonal, LastBlockOfTheInverseMatchesTheDenseInverse) {
  Pair p = random_spd(5);
  const double tol = tolerance(p.dense);
  const Eigen::MatrixXd inv = p.dense.llt().solve(Eigen::MatrixXd::Identity(kN, kN));
  const Eigen::Matrix<double, 6, 6> ref = inv.bottomRightCorner<6, 6>();
  ASSERT_TRUE(p.banded.factorize());
  const BlockTridiagonalSpd::Block got = p.banded.inverse_last_block();
  EXPECT_LE((got - ref).norm() / ref.norm(), tol);
  EXPECT_EQ(got, got.transpose());  // symmetric by construction (X Xᵀ)
}

TEST(BlockTridiagonal, IndefiniteMatrixIsRefused) {
  Pair p = random_spd(6);
  // A negative diagonal entry in the middle node: not positive definite.
  p.banded.at(6 * 10 + 2, 6 * 10 + 2) = -1e3;
  EXPECT_FALSE(p.banded.factorize());
}

}  // namespace
}  // namespace abreast::mooring
