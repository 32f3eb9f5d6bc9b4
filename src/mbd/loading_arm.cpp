// See loading_arm.hpp for the geometry, the angles, the inverse kinematics and the statics.
#include "mbd/loading_arm.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace abreast::mbd {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Wraps an angle to (−π, π].
double wrap(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

// Inertia about the COG of a thin-walled pipe of mass m, length L and radius r along unit u.
Mat3 pipe_inertia(double m, double L, double r, const Vec3& u) {
  const Mat3 uu = u * u.transpose();
  return m * (L * L / 12.0 + r * r / 2.0) * (Mat3::Identity() - uu) + m * r * r * uu;
}

// Point mass m at offset s (from the reference point), inertia about that point.
Mat3 point_inertia(double m, const Vec3& s) { return m * (s.squaredNorm() * Mat3::Identity() - s * s.transpose()); }

Vec3 point_on(const Pose& p, const Vec3& body_point) { return p.c + p.R * body_point; }

}  // namespace

const char* arm_angle_name(int angle) {
  switch (angle) {
    case kSlew: return "slew";
    case kInboard: return "inboard";
    case kOutboard: return "outboard";
    default: return "?";
  }
}

std::array<AngleLimits, kArmAngles> default_arm_envelope() {
  return {AngleLimits{-20 * kDeg, 20 * kDeg, -30 * kDeg, 30 * kDeg},
          AngleLimits{0 * kDeg, 80 * kDeg, -10 * kDeg, 90 * kDeg},
          AngleLimits{20 * kDeg, 150 * kDeg, 10 * kDeg, 165 * kDeg}};
}

std::array<double, 2> arm_reach(const LoadingArmSpec& s) {
  return {std::abs(s.inboard_length - s.outboard_length), s.inboard_length + s.outboard_length};
}

