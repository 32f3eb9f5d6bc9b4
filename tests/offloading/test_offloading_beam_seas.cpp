// The reference job in beam seas (issue 14, "Done when" 4: the arms' hinge loads differ from
// arm to arm with the ships' relative yaw; docs/offloading.md "Beam seas"). The coarse case
// examples/offloading/offloading.yaml run from the library with --set overrides: heading 90°,
// a short-crested sea (cos-2s spreading, s = 10, 11 directions: at 90° the coarse database's
// headings 0–180° allow s ≥ 8.2; a long-crested beam sea barely yaws the fore-aft symmetric
// hulls), seed 1, 600 s after the equilibrium (about 22 s of CPU with the example's 400 s radiation memory).
// Kinematics (exact for rigid ships): the arms stand at x_k = −7.5, −2.5, 2.5, 7.5 m on both
// ships (arm1 aft … arm4 forward). In the FLNG's axes the manifold of arm k moves relative to
// its riser foot by d_k = d_0 + x_k (R₁ᵀR₂ − I) x̂ — affine in x_k — i.e. to first order by
// x_k ψ in y (across the gap: the arm's reach) and −x_k θ in z, with ψ, θ the relative yaw and
// pitch (relative_motion, carrier minus FLNG). The arm between its riser foot and the manifold
// is a rigid mechanism (3 hinges and a swivel take its 18 DOFs), so each joint's load is a
// function of that pose plus the inertia of the arm's accelerations. Arm-to-arm difference
// (model, linear in the small motions; x_4 − x_1 = 15 m):
//   L_4 − L_1 = 15 [ (∂L/∂y) ψ − (∂L/∂z) θ + c₁ ψ̈ + c₂ θ̈ + c₃ ψ̈₁ + c₄ θ̈₁ ] + const,
// the statics of the pose (∂L/∂y, ∂L/∂z: mbd::arm_statics by central differences of the
// manifold point, ±1 mm) plus inertia: c₁, c₂ from the relative accelerations at x_k, c₃, c₄
// from the FLNG's yaw and pitch accelerations ψ̈₁, θ̈₁ (x_k ψ̈₁ ŷ − x_k θ̈₁ ẑ at the base).
// Its coefficients are fitted by least squares over the record after the 30 s ramp
// (accelerations by central second differences of the 0.5 s record). Asserted:
// - the fitted yaw coefficient of the horizontal force across the gap (F_y: swivel, outboard,
//   inboard and slew joints, whose ∂F_y/∂y are all ∓2005 N/m, the swivel's, since the arm's
//   weight does not change with the pose) and of the slew hinge's overturning moment M_x
//   (−12.0 kN·m/m) equals the statics' within 3 %. Measured over fifteen 600 s windows
//   (headings 75°, 90°, 105° with s = 13, 10, 13, seed 1; 90° seed 2; 90° long-crested; three
//   windows each of 1800 s runs): 0.976–1.009 for every one of these loads (this run:
//   0.994–0.997). The spread is the fit's sampling scatter over ~600 s of a relative yaw whose
//   energy is near 0.2 rad/s (about ±1.5 %) about a bias of about −1 % (not the pose: the
//   statics at the settled pose instead of the t = 0 one move ∂F_y/∂y by +0.5 %, the wrong
//   way); 3 % holds the worst window (−2.4 %) with a quarter to spare.
// - the model explains the difference: R² ≥ 0.99 (measured 0.9935–0.999 in the short-crested
//   windows, 0.987 for the outboard hinge in a long-crested one; with the statics of
//   the relative yaw and pitch alone, no inertia and nothing fitted, 0.87 for swivel F_y);
// - the relative yaw alone is what shows: the correlation of swivel F_y (arm4 − arm1) with ψ
//   is below −0.75 (measured −0.83 … −0.94 over the windows; the relative pitch, the other
//   x-dependent motion, and the inertia explain the rest);
// - the differences grow with the distance from the arms' midpoint: std(L_4 − L_1) /
//   std(L_3 − L_2) = 3 (x offsets ±7.5 / ±2.5 m) within 1e-3 — exact for loads linear in the
//   pose (the kinematics are affine in x_k), off by the loads' second order in the manifold's
//   shift, δ/ℓ ≈ 0.01 m / 15 m ≈ 1e-3 at most (measured ≤ 1e-5).
// Reported, not asserted: the pitch coefficients (swivel F_y 0.74–1.26 of the statics'; the
// relative pitch's effect is smaller and mixed with the ships' pitch accelerations) and c₃
// (the base's uniform acceleration: −∂F_y/∂g_y from arm_statics, 2350 N per m/s² for swivel
// F_y; fitted 2200–2490 short-crested, 2860–3120 long-crested). A long-crested beam sea (no
// spreading) gives the same yaw coefficients (0.976–0.987) on differences some 600 times
// smaller: relative yaw 2e-6 rad, std(arm4 − arm1) of swivel F_y 0.07 N.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "io/scenario_yaml.hpp"
#include "mbd/loading_arm.hpp"
#include "study/simulation_study.hpp"

