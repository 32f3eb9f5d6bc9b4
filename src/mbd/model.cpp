// See model.hpp.
#include "mbd/model.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace abreast::mbd {

int rows_of(JointType type) {
  switch (type) {
    case JointType::hinge: return 5;
    case JointType::spherical: return 3;
    case JointType::fixed: return 6;
    case JointType::prismatic: return 5;
    case JointType::distance: return 1;
    case JointType::point_on_plane: return 1;
  }
  return 0;
}

const char* to_string(JointType type) {
  switch (type) {
    case JointType::hinge: return "hinge";
    case JointType::spherical: return "spherical";
    case JointType::fixed: return "fixed";
    case JointType::prismatic: return "prismatic";
    case JointType::distance: return "distance";
    case JointType::point_on_plane: return "point_on_plane";
  }
  return "?";
}

const char* to_string(ForceType type) {
  switch (type) {
    case ForceType::spring: return "spring";
    case ForceType::hawser: return "hawser";
    case ForceType::fender: return "fender";
    case ForceType::constant: return "constant";
    case ForceType::tabulated: return "tabulated";
  }
  return "?";
}

int Model::body_index(const std::string& name) const {
  if (name == "ground") return kGround;
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -2;
}

std::vector<std::string> Model::force_element_names() const {
  std::vector<std::string> names;
  for (const auto& f : forces) names.push_back(f.name);
  for (const auto& e : elements) names.push_back(e->name());
  return names;
}

namespace {
bool finite(const Vec3& v) { return v.allFinite(); }
bool unit(const Vec3& v) { return std::abs(v.norm() - 1.0) < 1e-9; }
}  // namespace

void Model::validate() const {
  const int n = static_cast<int>(bodies.size());
  auto check_body = [&](int b, const std::string& what) {
    if (b < kGround || b >= n) throw std::invalid_argument(fmt::format("{}: body index {} out of range", what, b));
  };
  if (!finite(gravity)) throw std::invalid_argument("gravity is not finite");
  for (const auto& b : bodies) {
    if (!(b.mass > 0.0) || !std::isfinite(b.mass))
      throw std::invalid_argument(fmt::format("body '{}': mass must be positive", b.name));
    if (!b.inertia.allFinite() || (b.inertia - b.inertia.transpose()).norm() > 1e-9 * b.inertia.norm() ||
        Eigen::LLT<Mat3>(b.inertia).info() != Eigen::Success)
      throw std::invalid_argument(fmt::format("body '{}': inertia must be symmetric positive definite", b.name));
    if (!finite(b.position) || !finite(b.velocity) || !finite(b.angular_velocity) ||
        !b.orientation.coeffs().allFinite() || std::abs(b.orientation.norm() - 1.0) > 1e-9)
      throw std::invalid_argument(fmt::format("body '{}': state must be finite with a unit quaternion", b.name));
  }
  for (const auto& j : joints) {
    const std::string what = fmt::format("joint '{}'", j.name);
    check_body(j.body1, what);
    check_body(j.body2, what);
    if (j.body1 == j.body2) throw std::invalid_argument(what + ": body1 and body2 are the same");
    if (!finite(j.point1) || !finite(j.point2)) throw std::invalid_argument(what + ": points must be finite");
    if ((j.type == JointType::hinge || j.type == JointType::prismatic || j.type == JointType::point_on_plane) &&
        !unit(j.axis))
      throw std::invalid_argument(what + ": axis must be a unit vector");
    if (!(j.stiffness > 0.0)) throw std::invalid_argument(what + ": stiffness must be positive (or infinite)");
    if (!std::isnan(j.relaxation_time) && !(j.relaxation_time >= 0.0))
      throw std::invalid_argument(what + ": relaxation_time must be non-negative");
  }
  for (const auto& f : forces) {
    const std::string what = fmt::format("force '{}'", f.name);
    check_body(f.body1, what);
    check_body(f.body2, what);
    if (!finite(f.point1) || !finite(f.point2)) throw std::invalid_argument(what + ": points must be finite");
    if ((f.type == ForceType::hawser || f.type == ForceType::fender) && f.curve.empty())
      throw std::invalid_argument(what + ": needs a curve");
    if (f.type == ForceType::fender && !unit(f.normal)) throw std::invalid_argument(what + ": normal must be a unit vector");
    if (f.type == ForceType::tabulated &&
        (f.times.empty() || f.forces.size() != f.times.size() || (!f.moments.empty() && f.moments.size() != f.times.size())))
      throw std::invalid_argument(what + ": times, forces (and moments) must have one entry each per time");
    if (f.compliant && f.type != ForceType::spring) throw std::invalid_argument(what + ": only springs can be compliant rows");
    if (f.compliant && !(f.stiffness > 0.0)) throw std::invalid_argument(what + ": a compliant spring needs stiffness > 0");
  }
  for (const auto& e : elements) {
    if (!e) throw std::invalid_argument("a force element is null");
    e->validate(n);
  }
  std::vector<int> in_block(bodies.size(), 0);
  for (const auto& blk : mass_blocks) {
    const auto m = static_cast<Eigen::Index>(6 * blk.bodies.size());
    if (blk.bodies.empty() || blk.matrix.rows() != m || blk.matrix.cols() != m)
      throw std::invalid_argument("mass block: matrix must be 6N×6N for its N bodies");
    for (int b : blk.bodies) {
      if (b < 0 || b >= n) throw std::invalid_argument("mass block: body index out of range");
      if (in_block[static_cast<std::size_t>(b)]++) throw std::invalid_argument("mass block: a body appears in two blocks");
    }
    if (!blk.matrix.allFinite() || (blk.matrix - blk.matrix.transpose()).norm() > 1e-9 * blk.matrix.norm() ||
        Eigen::LLT<Eigen::MatrixXd>(blk.matrix).info() != Eigen::Success)
      throw std::invalid_argument("mass block: matrix must be symmetric positive definite");
  }
  std::vector<int> scheduled(bodies.size(), 0);
  for (const auto& ms : mass_schedules) {
    if (!ms) throw std::invalid_argument("a mass schedule is null");
    for (int b : ms->bodies()) {
      if (b < 0 || b >= n) throw std::invalid_argument("mass schedule '" + ms->name() + "': body index out of range");
      if (scheduled[static_cast<std::size_t>(b)]++)
        throw std::invalid_argument("mass schedule '" + ms->name() + "': body '" + bodies[static_cast<std::size_t>(b)].name +
                                    "' follows two schedules");
      if (!in_block[static_cast<std::size_t>(b)])
        throw std::invalid_argument("mass schedule '" + ms->name() + "': body '" + bodies[static_cast<std::size_t>(b)].name +
                                    "' is in no mass block (only the bodies of a block may change mass)");
    }
  }
}

}  // namespace abreast::mbd
