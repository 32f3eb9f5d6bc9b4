// See scenario_relative.hpp.
#include "io/scenario_relative.hpp"

#include <cmath>
#include <set>

#include "core/error.hpp"

namespace abreast::io {

namespace {

int body_named(const YamlReader& y, const mbd::Model& m, const YAML::Node& v, const std::string& ctx) {
  const std::string name = y.to_string(v, ctx);
  const int b = m.body_index(name);
  if (b < 0) {
    std::string names;
    for (const auto& body : m.bodies) names += (names.empty() ? "" : ", ") + body.name;
    throw InputError(y.where(v), "unknown body '" + name + "' in " + ctx, "a moving body: " + names);
  }
  return b;
}

// A point of body b in its axes about the COG: `key` global at t = 0 or `key_body`.
mbd::Vec3 body_point(const YamlReader& y, const mbd::Body& b, const YAML::Node& n, const std::string& key,
                     const std::string& ctx) {
  const YAML::Node g = y.optional(n, key), l = y.optional(n, key + "_body");
  if (g.IsDefined() == l.IsDefined())
    throw InputError(y.where(n), ctx + (g.IsDefined() ? " has both " : " has neither ") + key + " nor " + key + "_body",
                     "one of them (global at t = 0, or in the body's axes)");
  if (l.IsDefined()) return y.to_vector3(l, YamlReader::key_in(key + "_body", ctx));
  const mbd::Vec3 p = y.to_vector3(g, YamlReader::key_in(key, ctx));
  return b.orientation.toRotationMatrix().transpose() * (p - b.position);
}

}  // namespace

void parse_relative_motion(const YamlReader& y, Scenario& s) {
  const YAML::Node r = y.optional(y.root(), "relative_motion");
  if (!r.IsDefined()) return;
  const std::string ctx = "relative_motion";
  y.expect_map(r, ctx);
  y.check_keys(r, ctx, {"bodies", "gaps"});
  const YAML::Node bodies = y.required(r, "bodies", ctx);
  y.expect_sequence(bodies, YamlReader::key_in("bodies", ctx));
  if (bodies.size() != 2)
    throw InputError(y.where(bodies), "relative_motion.bodies has " + std::to_string(bodies.size()) + " entries",
                     "two body names [body1, body2]");
  RelativeMotion m;
  m.body1 = body_named(y, s.model, bodies[0], "relative_motion.bodies");
  m.body2 = body_named(y, s.model, bodies[1], "relative_motion.bodies");
  if (m.body1 == m.body2)
    throw InputError(y.where(bodies), "relative_motion.bodies names one body twice", "two different bodies");
  const mbd::Body& b1 = s.model.bodies[static_cast<std::size_t>(m.body1)];
  const mbd::Body& b2 = s.model.bodies[static_cast<std::size_t>(m.body2)];
  if (const YAML::Node gaps = y.optional(r, "gaps"); gaps.IsDefined()) {
    y.expect_sequence(gaps, "relative_motion.gaps");
    std::set<std::string> names;
    for (std::size_t i = 0; i < gaps.size(); ++i) {
      const YAML::Node g = gaps[i];
      const std::string c = "relative_motion.gaps[" + std::to_string(i) + "]";
      y.expect_map(g, c);
      y.check_keys(g, c, {"name", "point1", "point1_body", "point2", "point2_body", "direction"});
      GapStation st;
      st.name = y.required_string(g, "name", c);
      if (!names.insert(st.name).second)
        throw InputError(y.where(g["name"]), "gap name '" + st.name + "' used twice", "unique gap names");
      st.point1 = body_point(y, b1, g, "point1", c);
      st.point2 = body_point(y, b2, g, "point2", c);
      const mbd::Vec3 d = y.required_vector3(g, "direction", c);
      if (std::abs(d.norm() - 1.0) > 1e-6)
        throw InputError(y.where(g["direction"]), c + ".direction has length " + std::to_string(d.norm()),
                         "a unit vector");
      st.direction = b1.orientation.toRotationMatrix().transpose() * d;
      m.gaps.push_back(st);
    }
  }
  s.relative_motion = m;
}

}  // namespace abreast::io
