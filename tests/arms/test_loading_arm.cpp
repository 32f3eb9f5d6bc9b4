// Marine loading arms (src/mbd/loading_arm.hpp, src/io/scenario_arms.hpp; docs/loading_arms.md).
//  - Inverse kinematics: for several geometries (ground base, a yawed and tilted base body, long
//    and short outboard arms) the tip from the IK angles sits on the manifold point to round-off
//    (1e-12 of the arm's size: a few ulps of the trigonometry), the links have their lengths, and
//    the angles measured independently from the joint points (acos/atan2 of the link vectors)
//    equal the IK angles; angles from the simulated poses (record at t = 0 and after settling)
//    equal them too. On a moving deck the arm's initial velocities keep every joint point
//    together and the tip on the manifold (1e-12 m/s).
//  - Hand statics (Drake-benchmark style): the reference mbd::arm_statics against two
//    configurations worked by hand (inboard horizontal with the outboard vertical; inboard
//    vertical with the outboard horizontal), to 1e-12 relative; then the simulated joint loads
//    of an arm between two fixed bodies under gravity against the reference, to 1e-6 relative
//    (the issue's done-when figure; measured: see each test).
//  - Envelope: the manifold moves harmonically (a body of 1e12 kg on a prismatic joint and a
//    spring, started at its equilibrium with velocity A ω: y = A sin ωt to 1e-8 of A) across the
//    slew and outboard limits; the time beyond each band and the first disconnection against the
//    closed form of a harmonic motion, T (1 − (2/π) asin s*) per period for |sin| > s*.
//  - Bad input: unreachable (too far, too near), straight above the slew axis, outside the
//    envelope, bad envelopes and counts, by message; the CLI exits 2 with the message, and
//    prints the envelope line of a run.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/netcdf_file.hpp"
#include "io/scenario_yaml.hpp"
#include "io/simulation_output.hpp"
#include "mbd/loading_arm.hpp"
#include "study/simulation_study.hpp"