namespace {

using abreast::mbd::Vec3;

// Hand statics of `arm` with its riser foot and manifold point held at their t = 0 places
// (global), the manifold moved by `shift` (m), under gravity g.
abreast::mbd::ArmStatics statics_shifted(const abreast::mbd::LoadingArm& arm, const Vec3& shift, const Vec3& g) {
  abreast::mbd::LoadingArmSpec s = arm.spec;
  s.base_body = abreast::mbd::kGround;
  s.base_point = arm.initial.base;
  s.manifold_body = abreast::mbd::kGround;
  s.manifold_point = arm.initial.tip + shift;
  abreast::mbd::Model m;
  m.gravity = g;
  const abreast::mbd::LoadingArm a = abreast::mbd::add_loading_arm(m, s);
  return abreast::mbd::arm_statics(a, g);
}

// One load of one joint: force (moment = false) or moment component `c` (global).
struct Load {
  const char* joint;
  bool moment;
  int c;
  const char* name;
};

// Statics' derivative of a load with the manifold's place along global axis `dir`, per m.
double statics_derivative(const abreast::mbd::LoadingArm& arm, const Load& l, int jindex, int dir, const Vec3& g) {
  const double h = 1e-3;  // 1 mm: the loads are smooth in the pose (central difference, O(h²))
  const auto p = statics_shifted(arm, Vec3::Unit(dir) * h, g), q = statics_shifted(arm, -Vec3::Unit(dir) * h, g);
  const auto& jp = p.joints[static_cast<std::size_t>(jindex)];
  const auto& jq = q.joints[static_cast<std::size_t>(jindex)];
  return ((l.moment ? jp.moment : jp.force)(l.c) - (l.moment ? jq.moment : jq.force)(l.c)) / (2 * h);
}

double stddev(const Eigen::VectorXd& v) { return std::sqrt((v.array() - v.mean()).square().mean()); }

TEST(OffloadingBeamSeas, ArmToArmHingeLoadsFollowTheRelativeYawAsTheArmStaticsPredict) {
  const std::string file = std::string(ABREAST_SOURCE_DIR) + "/examples/offloading/offloading.yaml";
  const abreast::io::Scenario sc = abreast::io::read_scenario(
      file, {{"waves.heading_deg", "90"},
             {"waves.spreading", "{type: cos2s, s: 10, directions: 11}"},
             {"waves.seed", "1"},
             {"simulation.duration", "600.0"}});
  ASSERT_TRUE(sc.arms);
  ASSERT_EQ(sc.arms->arms.size(), 4u);
  // The arms' x offsets: −7.5, −2.5, 2.5, 7.5 m about their midpoint (on both ships).
  const double x1 = sc.arms->arms[0].initial.tip.x(), x4 = sc.arms->arms[3].initial.tip.x();
  const double x2 = sc.arms->arms[1].initial.tip.x(), x3 = sc.arms->arms[2].initial.tip.x();
  ASSERT_NEAR(x4 - x1, 15.0, 1e-9);
  ASSERT_NEAR(x3 - x2, 5.0, 1e-9);

  const abreast::study::SimulationResult res = abreast::study::run_simulation(sc);
  const abreast::io::SimulationRecord& r = res.record;
  const std::size_t nt = r.time.size(), nb = r.bodies.size(), nj = r.joints.size();
  ASSERT_GT(nt, 1000u);
  ASSERT_EQ(r.relative_motion.size(), 6 * nt);
  ASSERT_EQ(r.relative_body1, "flng");
  ASSERT_EQ(r.relative_body2, "lngc");
  ASSERT_EQ(r.motion.size(), 6 * nb * nt);
  const int flng = sc.model.body_index("flng");
  ASSERT_GE(flng, 0);
  const auto joint_index = [&](const std::string& name) {
    for (std::size_t j = 0; j < nj; ++j)
      if (r.joints[j] == name) return j;
    ADD_FAILURE() << "no joint " << name;
    return std::size_t{0};
  };

  // Samples after the ramp, inside the record (central differences).
  const double dt = r.time[1] - r.time[0], ramp = 30.0;
  std::vector<std::size_t> idx;
  for (std::size_t i = 1; i + 1 < nt; ++i)
    if (r.time[i] >= ramp) idx.push_back(i);
  const Eigen::Index n = static_cast<Eigen::Index>(idx.size());
  const auto rel = [&](std::size_t i, int dof) { return r.relative_motion[6 * i + static_cast<std::size_t>(dof)]; };
  const auto own = [&](std::size_t i, int dof) {
    return r.motion[6 * (i * nb + static_cast<std::size_t>(flng)) + static_cast<std::size_t>(dof)];
  };
  const auto second_difference = [&](const auto& f, std::size_t i, int dof) {
    return (f(i + 1, dof) - 2 * f(i, dof) + f(i - 1, dof)) / (dt * dt);
  };
  enum { kPitch = 4, kYaw = 5 };
  Eigen::MatrixXd X(n, 6);
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::size_t i = idx[static_cast<std::size_t>(k)];
    X(k, 0) = rel(i, kYaw);
    X(k, 1) = rel(i, kPitch);
    X(k, 2) = second_difference(rel, i, kYaw);
    X(k, 3) = second_difference(rel, i, kPitch);
    X(k, 4) = second_difference(own, i, kYaw);
    X(k, 5) = second_difference(own, i, kPitch);
  }
  X.rowwise() -= X.colwise().mean();
  const Eigen::VectorXd yaw = X.col(0);
  std::printf("relative yaw std %.3g rad, relative pitch %.3g rad (%td samples after the ramp)\n", stddev(yaw),
              stddev(Eigen::VectorXd(X.col(1))), n);

