// The reference job's calm statics (issue 14, "Done when" 1 without the arms): the coarse
// case examples/offloading/offloading.yaml (FLNG on 8 chains, the LNG carrier held by 4
// pretensioned hawsers against 4 fenders) relaxed to rest in calm water by
// simulation.equilibrium (study/equilibrium.hpp), no wave step taken (duration 0). Asserted:
// - the relaxation converged (no warning) with a static residual below 1e-4 m/s²;
// - every line's fairlead tension at rest equals the elastic catenary's for its settled
//   anchor–fairlead geometry within 0.5 % (the tolerance; the ANCF line of 20
//   elements of 30 m against the closed form: docs/theory_mooring.md measures −0.04 % … 1.5 %
//   depending on the elements on the suspended part);
// - the carrier's sway and yaw balance: nothing else holds it in sway at rest (its
//   hydrostatic restoring has no sway or yaw terms, radiation and damping vanish at rest), so
//   the hawsers' pull equals the fenders' reactions, the remainder bounded by the rest state's
//   residual: |ΣF_y| ≤ 2 m a_res (m + A∞ ≤ 2 m for a ship in sway), |ΣM_z| ≤ 2 I_zz a_res / r_g;
// - the loading arms' swivel loads (their hand statics, checked in the second test) are part of
//   the carrier's balance: the arms push it 28 kN towards the FLNG.
// - the hawsers carry their set pretension (100 kN) at rest within the equilibrium's
//   pretension_tolerance (1e-3: the iteration's stop criterion; the rest lengths are moved and
//   the system re-settled, study/equilibrium.hpp); the summary counts the re-settles.
// The fenders' preload (40 kN) holds at the initial geometry only (test_offloading_unit,
// 1e-12): at rest they carry what the hawsers' and the arms' pull leaves them (about 47.5 kN).
// Second test (issue 14, "Done when" 1 with the arms): after the relaxation, 1 s of calm water
// (the wave section removed); every joint of the four loading arms (slew, inboard, outboard,
// swivel) carries the hand statics of the arm's weight (mbd::arm_statics, its own reference
// test in tests/arms) at the arm's settled pose — the ships heel and trim a little under the
// arms, hawsers and fenders, so the pose is the simulated one, not the initial one — within
// 1e-6 relative (the tolerance; the loads scaled as in tests/arms: by max(|F|, W) and
// max(|M|, W L)). What is left is the rest state's residual acceleration, a_res/g ≈ 2e-7.
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/scenario_yaml.hpp"
#include "mbd/loading_arm.hpp"
#include "mooring/catenary.hpp"
#include "mooring/line.hpp"
#include "study/simulation_study.hpp"