namespace {

using abreast::mbd::Vec3;
using abreast::mbd::Mat3;
namespace mbd = abreast::mbd;
using ::testing::HasSubstr;

constexpr double kDeg = M_PI / 180.0;

// Angles measured from the joint points alone: θ1 from the vertical (towards the manifold), γ
// between E → A and E → T; `z` the slew axis, `x` the heading direction.
std::array<double, 2> point_angles(const Vec3& A, const Vec3& E, const Vec3& T, const Vec3& z) {
  const Vec3 u1 = E - A;
  const Vec3 horizontal = (T - A) - (T - A).dot(z) * z;  // towards the manifold
  const double theta1 = std::atan2(u1.dot(horizontal.normalized()), u1.dot(z));
  const Vec3 a = A - E, b = T - E;
  return {theta1, std::atan2(a.cross(b).norm(), a.dot(b))};
}

mbd::LoadingArmSpec spec_of(double H, double L1, double L2) {
  mbd::LoadingArmSpec s;
  s.name = "arm1";
  s.riser_height = H;
  s.inboard_length = L1;
  s.outboard_length = L2;
  s.riser_mass = 5000;
  s.inboard_mass = 4000;
  s.outboard_mass = 3500;
  s.counterweight_mass = 8000;
  s.counterweight_distance = 4;
  return s;
}

TEST(LoadingArmIk, TipOnTheManifoldForSeveralGeometries) {
  struct Case {
    double H, L1, L2;
    Vec3 base_euler_deg, base_point, manifold;
  };
  const Case cases[] = {
      {6.0, 15.0, 15.0, {0, 0, 0}, {0, 0, 0}, {0, 12, -2}},
      {8.0, 14.0, 13.0, {0, 0, 0}, {1, 2, 3}, {10, -7, 1}},
      {5.0, 10.0, 16.0, {0, 0, 35}, {-3, 1, 0.5}, {-12, 9, -6}},
      {4.0, 12.0, 7.0, {3, -2, 120}, {0.5, 0, 2}, {5, 14, 1}},
  };
  for (const Case& c : cases) {
    mbd::Model model;
    mbd::Body deck;
    deck.name = "deck";
    deck.mass = 1e6;
    deck.position = Vec3(2, -1, 0);
    const Vec3 e = c.base_euler_deg * kDeg;
    deck.orientation = mbd::Quat(Eigen::AngleAxisd(e.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(e.y(), Vec3::UnitY()) *
                                 Eigen::AngleAxisd(e.x(), Vec3::UnitX()));
    deck.velocity = Vec3(0.3, -0.2, 0.1);  // a moving deck: the arm's velocities follow it
    deck.angular_velocity = Vec3(0.01, 0.02, -0.03);
    model.bodies.push_back(deck);
    mbd::LoadingArmSpec s = spec_of(c.H, c.L1, c.L2);
    s.base_body = 0;
    s.base_point = c.base_point;
    s.manifold_point = c.manifold;  // ground: global
    const mbd::LoadingArm arm = mbd::add_loading_arm(model, s);
    const mbd::ArmConfiguration& k = arm.initial;
    const double scale = c.H + c.L1 + c.L2;
    ASSERT_TRUE(k.reachable);
    // Tip on the manifold and link lengths to round-off (1e-12 of the arm's size).
    EXPECT_LT((k.tip - c.manifold).norm(), 1e-12 * scale);
    EXPECT_NEAR((k.elbow - k.inboard_hinge).norm(), c.L1, 1e-12 * scale);
    EXPECT_NEAR((k.tip - k.elbow).norm(), c.L2, 1e-12 * scale);
    const Vec3 z = deck.orientation * Vec3::UnitZ();
    EXPECT_LT((k.inboard_hinge - k.base - c.H * z).norm(), 1e-12 * scale);
    EXPECT_LT((k.base - (deck.position + deck.orientation * c.base_point)).norm(), 1e-12 * scale);
    // The arm plane holds the slew axis and the manifold: the hinge axis ŷ is normal to both.
    EXPECT_NEAR(k.frame.col(1).dot(c.manifold - k.base), 0.0, 1e-12 * scale);
    // Elbow up: the elbow above the line from the inboard hinge to the manifold.
    const Vec3 AT = (c.manifold - k.inboard_hinge).normalized();
    const Vec3 off = (k.elbow - k.inboard_hinge) - (k.elbow - k.inboard_hinge).dot(AT) * AT;
    EXPECT_GT(off.dot(z), 0.0);
    // Angles from the points equal the IK angles.
    const auto pa = point_angles(k.inboard_hinge, k.elbow, c.manifold, z);
    EXPECT_NEAR(pa[0], k.angles[mbd::kInboard], 1e-12);
    EXPECT_NEAR(pa[1], k.angles[mbd::kOutboard], 1e-12);
    // The bodies: COGs as stated (riser at H/2, outboard at L2/2), joints at the points.
    EXPECT_LT((model.bodies[arm.riser].position - (k.base + 0.5 * c.H * z)).norm(), 1e-12 * scale);
    EXPECT_LT((model.bodies[arm.outboard].position - 0.5 * (k.elbow + k.tip)).norm(), 1e-12 * scale);
    // Velocities: every joint point moves alike on both its bodies, the tip with the (fixed)
    // manifold, and each hinge turns only about its axis (1e-12 m/s, rad/s).
    const auto vel = [&](int b, const Vec3& p) {
      const mbd::Body& body = model.bodies[static_cast<std::size_t>(b)];
      return Vec3(body.velocity + body.angular_velocity.cross(p - body.position));
    };
    const auto omega = [&](int b) { return model.bodies[static_cast<std::size_t>(b)].angular_velocity; };
    EXPECT_LT((vel(arm.riser, k.base) - vel(0, k.base)).norm(), 1e-12);
    EXPECT_LT((vel(arm.inboard, k.inboard_hinge) - vel(arm.riser, k.inboard_hinge)).norm(), 1e-12);
    EXPECT_LT((vel(arm.outboard, k.elbow) - vel(arm.inboard, k.elbow)).norm(), 1e-12);
    EXPECT_LT(vel(arm.outboard, k.tip).norm(), 1e-12);
    EXPECT_LT((omega(arm.riser) - omega(0)).cross(z).norm(), 1e-12);
    EXPECT_LT((omega(arm.inboard) - omega(arm.riser)).cross(k.frame.col(1)).norm(), 1e-12);
    EXPECT_LT((omega(arm.outboard) - omega(arm.inboard)).cross(k.frame.col(1)).norm(), 1e-12);
    EXPECT_EQ(model.joints[arm.swivel].name, "arm1_swivel");
    EXPECT_EQ(model.joints[arm.slew].name, "arm1_slew");
    EXPECT_NO_THROW(model.validate());
  }
}

// Hand statics 1: inboard horizontal (θ1 = 90°), outboard hanging vertical (γ = 90°). The
// outboard's weight and the tip force are vertical through E: no moment about E, so F_x = 0;
// about A: c1 m1 g + L1 m2 g − L1 F_z = 0 with m1 c1 = m_in L1/2 − m_cw d.
TEST(LoadingArmStatics, ReferenceMatchesHandCalculationInboardHorizontal) {
  const double H = 6, L1 = 12, L2 = 9, g = 9.81;
  mbd::Model model;
  mbd::LoadingArmSpec s = spec_of(H, L1, L2);
  s.manifold_point = Vec3(L1, 0, H - L2);
  const mbd::LoadingArm arm = mbd::add_loading_arm(model, s);
  EXPECT_NEAR(arm.initial.angles[mbd::kInboard], M_PI / 2, 1e-12);
  EXPECT_NEAR(arm.initial.angles[mbd::kOutboard], M_PI / 2, 1e-12);
  const mbd::ArmStatics st = mbd::arm_statics(arm, Vec3(0, 0, -g));
  const double m_in = s.inboard_mass, m_cw = s.counterweight_mass, d = s.counterweight_distance;
  const double m0 = s.riser_mass, m2 = s.outboard_mass;
  const double Fz = ((m_in * L1 / 2 - m_cw * d) + L1 * m2) * g / L1;
  const double tol = 1e-12 * (m0 + m_in + m_cw + m2) * g;
  EXPECT_LT((st.tip_force - Vec3(0, 0, Fz)).norm(), tol);
  EXPECT_LT((st.joints[3].force - Vec3(0, 0, Fz)).norm(), tol);                          // swivel
  EXPECT_LT((st.joints[2].force - Vec3(0, 0, m2 * g - Fz)).norm(), tol);                 // outboard hinge
  EXPECT_LT((st.joints[1].force - Vec3(0, 0, (m_in + m_cw + m2) * g - Fz)).norm(), tol); // inboard hinge
  EXPECT_LT((st.joints[0].force - Vec3(0, 0, (m0 + m_in + m_cw + m2) * g - Fz)).norm(), tol);  // slew
  // Every force vertical and in the arm plane: no moment at any joint.
  for (const auto& j : st.joints) EXPECT_LT(j.moment.norm(), tol * (H + L1 + L2));
}

// Hand statics 2: inboard vertical (θ1 = 0), outboard horizontal (γ = 90°), along +y. About E:
// m2 g L2/2 − L2 F_z = 0 → F_z = m2 g / 2; about A: m2 g L2/2 + L1 F_y − L2 F_z = 0 → F_y = 0.
// Joint forces: the weights beyond each joint less the tip force.
TEST(LoadingArmStatics, ReferenceMatchesHandCalculationInboardVertical) {
  const double H = 5, L1 = 10, L2 = 8, g = 9.81;
  mbd::Model model;
  mbd::LoadingArmSpec s = spec_of(H, L1, L2);
  s.manifold_point = Vec3(0, L2, H + L1);
  const mbd::LoadingArm arm = mbd::add_loading_arm(model, s);
  EXPECT_NEAR(arm.initial.angles[mbd::kInboard], 0.0, 1e-12);
  EXPECT_NEAR(arm.initial.angles[mbd::kOutboard], M_PI / 2, 1e-12);
  const mbd::ArmStatics st = mbd::arm_statics(arm, Vec3(0, 0, -g));
  const double m2 = s.outboard_mass, mall = s.riser_mass + s.inboard_mass + s.counterweight_mass + m2;
  const double tol = 1e-12 * mall * g;
  EXPECT_LT((st.tip_force - Vec3(0, 0, m2 * g / 2)).norm(), tol);
  EXPECT_LT((st.joints[2].force - Vec3(0, 0, m2 * g / 2)).norm(), tol);
  EXPECT_LT((st.joints[0].force - Vec3(0, 0, mall * g - m2 * g / 2)).norm(), tol);
  // All forces vertical, all points in the arm plane: moments only about x, and those balance
  // (that is how F_z was found), so every joint moment vanishes.
  for (const auto& j : st.joints) EXPECT_LT(j.moment.norm(), tol * (H + L1 + L2));
}

// Runs a scenario text; returns the result.
abreast::study::SimulationResult run(const std::string& text) {
  const abreast::io::Scenario sc = abreast::io::parse_scenario(text, "arms.yaml");
  return abreast::study::run_simulation(sc);
}

// An arm whose joint loads have moments at every joint: the slew and both hinges carry the
// out-of-plane moments of a manifold off the axes (heading atan2(7, 9)), the counterweight
// unbalances the inboard arm.
const char* kStaticsGround = R"(
simulation: {duration: 0.2, time_step: 0.01, output_step: 0.1, gravity: [0, 0, -9.81]}
bodies: []
loading_arms:
  arms: [{name: arm1}]
  base: {body: ground, point: [1.0, 2.0, 3.0]}
  manifold: {body: ground, point: [10.0, 9.0, 1.0]}
  riser_height: 8.0
  inboard_length: 14.0
  outboard_length: 13.0
  riser_mass: 5000.0
  inboard_mass: 4000.0
  outboard_mass: 3500.0
  counterweight: {mass: 8000.0, distance: 4.0}
)";

// The same on a yawed deck body fixed to the ground, the manifold on another fixed body.
const char* kStaticsBodies = R"(
simulation: {duration: 0.2, time_step: 0.01, output_step: 0.1, gravity: [0, 0, -9.81]}
bodies:
  - {name: deck, mass: 1.0e6, inertia: [1.0e8, 1.0e8, 1.0e8], position: [3.0, -2.0, 20.0], euler_deg: [0, 0, 30]}
  - {name: ship, mass: 1.0e6, inertia: [1.0e8, 1.0e8, 1.0e8], position: [0.0, 30.0, 10.0]}
joints:
  - {name: deck_fix, type: fixed, body1: ground, body2: deck, point: [3.0, -2.0, 20.0]}
  - {name: ship_fix, type: fixed, body1: ground, body2: ship, point: [0.0, 30.0, 10.0]}
loading_arms:
  count: 2
  spacing: [5.0, 0.0, 0.0]
  base: {body: deck, point: [-4.0, 6.0, 2.0]}
  manifold: {body: ship, point: [-6.0, -12.0, 8.0]}
  riser_height: 6.0
  inboard_length: 15.0
  outboard_length: 15.0
  riser_mass: 5000.0
  inboard_mass: 4000.0
  outboard_mass: 3500.0
  counterweight: {mass: 6000.0, distance: 3.0}
)";