  const Vec3 g = sc.model.gravity;
  const Load loads[] = {{"swivel", false, 1, "swivel F_y"},
                        {"outboard", false, 1, "outboard F_y"},
                        {"inboard", false, 1, "inboard F_y"},
                        {"slew", false, 1, "slew F_y"},
                        {"slew", true, 0, "slew M_x"}};
  const int jindex_of[] = {3, 2, 1, 0, 0};  // arm_statics' joints: slew, inboard, outboard, swivel
  int li = 0;
  for (const Load& l : loads) {
    const int jindex = jindex_of[li++];
    const auto series = [&](int arm) {
      const std::size_t j = joint_index("arm" + std::to_string(arm) + "_" + l.joint);
      const std::vector<double>& v = l.moment ? r.joint_torque : r.joint_force;
      Eigen::VectorXd s(n);
      for (Eigen::Index k = 0; k < n; ++k) s(k) = v[3 * (idx[static_cast<std::size_t>(k)] * nj + j) + static_cast<std::size_t>(l.c)];
      return s;
    };
    const Eigen::VectorXd L1 = series(1), L2 = series(2), L3 = series(3), L4 = series(4);
    Eigen::VectorXd d = L4 - L1;
    d.array() -= d.mean();
    const Eigen::VectorXd b = X.colPivHouseholderQr().solve(d);
    const double r2 = 1.0 - (d - X * b).squaredNorm() / d.squaredNorm();
    const double dLdy = statics_derivative(sc.arms->arms[0], l, jindex, 1, g);
    const double dLdz = statics_derivative(sc.arms->arms[0], l, jindex, 2, g);
    const double yaw_slope = b(0) / (x4 - x1), pitch_slope = -b(1) / (x4 - x1);
    const double corr = d.dot(yaw) / (d.norm() * yaw.norm());
    const double ratio = stddev(L4 - L1) / stddev(L3 - L2);
    std::printf(
        "%-13s std per arm %.4g, std(arm4 - arm1) %.4g, std ratio (4-1)/(3-2) %.7f; corr with relative yaw %.3f; "
        "fit R^2 %.5f\n  per m of reach: fitted %.5g, statics %.5g (ratio %.4f); per m of height: fitted %.4g, "
        "statics %.4g; inertia per m: c1 %.4g c2 %.4g c3 %.4g c4 %.4g\n",
        l.name, stddev(L1), stddev(L4 - L1), ratio, corr, r2, yaw_slope, dLdy, yaw_slope / dLdy, pitch_slope, dLdz,
        b(2) / (x4 - x1), b(3) / (x4 - x1), b(4) / (x4 - x1), b(5) / (x4 - x1));
    EXPECT_NEAR(yaw_slope / dLdy, 1.0, 0.03) << l.name;
    EXPECT_GE(r2, 0.99) << l.name;
    EXPECT_NEAR(ratio, 3.0, 1e-3) << l.name;
    if (std::string(l.joint) == "swivel") {
      EXPECT_LT(corr, -0.75) << l.name;
    }
  }
}

}  // namespace