ArmConfiguration solve_arm(const LoadingArmSpec& s, const Pose& base, const Pose& manifold) {
  ArmConfiguration c;
  const double H = s.riser_height, L1 = s.inboard_length, L2 = s.outboard_length;
  c.base = point_on(base, s.base_point);
  const Vec3 T = point_on(manifold, s.manifold_point);
  const Vec3 d = base.R.transpose() * (T - c.base);
  c.horizontal = std::hypot(d.x(), d.y());
  const double h = d.z() - H;
  c.distance = std::hypot(c.horizontal, h);
  const auto reach = arm_reach(s);
  const double scale = std::max({L1, L2, H, 1.0});
  if (!(c.distance > reach[0] && c.distance < reach[1]) || !(c.horizontal > 1e-9 * scale)) return c;
  c.reachable = true;
  c.heading = std::atan2(d.y(), d.x());
  const double D = c.distance;
  const double cos_gamma = std::clamp((L1 * L1 + L2 * L2 - D * D) / (2.0 * L1 * L2), -1.0, 1.0);
  const double cos_alpha = std::clamp((L1 * L1 + D * D - L2 * L2) / (2.0 * L1 * D), -1.0, 1.0);
  const double gamma = std::acos(cos_gamma);
  const double theta1 = std::atan2(c.horizontal, h) - std::acos(cos_alpha);  // elbow up
  c.angles = {0.0, theta1, gamma};
  c.frame = base.R * Eigen::AngleAxisd(c.heading, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 x = c.frame.col(0), z = c.frame.col(2);
  const double phi2 = theta1 + M_PI - gamma;
  c.inboard_hinge = c.base + H * z;
  c.elbow = c.inboard_hinge + L1 * (std::sin(theta1) * x + std::cos(theta1) * z);
  // The tip from the angles (equal to T to round-off; tests/arms/test_loading_arm.cpp).
  c.tip = c.elbow + L2 * (std::sin(phi2) * x + std::cos(phi2) * z);
  return c;
}

namespace {

Pose initial_pose(const Model& model, int b) {
  Pose p;
  if (b == kGround) return p;
  const Body& body = model.bodies[static_cast<std::size_t>(b)];
  p.c = body.position;
  p.R = body.orientation.toRotationMatrix();
  return p;
}

}  // namespace

LoadingArm add_loading_arm(Model& model, const LoadingArmSpec& s) {
  LoadingArm arm;
  arm.spec = s;
  arm.initial = solve_arm(s, initial_pose(model, s.base_body), initial_pose(model, s.manifold_body));
  const ArmConfiguration& c = arm.initial;
  if (!c.reachable) throw std::invalid_argument("loading arm '" + s.name + "' cannot reach its manifold");
  const Vec3 x = c.frame.col(0), y = c.frame.col(1), z = c.frame.col(2);
  const Mat3 Rt = c.frame.transpose();  // global → arm (= body) axes
  const Quat q(c.frame);
  const double r = s.pipe_radius, H = s.riser_height, L1 = s.inboard_length, L2 = s.outboard_length;
  const Vec3 u1 = (c.elbow - c.inboard_hinge) / L1, u2 = (c.tip - c.elbow) / L2;

  Body riser;
  riser.name = s.name + "_riser";
  riser.mass = s.riser_mass;
  riser.position = c.base + 0.5 * H * z;
  riser.inertia = pipe_inertia(s.riser_mass, H, r, Vec3::UnitZ());
  riser.orientation = q;

  // Inboard arm: the pipe from A to E plus the counterweight at A − d u1.
  Body inboard;
  inboard.name = s.name + "_inboard";
  const double m_in = s.inboard_mass, m_cw = s.counterweight_mass, dcw = s.counterweight_distance;
  inboard.mass = m_in + m_cw;
  const double c1 = (m_in * 0.5 * L1 - m_cw * dcw) / inboard.mass;  // COG along u1 from A
  inboard.position = c.inboard_hinge + c1 * u1;
  const Vec3 u1_B = Rt * u1;
  inboard.inertia = pipe_inertia(m_in, L1, r, u1_B) + point_inertia(m_in, (0.5 * L1 - c1) * u1_B) +
                    point_inertia(m_cw, (-dcw - c1) * u1_B);
  inboard.orientation = q;

  Body outboard;
  outboard.name = s.name + "_outboard";
  outboard.mass = s.outboard_mass;
  outboard.position = c.elbow + 0.5 * L2 * u2;
  outboard.inertia = pipe_inertia(s.outboard_mass, L2, r, Rt * u2);
  outboard.orientation = q;

  // Velocities: the arm's joint rates q̇ (slew, inboard, outboard) that carry the tip with the
  // manifold point, J q̇ = v_manifold(T) − v_base(T), J's columns a_i × (T − P_i) (the
  // transpose of the statics' matrix); each body then moves with the base plus the rates of
  // the joints before it.
  const auto motion_of = [&](int b) {
    if (b == kGround) return std::pair<Vec3, Vec3>{Vec3::Zero(), Vec3::Zero()};
    const Body& body = model.bodies[static_cast<std::size_t>(b)];
    return std::pair<Vec3, Vec3>{body.velocity, body.angular_velocity};
  };
  const auto point_velocity = [&](int b, const Vec3& p) {
    if (b == kGround) return Vec3(Vec3::Zero());
    const Body& body = model.bodies[static_cast<std::size_t>(b)];
    return Vec3(body.velocity + body.angular_velocity.cross(p - body.position));
  };
  const std::array<Vec3, 3> P = {c.base, c.inboard_hinge, c.elbow}, axis = {z, y, y};
  Mat3 J;
  for (int i = 0; i < 3; ++i) J.col(i) = axis[i].cross(c.tip - P[i]);
  const Vec3 rates = J.fullPivLu().solve(point_velocity(s.manifold_body, c.tip) - point_velocity(s.base_body, c.tip));
  const Vec3 omega_base = motion_of(s.base_body).second;
  Body* links[3] = {&riser, &inboard, &outboard};
  for (int k = 0; k < 3; ++k) {
    Body& b = *links[k];
    b.velocity = point_velocity(s.base_body, b.position);
    b.angular_velocity = omega_base;
    for (int i = 0; i <= k; ++i) {
      b.velocity += rates(i) * axis[i].cross(b.position - P[i]);
      b.angular_velocity += rates(i) * axis[i];
    }
  }

  const int first = static_cast<int>(model.bodies.size());
  arm.riser = first;
  arm.inboard = first + 1;
  arm.outboard = first + 2;
  arm.mass = {riser.mass, inboard.mass, outboard.mass};
  arm.cog = {riser.position, inboard.position, outboard.position};
  model.bodies.push_back(riser);
  model.bodies.push_back(inboard);
  model.bodies.push_back(outboard);

  const auto joint = [&](const std::string& suffix, JointType type, int b1, int b2, const Vec3& p, const Vec3& axis) {
    Joint j;
    j.name = s.name + "_" + suffix;
    j.type = type;
    j.body1 = b1;
    j.body2 = b2;
    j.point1 = j.point2 = p;
    j.axis = axis;
    model.joints.push_back(j);
    return static_cast<int>(model.joints.size()) - 1;
  };
  arm.slew = joint("slew", JointType::hinge, s.base_body, arm.riser, c.base, z);
  arm.inboard_joint = joint("inboard", JointType::hinge, arm.riser, arm.inboard, c.inboard_hinge, y);
  arm.outboard_joint = joint("outboard", JointType::hinge, arm.inboard, arm.outboard, c.elbow, y);
  arm.swivel = joint("swivel", JointType::spherical, s.manifold_body, arm.outboard, c.tip, x);
  return arm;
}

std::array<double, kArmAngles> arm_angles(const LoadingArm& arm, const Mat3& R_base, const Mat3& R_riser,
                                          const Mat3& R_inboard, const Mat3& R_outboard) {
  const Mat3 S = R_base.transpose() * R_riser;     // Rz(ψ0 + ψ)
  const Mat3 N = R_riser.transpose() * R_inboard;  // Ry(Δ1)
  const Mat3 P = R_inboard.transpose() * R_outboard;  // Ry(Δ2)
  return {wrap(std::atan2(S(1, 0), S(0, 0)) - arm.initial.heading),
          arm.initial.angles[kInboard] + std::atan2(N(0, 2), N(2, 2)),
          arm.initial.angles[kOutboard] - std::atan2(P(0, 2), P(2, 2))};
}

std::array<double, kArmAngles> arm_angles(const LoadingArm& arm, const Simulator& sim) {
  const auto R = [&](int b) -> Mat3 {
    return b == kGround ? Mat3::Identity() : sim.state()[static_cast<std::size_t>(b)].orientation.toRotationMatrix();
  };
  return arm_angles(arm, R(arm.spec.base_body), R(arm.riser), R(arm.inboard), R(arm.outboard));
}

ArmStatics arm_statics(const LoadingArm& arm, const Vec3& g) {
  const ArmConfiguration& c = arm.initial;
  const Vec3 T = c.tip;
  // Joints i = slew, inboard, outboard: point, free axis, first body beyond.
  const std::array<Vec3, 3> P = {c.base, c.inboard_hinge, c.elbow};
  const std::array<Vec3, 3> a = {c.frame.col(2), c.frame.col(1), c.frame.col(1)};
  // Σ_beyond m g and Σ_beyond (G − P) × m g of the bodies beyond joint i (i, i+1, …, 2).
  std::array<Vec3, 3> W, MW;
  for (int i = 0; i < 3; ++i) {
    W[i] = Vec3::Zero();
    MW[i] = Vec3::Zero();
    for (int k = i; k < 3; ++k) {
      const Vec3 w = arm.mass[k] * g;
      W[i] += w;
      MW[i] += (arm.cog[k] - P[i]).cross(w);
    }
  }
  Mat3 A;
  Vec3 rhs;
  for (int i = 0; i < 3; ++i) {
    A.row(i) = a[i].cross(T - P[i]).transpose();
    rhs(i) = -a[i].dot(MW[i]);
  }
  ArmStatics s;
  s.tip_force = A.fullPivLu().solve(rhs);
  for (int i = 0; i < 3; ++i) {
    s.joints[i].point = P[i];
    s.joints[i].force = -(W[i] + s.tip_force);
    s.joints[i].moment = -(MW[i] + (T - P[i]).cross(s.tip_force));
  }
  s.joints[3].point = T;
  s.joints[3].force = s.tip_force;
  s.joints[3].moment = Vec3::Zero();
  return s;
}

TimeBeyond time_beyond(const std::vector<double>& t, const std::vector<double>& x, std::size_t offset,
                       std::size_t stride, double lo, double hi) {
  TimeBeyond r;
  const std::size_t n = t.size();
  if (n == 0) return r;
  // Excess e(x) = max(x − hi, lo − x): beyond when e > 0; linear in x on each side.
  const auto value = [&](std::size_t i) { return x[offset + stride * i]; };
  const auto beyond_part = [&](double x0, double x1, double bound, double sign) {
    // Fraction of [0, 1] where sign (x(s) − bound) > 0, x linear from x0 to x1.
    const double e0 = sign * (x0 - bound), e1 = sign * (x1 - bound);
    if (e0 > 0 && e1 > 0) return std::array<double, 2>{1.0, 0.0};
    if (e0 <= 0 && e1 <= 0) return std::array<double, 2>{0.0, 2.0};
    const double s = e0 / (e0 - e1);  // crossing
    return e0 > 0 ? std::array<double, 2>{s, 0.0} : std::array<double, 2>{1.0 - s, s};
  };
  if (value(0) > hi || value(0) < lo) r.first = t[0];
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double x0 = value(i), x1 = value(i + 1), dt = t[i + 1] - t[i];
    for (const auto& [bound, sign] : {std::pair{hi, 1.0}, std::pair{lo, -1.0}}) {
      const auto [fraction, start] = beyond_part(x0, x1, bound, sign);
      r.time += fraction * dt;
      if (fraction > 0) r.first = std::isnan(r.first) ? t[i] + start * dt : std::min(r.first, t[i] + start * dt);
    }
  }
  return r;
}

}  // namespace abreast::mbd