// Simulated joint loads against the hand statics, relative to the load's scale (|F| of the
// arm's weight and |F|·(H + L1 + L2) for moments, so that a joint whose reference moment is 0
// is compared against the arm's moment scale).
void expect_statics(const std::string& text) {
  const abreast::io::Scenario sc = abreast::io::parse_scenario(text, "arms.yaml");
  const auto r = abreast::study::run_simulation(sc);
  ASSERT_TRUE(sc.arms);
  const auto& rec = r.record;
  const std::size_t nt = rec.time.size(), nj = rec.joints.size(), nb = rec.bodies.size();
  ASSERT_GE(nt, 2u);
  double worst_f = 0, worst_m = 0;
  for (const auto& arm : sc.arms->arms) {
    const mbd::ArmStatics st = mbd::arm_statics(arm, sc.model.gravity);
    const double W = (arm.mass[0] + arm.mass[1] + arm.mass[2]) * sc.model.gravity.norm();
    const double L = arm.spec.riser_height + arm.spec.inboard_length + arm.spec.outboard_length;
    const int joints[4] = {arm.slew, arm.inboard_joint, arm.outboard_joint, arm.swivel};
    for (int i = 0; i < 4; ++i) {
      const std::size_t o = 3 * ((nt - 1) * nj + static_cast<std::size_t>(joints[i]));
      const Vec3 F(rec.joint_force[o], rec.joint_force[o + 1], rec.joint_force[o + 2]);
      const Vec3 M(rec.joint_torque[o], rec.joint_torque[o + 1], rec.joint_torque[o + 2]);
      const double ef = (F - st.joints[i].force).norm() / std::max(st.joints[i].force.norm(), W);
      const double em = (M - st.joints[i].moment).norm() / std::max(st.joints[i].moment.norm(), W * L);
      worst_f = std::max(worst_f, ef);
      worst_m = std::max(worst_m, em);
      EXPECT_LT(ef, 1e-6) << rec.joints[joints[i]] << " force " << F.transpose() << " vs " << st.joints[i].force.transpose();
      EXPECT_LT(em, 1e-6) << rec.joints[joints[i]] << " moment " << M.transpose() << " vs " << st.joints[i].moment.transpose();
    }
    // Settled: the arm has not moved (its bodies' speeds below 1e-9 m/s).
    for (int b : {arm.riser, arm.inboard, arm.outboard}) {
      const std::size_t o = 3 * ((nt - 1) * nb + static_cast<std::size_t>(b));
      EXPECT_LT(Vec3(rec.velocity[o], rec.velocity[o + 1], rec.velocity[o + 2]).norm(), 1e-9);
    }
    // Angles from the simulated poses (every record) equal the IK angles.
    const std::size_t na = rec.arms.size();
    const std::size_t k = static_cast<std::size_t>(&arm - sc.arms->arms.data());
    for (std::size_t t = 0; t < nt; ++t)
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(rec.arm_angles[3 * (t * na + k) + static_cast<std::size_t>(a)], arm.initial.angles[a], 1e-9);
    // ... and from the simulated joint points (independent of the rotations).
    const auto point = [&](int b, const Vec3& p0) {
      const std::size_t o = 3 * ((nt - 1) * nb + static_cast<std::size_t>(b));
      const std::size_t q = 4 * ((nt - 1) * nb + static_cast<std::size_t>(b));
      const mbd::Quat Q(rec.orientation[q], rec.orientation[q + 1], rec.orientation[q + 2], rec.orientation[q + 3]);
      const mbd::Body& body = sc.model.bodies[static_cast<std::size_t>(b)];
      return Vec3(Vec3(rec.position[o], rec.position[o + 1], rec.position[o + 2]) +
                  Q * (body.orientation.conjugate() * (p0 - body.position)));
    };
    const Vec3 A = point(arm.inboard, arm.initial.inboard_hinge), E = point(arm.outboard, arm.initial.elbow),
               T = point(arm.outboard, arm.initial.tip);
    const auto pa = point_angles(A, E, T, arm.initial.frame.col(2));
    EXPECT_NEAR(pa[0], arm.initial.angles[mbd::kInboard], 1e-9);
    EXPECT_NEAR(pa[1], arm.initial.angles[mbd::kOutboard], 1e-9);
  }
  std::printf("hand statics: worst relative error force %.2e, moment %.2e\n", worst_f, worst_m);
}

