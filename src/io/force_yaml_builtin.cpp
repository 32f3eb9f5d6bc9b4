// Scenario-file parsers of the built-in force elements (mbd/forces.hpp): spring, hawser,
// fender, constant, tabulated. Each reads its keys (registered in force_yaml.cpp) into a
// plain-value mbd::ForceElement; the checks and messages are those of the former scenario
// parser.
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/force_yaml.hpp"

namespace abreast::io {

namespace {

using mbd::Vec3;

// body1/point1, body2/point2 and damping of a two-point element.
mbd::ForceElement two_point(const ForceYaml& e, mbd::ForceType type) {
  mbd::ForceElement f;
  f.type = type;
  f.name = e.name();
  f.body1 = e.body("body1");
  f.body2 = e.body("body2");
  e.distinct(f.body1, f.body2);
  const mbd::Anchor a1 = e.anchor(f.body1, "point1", true), a2 = e.anchor(f.body2, "point2", true);
  f.point1 = a1.point;
  f.point1_body = a1.body_axes;
  f.point2 = a2.point;
  f.point2_body = a2.body_axes;
  f.damping = e.non_negative("damping", 0.0, "c ≥ 0");
  return f;
}

double rest_length(const ForceYaml& e) {
  const double l = e.y.optional_double(e.node, "rest_length", e.ctx, mbd::kNaN);
  if (!std::isnan(l) && l < 0.0)
    throw InputError(e.y.where(e.node["rest_length"]), "key 'rest_length' in " + e.ctx + " is negative", "a length ≥ 0 m");
  return l;
}

// body/point of an applied load.
mbd::ForceElement applied(const ForceYaml& e, mbd::ForceType type) {
  mbd::ForceElement f;
  f.type = type;
  f.name = e.name();
  f.body1 = e.moving_body("body");
  const mbd::Anchor a = e.anchor(f.body1, "point", false);
  f.point1 = a.point;
  f.point1_body = a.body_axes;
  return f;
}

}  // namespace

void parse_spring(const ForceYaml& e) {
  mbd::ForceElement f = two_point(e, mbd::ForceType::spring);
  f.stiffness = e.y.required_double(e.node, "stiffness", e.ctx);
  if (f.stiffness < 0.0)
    throw InputError(e.y.where(e.node["stiffness"]), "key 'stiffness' in " + e.ctx + " is negative", "k ≥ 0 N/m");
  if (e.y.optional(e.node, "compliant").IsDefined())
    f.compliant = e.y.to_bool(e.node["compliant"], YamlReader::key_in("compliant", e.ctx));
  if (f.compliant && !(f.stiffness > 0.0))
    throw InputError(e.y.where(e.node["stiffness"]), "a compliant spring in " + e.ctx + " has zero stiffness", "k > 0");
  f.rest_length = rest_length(e);
  e.model.forces.push_back(f);
}

// A positive force key (pretension, preload), N; NaN when absent.
double positive_force(const ForceYaml& e, const char* key, const char* what) {
  const double v = e.y.optional_double(e.node, key, e.ctx, mbd::kNaN);
  if (!std::isnan(v) && !(v > 0.0))
    throw InputError(e.y.where(e.node[key]), "key '" + std::string(key) + "' in " + e.ctx + " is not positive", what);
  return v;
}

// The global position at t = 0 of a point given globally or in the body's axes.
Vec3 global_point(const mbd::Model& m, int body, const Vec3& p, bool body_axes) {
  if (body == mbd::kGround || !body_axes) return p;
  const mbd::Body& b = m.bodies[static_cast<std::size_t>(body)];
  return b.position + b.orientation.toRotationMatrix() * p;
}

void parse_hawser(const ForceYaml& e) {
  mbd::ForceElement f = two_point(e, mbd::ForceType::hawser);
  f.rest_length = rest_length(e);
  f.curve = e.curve();
  f.pretension = positive_force(e, "pretension", "a tension > 0 N at the initial geometry");
  if (!std::isnan(f.pretension) && !std::isnan(f.rest_length))
    throw InputError(e.y.where(e.node["pretension"]), e.ctx + " has both pretension and rest_length",
                     "one of them (the pretension sets the rest length)");
  if (!std::isnan(f.pretension)) {
    try {
      (void)f.curve.inverse(f.pretension);
    } catch (const std::invalid_argument& x) {
      throw InputError(e.y.where(e.node["pretension"]), "pretension of " + e.ctx + ": " + x.what(),
                       "a tension the curve reaches");
    }
  }
  e.model.forces.push_back(f);
}

void parse_fender(const ForceYaml& e) {
  mbd::ForceElement f = two_point(e, mbd::ForceType::fender);
  f.curve = e.curve();
  f.normal = e.unit("normal");
  f.preload = positive_force(e, "preload", "a reaction > 0 N at the initial geometry");
  // A fender whose point starts deeper in body1's plane than its curve was given for: a point
  // inside the hull (or a misplaced plane), refused rather than extrapolated.
  const Vec3 x1 = global_point(e.model, f.body1, f.point1, f.point1_body);
  const Vec3 x2 = global_point(e.model, f.body2, f.point2, f.point2_body);
  const Vec3 n = f.point1_body && f.body1 != mbd::kGround
                     ? Vec3(e.model.bodies[static_cast<std::size_t>(f.body1)].orientation.toRotationMatrix() * f.normal)
                     : f.normal;
  const double delta0 = -n.dot(x2 - x1);
  if (delta0 > f.curve.x_max())
    throw InputError(e.y.where(e.node), fmt::format("fender '{}' starts {:.4g} m deep (its point2 inside the hull of "
                                                    "body1's plane), beyond its curve's range {:.4g} m",
                                                    f.name, delta0, f.curve.x_max()),
                     "point2 outside the hull or within the curve's deflections at t = 0");
  if (!std::isnan(f.preload)) {
    try {
      (void)f.curve.inverse(f.preload);
    } catch (const std::invalid_argument& x) {
      throw InputError(e.y.where(e.node["preload"]), "preload of " + e.ctx + ": " + x.what(),
                       "a reaction the curve reaches");
    }
  }
  e.model.forces.push_back(f);
}

void parse_constant(const ForceYaml& e) {
  mbd::ForceElement f = applied(e, mbd::ForceType::constant);
  f.force = e.y.optional_vector3(e.node, "force", e.ctx, Vec3::Zero());
  f.moment = e.y.optional_vector3(e.node, "moment", e.ctx, Vec3::Zero());
  e.model.forces.push_back(f);
}

void parse_tabulated(const ForceYaml& e) {
  mbd::ForceElement f = applied(e, mbd::ForceType::tabulated);
  const YamlReader& y = e.y;
  const std::string& ctx = e.ctx;
  const YAML::Node t = y.required(e.node, "time", ctx);
  f.times = y.to_doubles(t, YamlReader::key_in("time", ctx));
  for (std::size_t k = 1; k < f.times.size(); ++k)
    if (!(f.times[k] > f.times[k - 1]))
      throw InputError(y.where(t), YamlReader::key_in("time", ctx) + " does not increase", "increasing times");
  const int nt = static_cast<int>(f.times.size());
  for (const auto& r : y.to_matrix(y.required(e.node, "force", ctx), YamlReader::key_in("force", ctx), 3))
    f.forces.emplace_back(r[0], r[1], r[2]);
  if (static_cast<int>(f.forces.size()) != nt)
    throw InputError(y.where(e.node["force"]),
                     YamlReader::key_in("force", ctx) + " has " + std::to_string(f.forces.size()) + " rows",
                     "one [Fx, Fy, Fz] per time");
  if (y.optional(e.node, "moment").IsDefined()) {
    for (const auto& r : y.to_matrix(e.node["moment"], YamlReader::key_in("moment", ctx), 3))
      f.moments.emplace_back(r[0], r[1], r[2]);
    if (static_cast<int>(f.moments.size()) != nt)
      throw InputError(y.where(e.node["moment"]),
                       YamlReader::key_in("moment", ctx) + " has " + std::to_string(f.moments.size()) + " rows",
                       "one [Mx, My, Mz] per time");
  }
  e.model.forces.push_back(f);
}

}  // namespace abreast::io