namespace {

using abreast::mbd::Vec3;

// examples/offloading/offloading.yaml with its duration replaced (and its wave section removed
// when `calm`).
abreast::io::Scenario offloading_case(const std::string& duration, bool calm) {
  const std::string file = std::string(ABREAST_SOURCE_DIR) + "/examples/offloading/offloading.yaml";
  std::ifstream in(file);
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  const std::string dur = "duration: 600.0";
  if (text.find(dur) == std::string::npos) throw std::runtime_error(file + ": no '" + dur + "'");
  text.replace(text.find(dur), dur.size(), duration);
  if (calm) {
    const std::size_t w0 = text.find("\nwaves:"), w1 = text.find("\noutput_points:");
    if (w0 == std::string::npos || w1 == std::string::npos) throw std::runtime_error(file + ": no waves section");
    text.erase(w0, w1 - w0);
  }
  return abreast::io::parse_scenario(text, file);
}

// Hand statics of every loading arm at the pose of record t: the arm's initial configuration
// (points, hinge axes, COGs) carried with its bodies from t = 0 to record t.
std::vector<abreast::mbd::ArmStatics> settled_arm_statics(const abreast::io::Scenario& sc,
                                                          const abreast::io::SimulationRecord& rec, std::size_t t) {
  const std::size_t nb = rec.bodies.size();
  const auto at = [&](int b) {
    const std::size_t i = static_cast<std::size_t>(b);
    const Vec3 c(rec.position[3 * (t * nb + i)], rec.position[3 * (t * nb + i) + 1], rec.position[3 * (t * nb + i) + 2]);
    const std::size_t q = 4 * (t * nb + i);
    const abreast::mbd::Quat Q(rec.orientation[q], rec.orientation[q + 1], rec.orientation[q + 2], rec.orientation[q + 3]);
    const auto& body = sc.model.bodies[i];
    const abreast::mbd::Mat3 dR = (Q * body.orientation.conjugate()).toRotationMatrix();
    return std::make_pair(c, std::make_pair(body.position, dR));
  };
  const auto move = [&](int b, const Vec3& x) {
    const auto p = at(b);
    return Vec3(p.first + p.second.second * (x - p.second.first));
  };
  std::vector<abreast::mbd::ArmStatics> out;
  for (const auto& arm0 : sc.arms->arms) {
    abreast::mbd::LoadingArm arm = arm0;
    auto& c = arm.initial;
    c.base = move(arm.riser, arm0.initial.base);
    c.inboard_hinge = move(arm.inboard, arm0.initial.inboard_hinge);
    c.elbow = move(arm.outboard, arm0.initial.elbow);
    c.tip = move(arm.outboard, arm0.initial.tip);
    c.frame.col(2) = at(arm.riser).second.second * arm0.initial.frame.col(2);
    c.frame.col(1) = at(arm.inboard).second.second * arm0.initial.frame.col(1);
    const int bodies[3] = {arm.riser, arm.inboard, arm.outboard};
    for (int k = 0; k < 3; ++k) arm.cog[static_cast<std::size_t>(k)] = move(bodies[k], arm0.cog[static_cast<std::size_t>(k)]);
    out.push_back(abreast::mbd::arm_statics(arm, sc.model.gravity));
  }
  return out;
}

TEST(OffloadingStatics, CalmSystemSettlesLinesMatchCatenaryHawsersBalanceFenders) {
  const abreast::io::Scenario sc = offloading_case("duration: 0.0", false);
  ASSERT_TRUE(sc.equilibrium.has_value());
  const abreast::study::SimulationResult res = abreast::study::run_simulation(sc);
  const auto& m = res.summary.simulation;
  for (const auto& w : res.summary.warnings) EXPECT_EQ(w.find("equilibrium"), std::string::npos) << w;
  EXPECT_TRUE(m.equilibrium);
  EXPECT_LT(m.equilibrium_acceleration, 1e-4);
  EXPECT_GE(m.equilibrium_pretension_iterations, 1);  // the arms' push moves the carrier: the first settle is off
  EXPECT_LE(m.equilibrium_pretension_error, sc.equilibrium->pretension_tolerance);
  std::printf("pretension: %d re-settles, error %.3g\n", m.equilibrium_pretension_iterations, m.equilibrium_pretension_error);
  std::printf("equilibrium: %ld steps, %.1f s, speed %.3g m/s, residual %.3g m/s^2\n", m.equilibrium_steps,
              m.equilibrium_time, m.equilibrium_speed, m.equilibrium_acceleration);
  const abreast::io::SimulationRecord& r = res.record;
  ASSERT_EQ(r.time.size(), 1u);

  // Lines against the elastic catenary of their settled geometry.
  ASSERT_EQ(r.lines.size(), 8u);
  const std::size_t nn = r.node_line.size();
  int line_index = 0;
  for (const auto& e : sc.model.elements) {
    const auto* line = dynamic_cast<const abreast::mooring::MooringLine*>(e.get());
    if (!line) continue;
    const int l = line_index++;
    std::size_t first = nn, last = 0;
    for (std::size_t k = 0; k < nn; ++k)
      if (r.node_line[k] == l) first = std::min(first, k), last = k;
    const Vec3 a(r.node_position[3 * first], r.node_position[3 * first + 1], r.node_position[3 * first + 2]);
    const Vec3 f(r.node_position[3 * last], r.node_position[3 * last + 1], r.node_position[3 * last + 2]);
    const double X = std::hypot(f.x() - a.x(), f.y() - a.y()), Z = f.z() - a.z();
    const auto cat = abreast::mooring::solve_catenary(abreast::mooring::equivalent_catenary(line->spec()), X, Z);
    const double T = r.fairlead_tension[static_cast<std::size_t>(l)];
    std::printf("line %s: T %.1f N, catenary %.1f N (%+.3f %%)\n", r.lines[static_cast<std::size_t>(l)].c_str(), T,
                cat.fairlead_tension, 100.0 * (T / cat.fairlead_tension - 1.0));
    EXPECT_NEAR(T, cat.fairlead_tension, 5e-3 * cat.fairlead_tension) << r.lines[static_cast<std::size_t>(l)];
  }

  // The carrier (body 1): hawsers (forces 0-3) pull, fenders (4-7) push.
  const int carrier = sc.model.body_index("lngc"), flng = sc.model.body_index("flng");
  ASSERT_GE(carrier, 0);
  ASSERT_GE(flng, 0);
  const auto pose = [&](int b, Vec3& c, abreast::mbd::Mat3& R) {
    const std::size_t i = static_cast<std::size_t>(b);
    c = Vec3(r.position[3 * i], r.position[3 * i + 1], r.position[3 * i + 2]);
    R = abreast::mbd::Quat(r.orientation[4 * i], r.orientation[4 * i + 1], r.orientation[4 * i + 2],
                           r.orientation[4 * i + 3])
            .toRotationMatrix();
  };
  Vec3 c1, c2;
  abreast::mbd::Mat3 R1, R2;
  pose(flng, c1, R1);
  pose(carrier, c2, R2);
  const auto& b1 = sc.model.bodies[static_cast<std::size_t>(flng)];
  const auto& b2 = sc.model.bodies[static_cast<std::size_t>(carrier)];
  // Points are global at t = 0 (bodies unrotated then): body axes p - c0.
  const auto now1 = [&](const Vec3& p) { return Vec3(c1 + R1 * (p - b1.position)); };
  const auto now2 = [&](const Vec3& p) { return Vec3(c2 + R2 * (p - b2.position)); };
  Vec3 F = Vec3::Zero(), M = Vec3::Zero();
  double reactions = 0.0;
  for (std::size_t i = 0; i < sc.model.forces.size(); ++i) {
    const auto& fe = sc.model.forces[i];
    const double mag = r.element_force[i];
    if (fe.type == abreast::mbd::ForceType::hawser) {
      const Vec3 x1 = now1(fe.point1), x2 = now2(fe.point2);
      const Vec3 f2 = -mag * (x2 - x1).normalized();
      F += f2;
      M += (x2 - c2).cross(f2);
      std::printf("hawser %s at rest: %.7g N (pretension 1e5 N)\n", fe.name.c_str(), mag);
      EXPECT_NEAR(mag, 1.0e5, sc.equilibrium->pretension_tolerance * 1.0e5) << fe.name;
    } else if (fe.type == abreast::mbd::ForceType::fender) {
      const Vec3 x2 = now2(fe.point2), f2 = mag * (R1 * fe.normal);
      F += f2;
      M += (x2 - c2).cross(f2);
      reactions += mag;
      std::printf("fender %s at rest: %.5g N (preload 4e4 N at t = 0)\n", fe.name.c_str(), mag);
    }
  }
  // The loading arms' swivels: the manifold's load on the outboard arm is the hand statics'
  // tip force (the second test checks the joints against it), so the carrier takes −F_tip.
  ASSERT_TRUE(sc.arms);
  double arms_y = 0.0;
  for (const auto& st : settled_arm_statics(sc, r, 0)) {
    const Vec3 f2 = -st.tip_force;
    F += f2;
    M += (st.joints[3].point - c2).cross(f2);
    arms_y += f2.y();
  }
  std::printf("arms on the carrier: sum F_y %.4g N\n", arms_y);
  const double a = m.equilibrium_acceleration;
  const double rg = std::sqrt(b2.inertia(2, 2) / b2.mass);
  std::printf("carrier: sum F_y %.3g N of fender reactions %.4g N; sum M_z %.3g N m; bounds %.3g N, %.3g N m\n",
              F.y(), reactions, M.z(), 2 * b2.mass * a, 2 * b2.inertia(2, 2) * a / rg);
  EXPECT_LE(std::abs(F.y()), 2.0 * b2.mass * a);
  EXPECT_LE(std::abs(M.z()), 2.0 * b2.inertia(2, 2) * a / rg);

  // Gap widths at rest: the 4.5 m gap, narrowed by the fenders' deflection (< 0.1 m here).
  ASSERT_EQ(r.gaps.size(), 3u);
  for (std::size_t g = 0; g < 3; ++g) EXPECT_NEAR(r.gap_width[g], 4.5, 0.1) << r.gaps[g];
}

TEST(OffloadingStatics, CalmSystemArmJointsCarryHandStaticsOfTheirWeight) {
  const abreast::io::Scenario sc = offloading_case("duration: 1.0", true);
  ASSERT_TRUE(sc.arms);
  ASSERT_EQ(sc.arms->arms.size(), 4u);
  const abreast::study::SimulationResult res = abreast::study::run_simulation(sc);
  const auto& rec = res.record;
  const std::size_t nt = rec.time.size(), nj = rec.joints.size();
  ASSERT_GE(nt, 2u);
  const std::size_t t = nt - 1;
  const auto statics = settled_arm_statics(sc, rec, t);
  double worst = 0.0;
  for (std::size_t k = 0; k < statics.size(); ++k) {
    const auto& arm = sc.arms->arms[k];
    const abreast::mbd::ArmStatics& st = statics[k];
    const double W = (arm.mass[0] + arm.mass[1] + arm.mass[2]) * sc.model.gravity.norm();
    const double L = arm.spec.riser_height + arm.spec.inboard_length + arm.spec.outboard_length;
    const int joints[4] = {arm.slew, arm.inboard_joint, arm.outboard_joint, arm.swivel};
    for (int i = 0; i < 4; ++i) {
      const std::size_t o = 3 * (t * nj + static_cast<std::size_t>(joints[i]));
      const Vec3 F(rec.joint_force[o], rec.joint_force[o + 1], rec.joint_force[o + 2]);
      const Vec3 M(rec.joint_torque[o], rec.joint_torque[o + 1], rec.joint_torque[o + 2]);
      const double ef = (F - st.joints[i].force).norm() / std::max(st.joints[i].force.norm(), W);
      const double em = (M - st.joints[i].moment).norm() / std::max(st.joints[i].moment.norm(), W * L);
      worst = std::max({worst, ef, em});
      EXPECT_LT(ef, 1e-6) << rec.joints[static_cast<std::size_t>(joints[i])] << " force " << F.transpose() << " vs "
                          << st.joints[i].force.transpose();
      EXPECT_LT(em, 1e-6) << rec.joints[static_cast<std::size_t>(joints[i])] << " moment " << M.transpose() << " vs "
                          << st.joints[i].moment.transpose();
    }
  }
  std::printf("arms on the settled ships: worst relative difference from hand statics %.3g\n", worst);
}

}  // namespace