// The example's four arms: their joint loads are the hand statics too; the arm outputs reach the
// NetCDF file with their dimensions and names (read back as written).
TEST(LoadingArmStatics, ExampleArmsEqualHandStaticsAndReachTheFile) {
  std::ifstream in(std::string(ABREAST_SOURCE_DIR) + "/examples/loading_arms.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  expect_statics(text);
  const abreast::io::Scenario sc = abreast::io::parse_scenario(text, "loading_arms.yaml");
  ASSERT_EQ(sc.arms->arms.size(), 4u);
  // 5 m apart along x, aft (arm1) to forward (arm4).
  EXPECT_NEAR(sc.arms->arms[3].initial.base.x() - sc.arms->arms[0].initial.base.x(), 15.0, 1e-12);
  const auto r = abreast::study::run_simulation(sc);
  const std::string path = ::testing::TempDir() + "loading_arms.nc";
  abreast::io::write_simulation(path, r.record, abreast::study::output_attributes("loading_arms.yaml", r.summary));
  const abreast::io::NetcdfReader nc(path);
  EXPECT_EQ(nc.strings("arm"), (std::vector<std::string>{"arm1", "arm2", "arm3", "arm4"}));
  EXPECT_EQ(nc.strings("arm_angle"), (std::vector<std::string>{"slew", "inboard", "outboard"}));
  EXPECT_EQ(nc.doubles("arm_angles"), r.record.arm_angles);
  EXPECT_EQ(nc.doubles("arm_angles").size(), r.record.time.size() * 4 * 3);
  EXPECT_EQ(nc.doubles("arm_limits"), r.record.arm_limits);
  EXPECT_EQ(nc.doubles("arm_time_beyond_alarm"), std::vector<double>(12, 0.0));
  EXPECT_EQ(nc.doubles("arm_time_beyond_disconnect"), std::vector<double>(12, 0.0));
  EXPECT_TRUE(std::isnan(nc.doubles("arm_first_disconnect_time")[0]));
  EXPECT_THAT(nc.text_attribute("summary"), HasSubstr("\"arm_envelope\": \"4 loading arms: beyond alarm 0 s"));
  const auto joints = nc.strings("joint");
  EXPECT_EQ(joints[4], "arm2_slew");
  EXPECT_EQ(joints[7], "arm2_swivel");
}

TEST(LoadingArmStatics, SimulatedJointLoadsEqualHandStaticsOnGround) { expect_statics(kStaticsGround); }
TEST(LoadingArmStatics, SimulatedJointLoadsEqualHandStaticsBetweenFixedBodies) { expect_statics(kStaticsBodies); }

// Envelope: base at the origin on the ground, manifold point initially at (x0, 0, z0) on a
// body that sways y = A sin ωt (prismatic joint along y, spring k = M ω², started at rest
// position with velocity A ω; M = 1e12 kg so the arm's pull moves it by < 1e-8 m). Then
// slew ψ = atan(y / x0) and the outboard angle γ(|y|) grows with the distance
// D = √(x0² + y² + (z0 − H)²): cos γ = (L1² + L2² − D²)/(2 L1 L2). A band hit at |y| = s* A is
// left for the fraction 1 − (2/π) asin s* of each period; first at t = asin(s*)/ω.
TEST(LoadingArmEnvelope, TimeBeyondLimitsOfAHarmonicSwayMatchesClosedForm) {
  const double x0 = 12, z0 = -2, H = 6, L1 = 15, L2 = 15, A = 3, T = 10, w = 2 * M_PI / T, M = 1e12;
  const int periods = 2;
  const double slew_alarm = std::atan(0.5 * A / x0), slew_disc = std::atan(0.8 * A / x0);
  const auto gamma = [&](double y) {
    const double D2 = x0 * x0 + y * y + (z0 - H) * (z0 - H);
    return std::acos((L1 * L1 + L2 * L2 - D2) / (2 * L1 * L2));
  };
  const double out_alarm = gamma(0.6 * A), out_disc = gamma(0.9 * A);
  const std::string text = fmt::format(R"(
simulation: {{duration: {dur}, time_step: 0.005, output_step: 0.01, gravity: [0, 0, -9.81]}}
bodies:
  - {{name: ship, mass: {M}, inertia: [{I}, {I}, {I}], position: [{x0}, 0.0, {z0}], velocity: [0.0, {v0:.17g}, 0.0]}}
joints:
  - {{name: sway, type: prismatic, body1: ground, body2: ship, point: [{x0}, 0.0, {z0}], axis: [0, 1, 0]}}
forces:
  - {{type: spring, name: sway_spring, body1: ground, point1: [{x0}, -100.0, {z0}], body2: ship, point2: [{x0}, 0.0, {z0}],
     stiffness: {k:.17g}}}
loading_arms:
  arms: [{{name: arm1}}]
  base: {{body: ground, point: [0.0, 0.0, 0.0]}}
  manifold: {{body: ship, point: [0.0, 0.0, 0.0]}}
  riser_height: {H}
  inboard_length: {L1}
  outboard_length: {L2}
  riser_mass: 5000.0
  inboard_mass: 4000.0
  outboard_mass: 3500.0
  counterweight: {{mass: 8000.0, distance: 4.0}}
  envelope:
    slew_deg: {{alarm: [{sa1:.17g}, {sa2:.17g}], disconnect: [{sd1:.17g}, {sd2:.17g}]}}
    outboard_deg: {{alarm: [10, {oa:.17g}], disconnect: [5, {od:.17g}]}}
)",
                                       fmt::arg("dur", periods * T), fmt::arg("M", M), fmt::arg("I", M * 100),
                                       fmt::arg("x0", x0), fmt::arg("z0", z0), fmt::arg("v0", A * w),
                                       fmt::arg("k", M * w * w), fmt::arg("H", H), fmt::arg("L1", L1),
                                       fmt::arg("L2", L2), fmt::arg("sa1", -slew_alarm / kDeg),
                                       fmt::arg("sa2", slew_alarm / kDeg), fmt::arg("sd1", -slew_disc / kDeg),
                                       fmt::arg("sd2", slew_disc / kDeg), fmt::arg("oa", out_alarm / kDeg),
                                       fmt::arg("od", out_disc / kDeg));
  const auto r = run(text);
  const auto& rec = r.record;
  ASSERT_EQ(rec.arms.size(), 1u);
  const double span = periods * T, dt_out = 0.01;
  const auto beyond = [&](double s) { return span * (1 - 2 / M_PI * std::asin(s)); };
  const auto slew = [&](double t) { return std::atan2(A * std::sin(w * t), x0); };
  const auto outboard = [&](double t) { return gamma(A * std::sin(w * t)); };
  // Angles along the run against the kinematics of the prescribed sway (y = A sin ωt). The
  // ship's sway lags by the stepper's phase error ω t (ωh)²/24 = 5.2e-6 rad at t = 20 s
  // (semi-implicit Euler's frequency error), 1.3e-6 rad of slew (× A/x0): tolerance 3e-6 rad.
  // The arm starts with the joint rates that carry its tip with the swaying manifold (without
  // them, at rest, the stabilisation would pull it on within a few steps: 5.8e-5 rad of slew
  // at t = h).
  double worst_angle = 0;
  for (std::size_t t = 0; t < rec.time.size(); ++t) {
    worst_angle = std::max(worst_angle, std::abs(rec.arm_angles[3 * t] - slew(rec.time[t])));
    worst_angle = std::max(worst_angle, std::abs(rec.arm_angles[3 * t + 2] - outboard(rec.time[t])));
  }
  EXPECT_LT(worst_angle, 3e-6);
  // Time beyond: the crossings of the linearly joined records (output step Δt) are off by at
  // most Δt²/8 |f''|/|f'| each (the chord's sag over the slope), here taken 1.5 times at the
  // analytic crossing; 8 crossings per band over two periods, plus 1e-5 s for the phase lag.
  const auto crossing_error = [&](const auto& f, double s) {
    const double tc = std::asin(s) / w, e = 1e-3;
    const double d1 = (f(tc + e) - f(tc - e)) / (2 * e), d2 = (f(tc + e) - 2 * f(tc) + f(tc - e)) / (e * e);
    return 1.5 * dt_out * dt_out / 8 * std::abs(d2 / d1);
  };
  const auto tol = [&](const auto& f, double s) { return 8 * crossing_error(f, s) + 1e-5; };
  EXPECT_NEAR(rec.arm_time_beyond_alarm[0], beyond(0.5), tol(slew, 0.5));  // slew
  EXPECT_NEAR(rec.arm_time_beyond_disconnect[0], beyond(0.8), tol(slew, 0.8));
  EXPECT_NEAR(rec.arm_time_beyond_alarm[2], beyond(0.6), tol(outboard, 0.6));  // outboard
  EXPECT_NEAR(rec.arm_time_beyond_disconnect[2], beyond(0.9), tol(outboard, 0.9));
  EXPECT_EQ(rec.arm_time_beyond_alarm[1], 0.0);  // inboard within the defaults
  const double first_tol = crossing_error(slew, 0.8) + 1e-5;
  EXPECT_NEAR(rec.arm_first_disconnect_time[0], std::asin(0.8) / w, first_tol);
  EXPECT_NEAR(r.summary.simulation.arm_first_disconnect_time, std::asin(0.8) / w, first_tol);
  std::printf("envelope: angle error %.2e rad; slew alarm %.6f s (closed form %.6f, tol %.1e), outboard disconnect "
              "%.6f s (%.6f, tol %.1e), first disconnection %.6f s (%.6f)\n",
              worst_angle, rec.arm_time_beyond_alarm[0], beyond(0.5), tol(slew, 0.5), rec.arm_time_beyond_disconnect[2],
              beyond(0.9), tol(outboard, 0.9), rec.arm_first_disconnect_time[0], std::asin(0.8) / w);
  EXPECT_EQ(r.summary.simulation.n_arms, 1);
  EXPECT_THAT(r.summary.simulation.arm_envelope, HasSubstr("first disconnection arm1 at t = "));
}

