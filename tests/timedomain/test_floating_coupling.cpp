// Hydrodynamic coupling of the two barges (issue 11, "Done when" 6): barge1 of
// td_two_barges.nc (0.12 m gap) is pushed by a harmonic force and moment
// F(t) = r(t) Re(F̂ e^{−iωt}) at its COG (all six components, F̂ fixed below; ramp r 5 s), no
// waves; barge2 is pushed by nothing but the water (its only other loads are its own
// external spring and damper, as in tests/timedomain/data). The steady-state complex
// amplitude of every DOF of both barges (least squares over the last 12 s of 40 s, h = 5 ms,
// as test_floating.cpp) against the 12 × 12 frequency-domain solution X = Z(ω)⁻¹ [F̂; 0],
// Z = C + C_ext − ω²(M + A) − iω(B + B_ext) (hydro::solve_motion), with the radiation
// coefficients the time domain represents, A∞ − (1/ω)∫K sin ωt dt and ∫K cos ωt dt
// (test_floating.cpp explains why not the database's own A(ω), B(ω) for this pair; the
// difference is printed): within 1 % in amplitude and 0.02 rad in phase, DOFs below 1 % of
// the largest of their kind on that barge judged in absolute terms (|X − X_FD| ≤ 1 % of it).
// At ω = 3, 5.8 (the roll/pitch resonances) and 7 rad/s (the gap's modes), direct
// convolution (the state-space fit of the pair costs seconds per run; its RAO is tested
// against the same reference in test_floating.cpp). The force is 5 N-class (motions of
// 0.1-1 mm, mrad: linear, file header of test_floating.cpp).
// Measured (|X_TD|/|X_FD| − 1, phase): barge2 ≤ 0.015 % / 9e-5 rad (3 rad/s), 0.066 % /
// 1.8e-3 rad (5.8), 0.086 % / 4.9e-4 rad (7); barge1 ≤ 0.051 % / 1.2e-3 rad. barge2 moves
// 0.38-1.96 × as much as barge1 in some DOF. Against the database's A(ω), B(ω) (printed):
// barge2 within 2.0 % (3 rad/s), 0.61 % (5.8, 7).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hydro/motion.hpp"
#include "timedomain/floating.hpp"
#include "timedomain/floating_support.hpp"
#include "timedomain/kernels.hpp"

namespace {

using abreast::test::database_dir;
using cd = std::complex<double>;
using Vec6c = Eigen::Matrix<cd, 6, 1>;

constexpr double kDt = 0.005, kDuration = 40.0, kFitFrom = 28.0;  // s: as test_floating.cpp
constexpr double kRamp = 5.0;                                       // s
constexpr double kAmplitudeTol = 0.01, kPhaseTol = 0.02, kSmall = 0.01;

// r(t) Re(F̂ e^{−iωt}) on one body (force at the COG and moment, global axes).
class HarmonicLoad final : public abreast::mbd::Force {
 public:
  HarmonicLoad(int body, const Vec6c& F, double omega, double ramp)
      : Force("harmonic_push", {body}), F_(F), omega_(omega), ramp_(ramp) {}
  std::unique_ptr<abreast::mbd::Force> clone() const override { return std::make_unique<HarmonicLoad>(*this); }
  std::string type() const override { return "harmonic_push"; }
  void add_forces(const abreast::mbd::ForceState& s, abreast::mbd::GeneralizedForce& f) override {
    const abreast::mbd::Vec6 w = abreast::timedomain::ramp_factor(s.time(), ramp_) *
                                 (F_ * std::exp(cd(0, -omega_ * s.time()))).real();
    f.add(bodies()[0], w);
  }

