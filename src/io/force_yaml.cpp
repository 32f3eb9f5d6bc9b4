// See force_yaml.hpp.
#include "io/force_yaml.hpp"

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"

namespace abreast::io {

namespace {
constexpr double kUnitTol = 1e-6;  // |axis| = 1 within this
}  // namespace

const std::vector<ForceTypeInfo>& force_types() {
  // The one list to extend when adding a force type (docs/multibody.md).
  static const std::vector<ForceTypeInfo> types = {
      {"spring", two_point_keys({"stiffness", "damping", "rest_length", "compliant"}), parse_spring},
      {"hawser", two_point_keys({"curve", "damping", "rest_length", "pretension", "mbl", "fatigue"}), parse_hawser},  // mbl, fatigue: io/scenario_fatigue.hpp
      {"fender", two_point_keys({"curve", "damping", "normal", "preload", "rated_reaction"}), parse_fender},  // rated_reaction: io/scenario_rated.hpp
      {"constant", {"body", "point", "point_body", "force", "moment"}, parse_constant},
      {"tabulated", {"body", "point", "point_body", "time", "force", "moment"}, parse_tabulated},
      {"linear", {"bodies", "stiffness", "damping"}, parse_linear},
  };
  return types;
}

std::vector<std::string> two_point_keys(std::vector<std::string> more) {
  std::vector<std::string> keys = {"body1", "point1", "point1_body", "body2", "point2", "point2_body"};
  keys.insert(keys.end(), more.begin(), more.end());
  return keys;
}

void parse_force(const YamlReader& y, mbd::Model& model, const YAML::Node& node, std::size_t i) {
  const std::string ctx = "forces[" + std::to_string(i) + "]";
  y.expect_map(node, ctx);
  const std::string type = y.required_string(node, "type", ctx);
  const auto& types = force_types();
  for (const ForceTypeInfo& t : types) {
    if (t.name != type) continue;
    std::vector<std::string> keys = {"name", "type"};
    keys.insert(keys.end(), t.keys.begin(), t.keys.end());
    y.check_keys(node, ctx, keys);
    const ForceYaml f{y, model, node, ctx, type, i};
    // Names identify an element in the outputs, the summary and checkpoints: one per element.
    const std::string name = f.name();
    bool taken = false;
    for (const auto& fe : model.forces) taken = taken || fe.name == name;
    for (const auto& e : model.elements) taken = taken || e->name() == name;
    if (taken)
      throw InputError(y.where(node["name"].IsDefined() ? node["name"] : node), "force name '" + name + "' in " + ctx + " is taken",
                       "unique force names");
    t.parse(f);
    return;
  }
  std::string names;
  for (std::size_t k = 0; k < types.size(); ++k)
    names += (k == 0 ? "" : (k + 1 == types.size() ? " or " : ", ")) + types[k].name;
  throw InputError(y.where(node["type"]), "unknown force type '" + type + "' in " + ctx, names);
}

std::string force_entry_name(const YamlReader& y, const YAML::Node& node, const std::string& type, std::size_t index) {
  const std::string ctx = "forces[" + std::to_string(index) + "]";
  return y.optional(node, "name").IsDefined() ? y.required_string(node, "name", ctx) : type + std::to_string(index);
}

std::string ForceYaml::name() const { return force_entry_name(y, node, type, index); }

int ForceYaml::body(const std::string& key) const {
  const YAML::Node v = y.required(node, key, ctx);
  const std::string name = y.to_string(v, YamlReader::key_in(key, ctx));
  const int b = model.body_index(name);
  if (b == -2) {
    std::string names = "ground";
    for (const auto& body : model.bodies) names += ", " + body.name;
    throw InputError(y.where(v), "unknown body '" + name + "' for " + YamlReader::key_in(key, ctx), "one of: " + names);
  }
  return b;
}

int ForceYaml::moving_body(const std::string& key) const {
  const int b = body(key);
  if (b == mbd::kGround)
    throw InputError(y.where(node[key]), "key '" + key + "' in " + ctx + " is the ground", "a moving body");
  return b;
}

mbd::Anchor ForceYaml::anchor(int b, const std::string& key, bool required) const {
  const std::string key_body = key + "_body";
  const YAML::Node g = y.optional(node, key), l = y.optional(node, key_body);
  if (g.IsDefined() && l.IsDefined())
    throw InputError(y.where(l), ctx + " has both " + key + " and " + key_body,
                     "one of them (global at t = 0, or in the body's axes)");
  mbd::Anchor a;
  a.body = b;
  if (l.IsDefined()) {
    a.point = y.to_vector3(l, YamlReader::key_in(key_body, ctx));
    a.body_axes = b != mbd::kGround;
    return a;
  }
  if (required && !g.IsDefined()) {
    y.required(node, key, ctx);  // throws: missing key
  }
  const mbd::Vec3 cog = b == mbd::kGround ? mbd::Vec3::Zero() : model.bodies[static_cast<std::size_t>(b)].position;
  a.point = y.optional_vector3(node, key, ctx, cog);
  return a;
}

mbd::Vec3 ForceYaml::unit(const std::string& key) const {
  const YAML::Node v = y.required(node, key, ctx);
  const mbd::Vec3 a = y.to_vector3(v, YamlReader::key_in(key, ctx));
  if (std::abs(a.norm() - 1.0) > kUnitTol)
    throw InputError(y.where(v), YamlReader::key_in(key, ctx) + " has length " + std::to_string(a.norm()),
                     "a unit vector");
  return a;
}

mbd::Curve ForceYaml::curve() const {
  const YAML::Node v = y.required(node, "curve", ctx);
  const auto rows = y.to_matrix(v, YamlReader::key_in("curve", ctx), 2);
  std::vector<std::pair<double, double>> pts;
  for (const auto& r : rows) pts.emplace_back(r[0], r[1]);
  try {
    return mbd::Curve(pts);
  } catch (const std::invalid_argument& e) {
    throw InputError(y.where(v), YamlReader::key_in("curve", ctx) + ": " + e.what(),
                     "at least two [x, y] points with increasing x");
  }
}

double ForceYaml::non_negative(const std::string& key, double fallback, const std::string& units) const {
  const double v = y.optional_double(node, key, ctx, fallback);
  if (v < 0.0) throw InputError(y.where(node[key]), "key '" + key + "' in " + ctx + " is negative", units);
  return v;
}

void ForceYaml::distinct(int body1, int body2) const {
  if (body1 == body2)
    throw InputError(y.where(node["body2"]), "body1 and body2 of " + ctx + " are the same", "two different bodies");
}

}  // namespace abreast::io