// time_beyond on samples of a known signal: a triangle wave crossing at known times.
TEST(LoadingArmEnvelope, TimeBeyondOfLinearSamplesIsExact) {
  const std::vector<double> t = {0, 1, 2, 3, 4};
  const std::vector<double> x = {0, 2, 0, -2, 0};  // beyond [−1, 1] on (0.5, 1.5) and (2.5, 3.5)
  const mbd::TimeBeyond b = mbd::time_beyond(t, x, 0, 1, -1, 1);
  EXPECT_DOUBLE_EQ(b.time, 2.0);
  EXPECT_DOUBLE_EQ(b.first, 0.5);
  const mbd::TimeBeyond none = mbd::time_beyond(t, x, 0, 1, -3, 3);
  EXPECT_EQ(none.time, 0.0);
  EXPECT_TRUE(std::isnan(none.first));
}

std::string error_of(const std::string& text) {
  try {
    abreast::io::parse_scenario(text, "arms.yaml");
  } catch (const abreast::InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string arm_with(const std::string& manifold, const std::string& extra = "") {
  return "simulation: {duration: 0.1, time_step: 0.01}\nbodies: []\nloading_arms:\n"
         "  base: {body: ground, point: [0, 0, 0]}\n"
         "  manifold: {body: ground, point: " + manifold + "}\n"
         "  riser_height: 6.0\n  inboard_length: 15.0\n  outboard_length: 12.0\n"
         "  riser_mass: 1.0\n  inboard_mass: 1.0\n  outboard_mass: 1.0\n" + extra;
}

TEST(LoadingArmInput, UnreachableAndBadEnvelopesAreRefusedByMessage) {
  // Too far: D = √(30² + 6²) = 30.6 m from the inboard hinge (6 m above the base); reach 3–27 m.
  EXPECT_EQ(error_of(arm_with("[30, 0, 0]", "  count: 2\n")),
            "arms.yaml:4: arm 'arm1' cannot reach its manifold: distance 30.6 m, reach 3.0–27.0 m (expected a "
            "manifold point between |inboard_length − outboard_length| and inboard_length + outboard_length from "
            "the inboard hinge (riser_height above the base point))");
  // Too near (D = 2 m), per arm entry: the message names the arm and its line.
  EXPECT_THAT(error_of(arm_with("[2, 0, 6]", "  arms:\n    - {name: aft}\n")),
              HasSubstr("arms.yaml:13: arm 'aft' cannot reach its manifold: distance 2.0 m, reach 3.0–27.0 m"));
  EXPECT_THAT(error_of(arm_with("[0, 0, 20]")), HasSubstr("straight above its slew axis"));
  EXPECT_THAT(error_of(arm_with("[10, 0, 0]", "  envelope: {inboard_deg: {alarm: [0, 30], disconnect: [-5, 40]}}\n")),
              HasSubstr("arm 'arm1' starts outside its disconnection envelope: inboard angle"));
  EXPECT_THAT(error_of(arm_with("[10, 0, 0]", "  envelope: {slew_deg: {alarm: [-40, 40]}}\n")),
              HasSubstr("alarm [-40, 40] is not inside disconnect [-30, 30]"));
  EXPECT_THAT(error_of(arm_with("[10, 0, 0]", "  envelope: {slew_deg: {alarm: [10, -10]}}\n")),
              HasSubstr("is [10, -10] (expected [lo, hi] with lo < hi, degrees)"));
  EXPECT_THAT(error_of(arm_with("[10, 0, 0]", "  count: 3\n  arms: [{name: a}, {name: b}]\n")),
              HasSubstr("key 'count' in loading_arms is 3 (expected the number of entries of 'arms' (2))"));
  EXPECT_THAT(error_of(arm_with("[10, 0, 0]", "  arms: [{name: a}, {name: a}]\n")), HasSubstr("arm name 'a'"));
  EXPECT_THAT(error_of(arm_with("[10, 0, 0]", "  arms: [{name: a, reach: 3}]\n")), HasSubstr("unknown key 'reach'"));
  EXPECT_THAT(error_of(arm_with("[10, 0, 0]", "  counterweight: {mass: -1, distance: 2}\n")),
              HasSubstr("negative mass or distance"));
  std::string unknown = arm_with("[10, 0, 0]");
  unknown.replace(unknown.find("body: ground, point: [10"), 12, "body: lngc");
  EXPECT_THAT(error_of(unknown), HasSubstr("unknown body 'lngc' for key 'body' in key 'manifold' in loading_arms"));
  // A user joint named as an arm's joint.
  EXPECT_THAT(error_of(arm_with("[10, 0, 0]") +
                       "joints: [{name: arm1_slew, type: spherical, body1: ground, body2: arm1_riser, point: [0, 0, 0]}]\n"),
              HasSubstr("joint name 'arm1_slew'"));
}

TEST(LoadingArmInput, CommandExitsTwoOnAnUnreachableArm) {
  const std::string path = ::testing::TempDir() + "arms_unreachable.yaml";
  std::ofstream(path) << arm_with("[30, 0, 0]");
  const std::string cmd = std::string(ABREAST_BINARY) + " simulate " + path + " -o " + ::testing::TempDir() +
                          "arms_unreachable.nc --quiet 2>" + path + ".err";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream err(path + ".err");
  const std::string message((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_THAT(message, HasSubstr("arms_unreachable.yaml:4: arm 'arm1' cannot reach its manifold: distance 30.6 m"));
}

}  // namespace

namespace {

TEST(LoadingArmInput, SimulatePrintsTheEnvelopeLine) {
  const std::string out = ::testing::TempDir() + "arms_print";
  const std::string cmd = std::string(ABREAST_BINARY) + " simulate " + ABREAST_SOURCE_DIR +
                          "/examples/loading_arms.yaml -o " + out + ".nc 2>" + out + ".err";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  std::ifstream err(out + ".err");
  const std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("simulate: 4 loading arms: beyond alarm 0 s at most, beyond disconnection 0 s; no "
                              "disconnection\n"));
}

}  // namespace