 private:
  Vec6c F_;
  double omega_, ramp_;
};

const Vec6c kForce = (Vec6c() << cd(1.0, 0.0), cd(2.0, 0.5), cd(5.0, -1.0), cd(0.2, 0.1), cd(0.5, 0.0), cd(0.3, -0.2))
                         .finished();  // N, N·m

void coupling(double omega) {
  const abreast::io::Dataset d = abreast::io::read_netcdf(database_dir() / "td_two_barges.nc");
  auto sc = abreast::io::parse_scenario(
      abreast::test::floating_scenario("td_two_barges.nc", {"barge1", "barge2"}, "convolution", kDt, kDuration, ""),
      "coupling.yaml");
  ASSERT_EQ(sc.model.bodies.size(), 2u);
  sc.model.elements.push_back(std::make_shared<HarmonicLoad>(0, kForce, omega, kRamp));
  const abreast::test::Record r = abreast::test::run(sc, kFitFrom);

  // The frequency-domain solution with the kernels' coefficients and with the database's.
  const auto& rep = sc.floating->report;
  const Eigen::MatrixXd Bk = abreast::timedomain::cosine_transform(rep.kernels, {omega}).front();
  const Eigen::MatrixXd Ak =
      rep.added_mass_infinite - abreast::timedomain::sine_transform(rep.kernels, {omega}).front() / omega;
  abreast::hydro::MotionModel m = abreast::hydro::make_motion_model(d.inertia_matrix, d.hydrostatic_stiffness);
  for (int k = 0; k < 12; ++k) {
    m.external_stiffness(k, k) = abreast::test::kExternalStiffness[k % 6];
    m.external_damping(k, k) = abreast::test::kExternalDamping[k % 6];
  }
  Eigen::MatrixXcd F = Eigen::MatrixXcd::Zero(1, 12);
  F.block<1, 6>(0, 0) = kForce.transpose();
  const Eigen::MatrixXcd X = abreast::hydro::solve_motion(m, omega, Ak, Bk, F).rao;
  const Eigen::MatrixXcd Xdb = abreast::hydro::solve_motion(m, omega, abreast::test::interpolate(d, d.added_mass, omega),
                                                            abreast::test::interpolate(d, d.radiation_damping, omega), F)
                                   .rao;
  double worst_a[2] = {0, 0}, worst_p[2] = {0, 0}, worst_db = 0;
  for (int b = 0; b < 2; ++b) {
    double largest[2] = {0, 0};
    for (int k = 0; k < 6; ++k) largest[k / 3] = std::max(largest[k / 3], std::abs(X(0, 6 * b + k)));
    for (int k = 0; k < 6; ++k) {
      const int i = 6 * b + k;
      const cd fd = X(0, i), td = abreast::test::harmonic(r, i, omega);
      const std::string where = fmt::format("ω = {} {}", omega, d.dof_names[static_cast<std::size_t>(i)]);
      if (std::abs(fd) < kSmall * largest[k / 3]) {
        EXPECT_LE(std::abs(td - fd), kAmplitudeTol * largest[k / 3]) << where << ": TD " << td << " FD " << fd;
        continue;
      }
      const double da = std::abs(td) / std::abs(fd) - 1, dp = std::arg(td / fd);
      EXPECT_LE(std::abs(da), kAmplitudeTol) << where << ": |TD| " << std::abs(td) << " |FD| " << std::abs(fd);
      EXPECT_LE(std::abs(dp), kPhaseTol) << where << ": phase difference " << dp;
      worst_a[b] = std::max(worst_a[b], std::abs(da));
      worst_p[b] = std::max(worst_p[b], std::abs(dp));
      if (b == 1) worst_db = std::max(worst_db, std::abs(std::abs(td) / std::abs(Xdb(0, i)) - 1));
    }
  }
  // barge2 moves: its largest translation and rotation (the coupling is not negligible).
  double moved = 0;
  for (int k = 6; k < 12; ++k) moved = std::max(moved, std::abs(X(0, k)) / std::abs(X(0, k % 6)));
  std::printf("ω = %g: barge2 / barge1 largest ratio %.3g; vs the kernels' 12×12 solution: barge1 worst %.3g %% / %.3g rad, "
              "barge2 worst %.3g %% / %.3g rad; barge2 vs the database's A(ω), B(ω): worst %.3g %%\n",
              omega, moved, 100 * worst_a[0], worst_p[0], 100 * worst_a[1], worst_p[1], 100 * worst_db);
  EXPECT_GT(moved, 0.01) << "barge2 moves through the water";
}

TEST(FloatingCoupling, PushedBargeMovesTheOtherAsTheFrequencyDomainSaysAt3) { coupling(3.0); }
TEST(FloatingCoupling, PushedBargeMovesTheOtherAsTheFrequencyDomainSaysAt5_8) { coupling(5.8); }
TEST(FloatingCoupling, PushedBargeMovesTheOtherAsTheFrequencyDomainSaysAt7) { coupling(7.0); }

}  // namespace
