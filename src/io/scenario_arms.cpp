// See scenario_arms.hpp.
#include "io/scenario_arms.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"

namespace abreast::io {
namespace {

constexpr double kDeg = M_PI / 180.0;

const std::vector<std::string> kArmKeys = {"name",          "base",       "manifold",        "riser_height",
                                           "inboard_length", "outboard_length", "riser_mass", "inboard_mass",
                                           "outboard_mass", "counterweight", "pipe_radius", "envelope"};

// One arm's keys: its own map first, then the section's.
struct ArmKeys {
  const YamlReader& y;
  YAML::Node arm;      // undefined for arms made by `count`
  YAML::Node section;
  std::string ctx;     // "loading_arms.arms[1]" or "loading_arms"

  YAML::Node find(const std::string& key) const {
    if (arm.IsDefined()) {
      const YAML::Node n = y.optional(arm, key);
      if (n.IsDefined()) return n;
    }
    return y.optional(section, key);
  }
  std::string where_of(const std::string& key) const { return YamlReader::key_in(key, ctx); }
  YAML::Node required(const std::string& key) const {
    const YAML::Node n = find(key);
    if (!n.IsDefined()) return y.required(arm.IsDefined() ? arm : section, key, ctx);  // throws "missing key"
    return n;
  }
  double positive(const std::string& key, const char* unit) const {
    const YAML::Node n = required(key);
    const double v = y.to_double(n, where_of(key));
    if (!(v > 0.0)) throw InputError(y.where(n), where_of(key) + " is not positive", fmt::format("{} > 0", unit));
    return v;
  }
};

std::array<mbd::AngleLimits, mbd::kArmAngles> envelope(const YamlReader& y, const YAML::Node& n, const std::string& ctx) {
  auto limits = mbd::default_arm_envelope();
  if (!n.IsDefined()) return limits;
  y.check_keys(n, ctx, {"slew_deg", "inboard_deg", "outboard_deg"});
  const char* keys[mbd::kArmAngles] = {"slew_deg", "inboard_deg", "outboard_deg"};
  for (int a = 0; a < mbd::kArmAngles; ++a) {
    const YAML::Node e = y.optional(n, keys[a]);
    if (!e.IsDefined()) continue;
    const std::string ectx = ctx + "." + keys[a];
    y.check_keys(e, ectx, {"alarm", "disconnect"});
    mbd::AngleLimits& l = limits[static_cast<std::size_t>(a)];
    const auto band = [&](const char* key, double& lo, double& hi) {
      const YAML::Node b = y.optional(e, key);
      if (!b.IsDefined()) return;
      const auto v = y.to_doubles(b, YamlReader::key_in(key, ectx), 2);
      if (!(v[0] < v[1]))
        throw InputError(y.where(b), YamlReader::key_in(key, ectx) + fmt::format(" is [{}, {}]", v[0], v[1]),
                         "[lo, hi] with lo < hi, degrees");
      lo = v[0] * kDeg;
      hi = v[1] * kDeg;
    };
    band("alarm", l.alarm_lo, l.alarm_hi);
    band("disconnect", l.disconnect_lo, l.disconnect_hi);
    if (!(l.disconnect_lo <= l.alarm_lo && l.alarm_hi <= l.disconnect_hi))
      throw InputError(y.where(e),
                       fmt::format("{}: alarm [{:.6g}, {:.6g}] is not inside disconnect [{:.6g}, {:.6g}]", ectx,
                                   l.alarm_lo / kDeg, l.alarm_hi / kDeg, l.disconnect_lo / kDeg, l.disconnect_hi / kDeg),
                       "the alarm band within the disconnection band, degrees");
  }
  return limits;
}

// `{body: NAME, point: [x, y, z]}` → (body index, point in its axes).
std::pair<int, mbd::Vec3> attachment(const YamlReader& y, const mbd::Model& model, const YAML::Node& n,
                                     const std::string& ctx) {
  y.check_keys(n, ctx, {"body", "point"});
  const YAML::Node b = y.required(n, "body", ctx);
  const std::string name = y.to_string(b, YamlReader::key_in("body", ctx));
  const int index = model.body_index(name);
  if (index == -2) {
    std::string names = "ground";
    for (const auto& body : model.bodies) names += ", " + body.name;
    throw InputError(y.where(b), "unknown body '" + name + "' for " + YamlReader::key_in("body", ctx), "one of: " + names);
  }
  return {index, y.required_vector3(n, "point", ctx)};
}

}  // namespace

std::shared_ptr<ArmsScenario> parse_loading_arms(const YamlReader& y, Scenario& s) {
  const YAML::Node sec = y.optional(y.root(), "loading_arms");
  if (!sec.IsDefined()) return nullptr;
  const std::string sctx = "loading_arms";
  y.expect_map(sec, sctx);
  std::vector<std::string> keys = kArmKeys;
  keys.insert(keys.end(), {"count", "spacing", "arms"});
  y.check_keys(sec, sctx, keys);
  if (y.optional(sec, "name").IsDefined())
    throw InputError(y.where(sec["name"]), "key 'name' in loading_arms outside 'arms'",
                     "names in the 'arms' list (default arm1, arm2, …)");
  const YAML::Node list = y.optional(sec, "arms");
  if (list.IsDefined()) y.expect_sequence(list, "loading_arms.arms");
  int count = list.IsDefined() ? static_cast<int>(list.size()) : 0;
  if (const YAML::Node c = y.optional(sec, "count"); c.IsDefined()) {
    const double v = y.to_double(c, "key 'count' in loading_arms");
    if (!(v >= 1 && v <= 100 && v == std::floor(v)) || (list.IsDefined() && static_cast<int>(v) != count))
      throw InputError(y.where(c), fmt::format("key 'count' in loading_arms is {}", v),
                       list.IsDefined() ? fmt::format("the number of entries of 'arms' ({})", count)
                                        : std::string("a whole number 1 … 100"));
    count = static_cast<int>(v);
  }
  if (count == 0 && list.IsDefined())
    throw InputError(y.where(list), "loading_arms.arms is empty", "one map per arm, or no 'arms' key for one arm");
  if (count == 0) count = 1;  // the section's keys make one arm
  const mbd::Vec3 spacing = y.optional_vector3(sec, "spacing", sctx, mbd::Vec3::Zero());

  auto out = std::make_shared<ArmsScenario>();
  std::set<std::string> names;
  for (int k = 0; k < count; ++k) {
    ArmKeys a{y, list.IsDefined() ? list[static_cast<std::size_t>(k)] : YAML::Node(YAML::NodeType::Undefined), sec,
              list.IsDefined() ? fmt::format("loading_arms.arms[{}]", k) : sctx};
    if (a.arm.IsDefined()) {
      y.expect_map(a.arm, a.ctx);
      y.check_keys(a.arm, a.ctx, kArmKeys);
    }
    const YAML::Node here = a.arm.IsDefined() ? a.arm : sec;
    mbd::LoadingArmSpec spec;
    const YAML::Node nm = a.arm.IsDefined() ? y.optional(a.arm, "name") : YAML::Node(YAML::NodeType::Undefined);
    spec.name = nm.IsDefined() ? y.to_string(nm, a.where_of("name")) : fmt::format("arm{}", k + 1);
    if (!names.insert(spec.name).second)
      throw InputError(y.where(nm.IsDefined() ? nm : here), "arm name '" + spec.name + "' in " + a.ctx + " is taken",
                       "unique arm names");
    for (const char* suffix : {"_riser", "_inboard", "_outboard"})
      if (s.model.body_index(spec.name + suffix) != -2)
        throw InputError(y.where(nm.IsDefined() ? nm : here),
                         "arm '" + spec.name + "' would make body '" + spec.name + suffix + "', which exists",
                         "an arm name whose bodies NAME_riser, NAME_inboard, NAME_outboard are new");
    const auto base = attachment(y, s.model, a.required("base"), YamlReader::key_in("base", a.ctx));
    const auto manifold = attachment(y, s.model, a.required("manifold"), YamlReader::key_in("manifold", a.ctx));
    const mbd::Vec3 offset = static_cast<double>(k) * spacing;
    spec.base_body = base.first;
    spec.base_point = base.second + offset;
    spec.manifold_body = manifold.first;
    spec.manifold_point = manifold.second + offset;
    spec.riser_height = a.positive("riser_height", "m");
    spec.inboard_length = a.positive("inboard_length", "m");
    spec.outboard_length = a.positive("outboard_length", "m");
    spec.riser_mass = a.positive("riser_mass", "kg");
    spec.inboard_mass = a.positive("inboard_mass", "kg");
    spec.outboard_mass = a.positive("outboard_mass", "kg");
    if (const YAML::Node cw = a.find("counterweight"); cw.IsDefined()) {
      const std::string cctx = a.where_of("counterweight");
      y.check_keys(cw, cctx, {"mass", "distance"});
      spec.counterweight_mass = y.required_double(cw, "mass", cctx);
      spec.counterweight_distance = y.required_double(cw, "distance", cctx);
      if (!(spec.counterweight_mass >= 0.0) || !(spec.counterweight_distance >= 0.0))
        throw InputError(y.where(cw), cctx + " has a negative mass or distance", "mass ≥ 0 kg, distance ≥ 0 m");
    }
    if (const YAML::Node r = a.find("pipe_radius"); r.IsDefined()) spec.pipe_radius = a.positive("pipe_radius", "m");
    spec.envelope = envelope(y, a.find("envelope"), a.where_of("envelope"));

    const auto pose = [&](int b) {
      mbd::Pose p;
      if (b == mbd::kGround) return p;
      p.c = s.model.bodies[static_cast<std::size_t>(b)].position;
      p.R = s.model.bodies[static_cast<std::size_t>(b)].orientation.toRotationMatrix();
      return p;
    };
    const mbd::ArmConfiguration c = mbd::solve_arm(spec, pose(spec.base_body), pose(spec.manifold_body));
    const auto reach = mbd::arm_reach(spec);
    if (!c.reachable && !(c.distance > reach[0] && c.distance < reach[1]))
      throw InputError(y.where(here),
                       fmt::format("arm '{}' cannot reach its manifold: distance {:.1f} m, reach {:.1f}–{:.1f} m",
                                   spec.name, c.distance, reach[0], reach[1]),
                       "a manifold point between |inboard_length − outboard_length| and inboard_length + "
                       "outboard_length from the inboard hinge (riser_height above the base point)");
    if (!c.reachable)
      throw InputError(y.where(here),
                       fmt::format("arm '{}' has its manifold straight above its slew axis ({:.3g} m off it)", spec.name,
                                   c.horizontal),
                       "a manifold point off the base body's z axis through the base point");
    for (int i = 0; i < mbd::kArmAngles; ++i) {
      const mbd::AngleLimits& l = spec.envelope[static_cast<std::size_t>(i)];
      const double v = c.angles[static_cast<std::size_t>(i)];
      if (v < l.disconnect_lo || v > l.disconnect_hi)
        throw InputError(y.where(here),
                         fmt::format("arm '{}' starts outside its disconnection envelope: {} angle {:.1f}° at t = 0",
                                     spec.name, mbd::arm_angle_name(i), v / kDeg),
                         fmt::format("within [{:.6g}, {:.6g}]° (envelope.{}_deg.disconnect)", l.disconnect_lo / kDeg,
                                     l.disconnect_hi / kDeg, mbd::arm_angle_name(i)));
    }
    out->arms.push_back(mbd::add_loading_arm(s.model, spec));
  }
  return out;
}

}  // namespace abreast::io
