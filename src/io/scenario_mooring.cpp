// See scenario_mooring.hpp.
#include "io/scenario_mooring.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "mooring/catenary.hpp"
#include "mooring/line.hpp"

namespace abreast::io {
namespace {

using mbd::Vec3;
constexpr double kUnitTol = 1e-6;         // |normal| = 1 within this
constexpr double kEnvironmentTol = 1e-9;  // relative: environment.g equal to −gravity.z
const char* const kLineKeys[] = {"line_types", "seabed", "current", "line_settle"};

std::string item(const std::string& list, std::size_t i) { return list + "[" + std::to_string(i) + "]"; }

/// "what (expected X)" or "what (note; expected X)" → {what [+ " (note)"], X}; a message
/// without such a final group → {message, fallback}. The physics' std::invalid_argument
/// messages (mooring/line.cpp, mooring/catenary.cpp) end that way.
std::pair<std::string, std::string> split_expected(const std::string& msg, const std::string& fallback) {
  if (msg.empty() || msg.back() != ')') return {msg, fallback};
  int depth = 0;
  std::size_t open = std::string::npos;
  for (std::size_t i = msg.size(); i-- > 0;) {
    if (msg[i] == ')') ++depth;
    if (msg[i] == '(' && --depth == 0) {
      open = i;
      break;
    }
  }
  if (open == std::string::npos) return {msg, fallback};
  const std::string inner = msg.substr(open + 1, msg.size() - open - 2);
  std::size_t e = inner.find("expected ");
  while (e != std::string::npos && e != 0 && inner.compare(e - 2, 2, "; ") != 0) e = inner.find("expected ", e + 1);
  if (e == std::string::npos) return {msg, fallback};
  std::string head = msg.substr(0, open);
  while (!head.empty() && head.back() == ' ') head.pop_back();
  if (e > 0) head += " (" + inner.substr(0, e - 2) + ")";
  return {head, inner.substr(e + 9)};
}

constexpr int kMaxElements = 100000;          // per segment: far beyond any line's need
constexpr double kMaxSettleSteps = 1e7;       // line_settle.max_time / time_step

/// A whole number in [lo, hi] under `key`.
int whole(const YamlReader& y, const YAML::Node& v, const std::string& what, int lo, int hi) {
  const double x = y.to_double(v, what);
  if (!(x >= lo && x == std::round(x) && x <= hi))
    throw InputError(y.where(v), fmt::format("{} is {}", what, x), fmt::format("a whole number {} … {}", lo, hi));
  return static_cast<int>(x);
}

/// An optional double under `key` that must satisfy `ok`, with `expected` in the message.
double checked(const YamlReader& y, const YAML::Node& map, const std::string& key, const std::string& ctx,
               double fallback, bool (*ok)(double), const std::string& expected, bool allow_inf = false) {
  const YAML::Node v = y.optional(map, key);
  if (!v.IsDefined() || v.IsNull()) return fallback;
  const double x = y.to_double(v, YamlReader::key_in(key, ctx), allow_inf);
  if (!ok(x)) throw InputError(y.where(v), fmt::format("{} is {}", YamlReader::key_in(key, ctx), x), expected);
  return x;
}
double required_checked(const YamlReader& y, const YAML::Node& map, const std::string& key, const std::string& ctx,
                        bool (*ok)(double), const std::string& expected) {
  y.required(map, key, ctx);
  return checked(y, map, key, ctx, 0.0, ok, expected);
}
bool positive(double x) { return x > 0.0; }
bool non_negative(double x) { return x >= 0.0; }

/// A relaxation or damping time τ of a compliant row must be 0 (the stepper's relaxation) or
/// more than h/8: SPOOK is stable for τ/h > 1/8 only (as simulation.relaxation_steps).
void check_row_time(const YamlReader& y, const YAML::Node& at, const std::string& what, double tau, double h) {
  if (tau == 0.0 || tau > 0.125 * h) return;
  throw InputError(y.where(at), fmt::format("{} gives a damping time of {} s", what, tau),
                   fmt::format("0 or more than 1/8 of the time step, {:.6g} s (SPOOK stability)", 0.125 * h));
}

std::map<std::string, mooring::LineType> line_types(const YamlReader& y, double h) {
  std::map<std::string, mooring::LineType> types;
  const YAML::Node list = y.optional(y.root(), "line_types");
  if (!list.IsDefined() || list.IsNull()) return types;
  y.expect_sequence(list, "line_types");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string ctx = item("line_types", i);
    y.check_keys(n, ctx, {"name", "diameter", "mass_per_length", "EA", "EI", "Cd", "Ca", "Cd_axial", "Ca_axial", "mbl",
                          "damping_time", "fatigue"});  // fatigue: io/scenario_fatigue.hpp
    mooring::LineType t;
    t.name = y.required_string(n, "name", ctx);
    if (types.count(t.name))
      throw InputError(y.where(n["name"]), "line type name '" + t.name + "' in " + ctx + " is taken", "unique names");
    t.diameter = required_checked(y, n, "diameter", ctx, non_negative, "a diameter ≥ 0 m (drag, added mass, buoyancy)");
    t.mass_per_length = required_checked(y, n, "mass_per_length", ctx, positive, "a mass per length > 0 kg/m, in air");
    t.EA = required_checked(y, n, "EA", ctx, positive, "an axial stiffness EA > 0 N");
    t.EI = checked(y, n, "EI", ctx, 0.0, non_negative, "a bending stiffness EI ≥ 0 N m² (0: none)");
    const std::string coefficient = "a coefficient ≥ 0";
    t.Cd = checked(y, n, "Cd", ctx, 0.0, non_negative, coefficient);
    t.Ca = checked(y, n, "Ca", ctx, 0.0, non_negative, coefficient);
    t.Cd_axial = checked(y, n, "Cd_axial", ctx, 0.0, non_negative, coefficient);
    t.Ca_axial = checked(y, n, "Ca_axial", ctx, 0.0, non_negative, coefficient);
    t.mbl = checked(y, n, "mbl", ctx, mooring::kNaN, positive, "a minimum breaking load > 0 N (or leave it out)");
    t.damping_time = checked(y, n, "damping_time", ctx, 0.0, non_negative,
                             "a structural damping time c/EA ≥ 0 s (0: the stepper's relaxation)");
    if (t.damping_time > 0.0) check_row_time(y, n["damping_time"], YamlReader::key_in("damping_time", ctx), t.damping_time, h);
    types.emplace(t.name, t);
  }
  return types;
}

mooring::Seabed seabed(const YamlReader& y, const LineWater& w, double h) {
  mooring::Seabed bed;
  const YAML::Node n = y.optional(y.root(), "seabed");
  if (!std::isfinite(w.depth)) {
    if (n.IsDefined())
      throw InputError(y.where(n), "key 'seabed' with an infinite water depth",
                       "a finite environment.depth (the seabed is the plane z = -depth) or no seabed key");
    bed.present = false;
    return bed;
  }
  bed.present = true;
  bed.point = Vec3(0.0, 0.0, -w.depth);
  if (!n.IsDefined() || n.IsNull()) return bed;
  const std::string ctx = "seabed";
  y.check_keys(n, ctx, {"stiffness", "damping", "friction", "friction_axial", "slip_speed", "normal"});
  bed.stiffness = checked(y, n, "stiffness", ctx, bed.stiffness, positive, "a stiffness > 0 Pa/m per unit contact area");
  bed.damping = checked(y, n, "damping", ctx, bed.damping, non_negative, "a damping ≥ 0 Pa s/m per unit contact area");
  bed.friction = checked(y, n, "friction", ctx, bed.friction, non_negative, "a Coulomb coefficient ≥ 0");
  bed.friction_axial = checked(y, n, "friction_axial", ctx, bed.friction_axial, non_negative, "a Coulomb coefficient ≥ 0");
  bed.slip_speed = checked(y, n, "slip_speed", ctx, bed.slip_speed, positive, "a slip speed > 0 m/s");
  if (bed.damping > 0.0)
    check_row_time(y, n["damping"], "key 'damping' in seabed (over its stiffness)", bed.damping / bed.stiffness, h);
  if (const YAML::Node v = y.optional(n, "normal"); v.IsDefined()) {
    const Vec3 a = y.to_vector3(v, YamlReader::key_in("normal", ctx));
    if (std::abs(a.norm() - 1.0) > kUnitTol || !(a.z() > 0.0))
      throw InputError(y.where(v), fmt::format("key 'normal' in seabed is [{}, {}, {}]", a.x(), a.y(), a.z()),
                       "an upward unit vector (z > 0)");
    bed.normal = a.normalized();
  }
  return bed;
}

mooring::Current current(const YamlReader& y) {
  mooring::Current c;
  const YAML::Node n = y.optional(y.root(), "current");
  if (!n.IsDefined() || n.IsNull()) return c;
  const auto velocity = [](double speed, double direction_deg) {
    const double d = direction_deg * std::numbers::pi / 180.0;
    return Vec3(speed * std::cos(d), speed * std::sin(d), 0.0);
  };
  if (n.IsMap()) {
    y.check_keys(n, "current", {"speed", "direction_deg"});
    const double speed = required_checked(y, n, "speed", "current", non_negative, "a speed ≥ 0 m/s");
    c.z = {0.0};
    c.velocity = {velocity(speed, y.required_double(n, "direction_deg", "current"))};
    return c;
  }
  if (!n.IsSequence())
    throw InputError(y.where(n), "key 'current' is neither a map nor a list",
                     "{speed, direction_deg} or a profile [[z, speed, direction_deg], ...]");
  const auto rows = y.to_matrix(n, "key 'current'", 3);
  if (rows.empty()) throw InputError(y.where(n), "key 'current' is an empty profile", "rows [z, speed, direction_deg]");
  std::vector<std::size_t> order(rows.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rows[a][0] < rows[b][0]; });
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto& r = rows[order[k]];
    if (!(r[1] >= 0.0))
      throw InputError(y.where(n[order[k]]), fmt::format("current[{}] has speed {}", order[k], r[1]), "a speed ≥ 0 m/s");
    if (k > 0 && r[0] == c.z.back())
      throw InputError(y.where(n[order[k]]), fmt::format("current[{}] repeats z = {}", order[k], r[0]),
                       "one row per depth");
    c.z.push_back(r[0]);
    c.velocity.push_back(velocity(r[1], r[2]));
  }
  return c;
}

/// A model body by name (kGround for "ground").
int body_of(const YamlReader& y, const mbd::Model& model, const YAML::Node& map, const std::string& ctx) {
  const YAML::Node v = y.required(map, "body", ctx);
  const std::string name = y.to_string(v, YamlReader::key_in("body", ctx));
  const int b = model.body_index(name);
  if (b == -2) {
    std::string names = "ground";
    for (const auto& body : model.bodies) names += ", " + body.name;
    throw InputError(y.where(v), "unknown body '" + name + "' for " + YamlReader::key_in("body", ctx), "one of: " + names);
  }
  return b;
}

void fairlead(const YamlReader& y, const mbd::Model& model, const YAML::Node& n, const std::string& ctx,
              mooring::LineSpec& spec) {
  y.check_keys(n, ctx, {"body", "point", "point_body", "motion"});
  spec.fairlead.body = body_of(y, model, n, ctx);
  const YAML::Node g = y.optional(n, "point"), l = y.optional(n, "point_body");
  if (spec.fairlead.body == mbd::kGround && l.IsDefined())
    throw InputError(y.where(l), "key 'point_body' in " + ctx + " on the ground", "point (global) for a ground fairlead");
  if (g.IsDefined() && l.IsDefined())
    throw InputError(y.where(l), ctx + " has both point and point_body",
                     "one fairlead point (global at t = 0, or in the body's axes about its COG)");
  if (l.IsDefined()) {
    spec.fairlead.point = y.to_vector3(l, YamlReader::key_in("point_body", ctx));
    spec.fairlead.body_axes = true;
  } else {
    spec.fairlead.point = y.required_vector3(n, "point", ctx);
  }
  const YAML::Node m = y.optional(n, "motion");
  if (!m.IsDefined() || m.IsNull()) return;
  const std::string mctx = ctx + ".motion";
  if (spec.fairlead.body != mbd::kGround)
    throw InputError(y.where(m), "key 'motion' in " + ctx + " on a body", "a driven fairlead on the ground (body: ground)");
  y.check_keys(m, mctx, {"amplitude", "period", "velocity"});
  spec.fairlead_amplitude = y.optional_vector3(m, "amplitude", mctx, Vec3::Zero());
  spec.fairlead_velocity = y.optional_vector3(m, "velocity", mctx, Vec3::Zero());
  if (y.optional(m, "amplitude").IsDefined())
    spec.fairlead_period = required_checked(y, m, "period", mctx, positive, "a period > 0 s");
  else if (y.optional(m, "period").IsDefined())
    throw InputError(y.where(m["period"]), "key 'period' in " + mctx + " without amplitude", "amplitude: [ax, ay, az] too");
}

void segments(const YamlReader& y, const std::map<std::string, mooring::LineType>& types, const YAML::Node& n,
              const std::string& ctx, mooring::LineSpec& spec) {
  const YAML::Node list = y.required(n, "segments", ctx);
  const std::string lctx = ctx + ".segments";
  y.expect_sequence(list, lctx);
  if (list.size() == 0) throw InputError(y.where(list), lctx + " is empty", "at least one segment {type, length, elements}");
  for (std::size_t k = 0; k < list.size(); ++k) {
    const YAML::Node s = list[k];
    const std::string sctx = item(lctx, k);
    y.check_keys(s, sctx, {"type", "length", "elements"});
    const YAML::Node tn = y.required(s, "type", sctx);
    const std::string type = y.to_string(tn, YamlReader::key_in("type", sctx));
    const auto it = types.find(type);
    if (it == types.end()) {
      std::string names;
      for (const auto& [name, t] : types) names += (names.empty() ? "" : ", ") + name;
      throw InputError(y.where(tn), "unknown line type '" + type + "' in " + sctx,
                       names.empty() ? std::string("a type of line_types (there are none)") : "one of line_types: " + names);
    }
    mooring::Segment seg;
    seg.type = it->second;
    seg.length = required_checked(y, s, "length", sctx, positive, "an unstretched length > 0 m");
    if (const YAML::Node e = y.optional(s, "elements"); e.IsDefined())
      seg.elements = whole(y, e, YamlReader::key_in("elements", sctx), 1, kMaxElements);
    spec.segments.push_back(seg);
  }
}

void clumps(const YamlReader& y, const YAML::Node& n, const std::string& ctx, mooring::LineSpec& spec) {
  const YAML::Node list = y.optional(n, "clumps");
  if (!list.IsDefined() || list.IsNull()) return;
  const std::string lctx = ctx + ".clumps";
  y.expect_sequence(list, lctx);
  // Arc length of every node from the anchor (unstretched).
  std::vector<double> arc = {0.0};
  for (const auto& s : spec.segments)
    for (int e = 0; e < s.elements; ++e) arc.push_back(arc.back() + s.length / s.elements);
  const int nodes = static_cast<int>(arc.size());
  for (std::size_t k = 0; k < list.size(); ++k) {
    const YAML::Node c = list[k];
    const std::string cctx = item(lctx, k);
    y.check_keys(c, cctx, {"node", "arc_length", "mass", "submerged_weight"});
    mooring::Clump clump;
    const YAML::Node nn = y.optional(c, "node"), an = y.optional(c, "arc_length");
    if (nn.IsDefined() == an.IsDefined())
      throw InputError(y.where(c), cctx + (nn.IsDefined() ? " has both node and arc_length" : " has neither node nor arc_length"),
                       "one of node (0 at the anchor) or arc_length (m from the anchor)");
    if (nn.IsDefined()) {
      clump.node = whole(y, nn, YamlReader::key_in("node", cctx), 0, nodes - 1);
    } else {
      const double s = y.to_double(an, YamlReader::key_in("arc_length", cctx));
      if (!(s >= 0.0 && s <= arc.back()))
        throw InputError(y.where(an), fmt::format("{} is {} m", YamlReader::key_in("arc_length", cctx), s),
                         fmt::format("0 … {} m (the unstretched length)", arc.back()));
      // The nearest node (the clump sits on a node).
      const auto it = std::lower_bound(arc.begin(), arc.end(), s);
      std::size_t i = static_cast<std::size_t>(it - arc.begin());
      if (i > 0 && (i == arc.size() || s - arc[i - 1] <= arc[i] - s)) --i;
      clump.node = static_cast<int>(i);
    }
    clump.mass = required_checked(y, c, "mass", cctx, non_negative, "a mass ≥ 0 kg (its added mass included)");
    clump.submerged_weight = y.required_double(c, "submerged_weight", cctx);
    spec.clumps.push_back(clump);
  }
}

/// The state of the model's bodies at t = 0 (for MooringLine::setup).
struct InitialState {
  std::vector<mbd::Pose> poses;
  std::vector<mbd::BodyState> bodies;
  explicit InitialState(const mbd::Model& model) {
    for (const auto& b : model.bodies) {
      mbd::Pose p;
      p.c = b.position;
      p.R = b.orientation.toRotationMatrix();
      poses.push_back(p);
      mbd::BodyState s;
      s.position = b.position;
      s.orientation = b.orientation;
      s.velocity = b.velocity;
      s.angular_velocity = b.angular_velocity;
      bodies.push_back(s);
    }
  }
  mbd::ForceState state() const { return mbd::ForceState(0.0, poses, bodies); }
};

void settle_options(const YamlReader& y, double time_step, MooringScenario& m) {
  m.settle_time_step = time_step;
  const YAML::Node n = y.optional(y.root(), "line_settle");
  const auto check_steps = [&](const YAML::Node& at) {
    if (m.settle && !(m.settle_max_time / m.settle_time_step <= kMaxSettleSteps))
      throw InputError(y.where(at), fmt::format("line_settle asks for {:.3g} steps (max_time {} s / time_step {} s)",
                                                m.settle_max_time / m.settle_time_step, m.settle_max_time,
                                                m.settle_time_step),
                       fmt::format("at most {:g} settle steps (line_settle: {{time_step, max_time}})", kMaxSettleSteps));
  };
  if (!n.IsDefined() || n.IsNull() || n.IsScalar()) {
    if (n.IsDefined() && n.IsScalar()) m.settle = y.to_bool(n, "key 'line_settle'");
    check_steps(n.IsDefined() && !n.IsNull() ? n : y.root()["simulation"]["time_step"]);
    return;
  }
  const std::string ctx = "line_settle";
  y.check_keys(n, ctx, {"time_step", "max_time", "speed_tolerance"});
  m.settle_time_step = checked(y, n, "time_step", ctx, m.settle_time_step, positive, "a time step > 0 s");
  m.settle_max_time = checked(y, n, "max_time", ctx, m.settle_max_time, positive, "a time > 0 s");
  m.settle_speed_tolerance =
      checked(y, n, "speed_tolerance", ctx, m.settle_speed_tolerance, positive, "a node speed > 0 m/s");
  check_steps(n);
}

// Bodies' `hull_box: {min, max}` (body axes about the COG, added for the reference job): the
// boxes a line's catenary may not pass through below the waterline.
struct HullBox {
  int body = 0;
  Vec3 lo, hi;
};

std::vector<HullBox> hull_boxes(const YamlReader& y, const mbd::Model& model) {
  std::vector<HullBox> out;
  const YAML::Node list = y.optional(y.root(), "bodies");
  if (!list.IsDefined() || !list.IsSequence()) return out;
  for (std::size_t i = 0; i < list.size() && i < model.bodies.size(); ++i) {
    const YAML::Node h = y.optional(list[i], "hull_box");
    if (!h.IsDefined()) continue;
    const std::string ctx = item("bodies", i) + ".hull_box";
    y.expect_map(h, ctx);
    y.check_keys(h, ctx, {"min", "max"});
    HullBox b{static_cast<int>(i), y.required_vector3(h, "min", ctx), y.required_vector3(h, "max", ctx)};
    if (!(b.lo.array() < b.hi.array()).all())
      throw InputError(y.where(h), ctx + ": min is not below max in every axis", "min < max (body axes about the COG)");
    out.push_back(b);
  }
  return out;
}

// A line whose elastic catenary from anchor to fairlead (at t = 0, 200 points) passes through
// a hull box below the waterline (z < 0), deeper than 1 % of the box's smallest side (the
// fairlead itself is on the hull's surface), is refused at its `lines` entry.
void refuse_hull_crossing(const YamlReader& y, const mbd::Model& model, const std::vector<HullBox>& boxes,
                          const mooring::LineSpec& spec, const mbd::ForceState& s0, const YAML::Node& n) {
  if (boxes.empty()) return;
  std::vector<Vec3> r, dr;
  try {
    mooring::catenary_nodes(mooring::equivalent_catenary(spec), spec.anchor, s0.global(spec.fairlead), 200, r, dr);
  } catch (const std::invalid_argument&) {
    return;  // no catenary shape: the set-up's own checks say why
  }
  for (const HullBox& b : boxes) {
    const mbd::Body& body = model.bodies[static_cast<std::size_t>(b.body)];
    const mbd::Mat3 R = body.orientation.toRotationMatrix();
    const double margin = 0.01 * (b.hi - b.lo).minCoeff();
    for (const Vec3& p : r) {
      if (!(p.z() < 0.0)) continue;
      const Vec3 q = R.transpose() * (p - body.position);
      if (((q - b.lo).array() > margin).all() && ((b.hi - q).array() > margin).all())
        throw InputError(y.where(n), fmt::format("line '{}' passes through the hull of '{}' (its catenary from the anchor "
                                                 "to the fairlead is inside the hull_box at [{:.1f}, {:.1f}, {:.1f}])",
                                                 spec.name, body.name, p.x(), p.y(), p.z()),
                         "an anchor on a bearing clear of the hulls");
    }
  }
}

}  // namespace


bool has_lines(const YamlReader& y) {
  const YAML::Node n = y.optional(y.root(), "lines");
  return n.IsDefined() && !n.IsNull() && !(n.IsSequence() && n.size() == 0);
}

void refuse_line_keys(const YamlReader& y) {
  for (const char* key : kLineKeys) {
    const YAML::Node n = y.optional(y.root(), key);
    if (n.IsDefined())
      throw InputError(y.where(n), std::string("key '") + key + "' without lines",
                       "a 'lines' list of mooring lines that use it");
  }
}

LineWater line_water(const YamlReader& y, const FloatingScenario* floating, const mbd::Model& model) {
  LineWater w;
  const Vec3 gravity = model.gravity;
  if (gravity.x() != 0.0 || gravity.y() != 0.0 || !(gravity.z() <= 0.0)) {
    const YAML::Node sim = y.root()["simulation"];
    throw InputError(y.where(sim["gravity"]),
                     fmt::format("key 'gravity' in simulation is [{}, {}, {}] with mooring lines", gravity.x(),
                                 gravity.y(), gravity.z()),
                     "[0, 0, -g] (the lines hang along -z)");
  }
  w.g = -gravity.z();
  if (floating) {  // environment was checked against the database (scenario_floating.cpp)
    w.rho = floating->database.rho;
    w.depth = floating->database.water_depth;
    return w;
  }
  const YAML::Node e = y.optional(y.root(), "environment");
  if (!e.IsDefined() || e.IsNull()) return w;
  y.check_keys(e, "environment", {"rho", "g", "depth"});
  w.rho = checked(y, e, "rho", "environment", w.rho, positive, "a water density > 0 kg/m³");
  w.depth = checked(y, e, "depth", "environment", w.depth, positive, "a depth > 0 m, or inf", true);
  if (const YAML::Node g = y.optional(e, "g"); g.IsDefined()) {
    const double v = y.to_double(g, "key 'g' in environment");
    if (!(std::abs(v - w.g) <= kEnvironmentTol * std::max(std::abs(v), w.g)))
      throw InputError(y.where(g), fmt::format("key 'g' in environment is {} but simulation.gravity is [0, 0, {}]", v, -w.g),
                       "the same g (or leave the key out)");
  }
  return w;
}

std::shared_ptr<MooringScenario> parse_mooring(const YamlReader& y, const LineWater& water, Scenario& s) {
  const auto t0 = std::chrono::steady_clock::now();
  auto out = std::make_shared<MooringScenario>();
  settle_options(y, s.options.time_step, *out);
  // The rows' damping times against the longest step they are stepped with.
  const double h_max = out->settle ? std::max(s.options.time_step, out->settle_time_step) : s.options.time_step;
  const auto types = line_types(y, h_max);
  const mooring::Seabed bed = seabed(y, water, h_max);
  const mooring::Current flow = current(y);
  const YAML::Node list = y.required(y.root(), "lines", "the scenario");
  y.expect_sequence(list, "lines");
  const InitialState initial(s.model);
  const std::vector<HullBox> boxes = hull_boxes(y, s.model);
  std::set<std::string> names;
  for (const auto& f : s.model.force_element_names()) names.insert(f);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string ctx = item("lines", i);
    y.check_keys(n, ctx, {"name", "segments", "anchor", "fairlead", "clumps", "pretension"});
    mooring::LineSpec spec;
    spec.name = y.required_string(n, "name", ctx);
    if (!names.insert(spec.name).second)
      throw InputError(y.where(n["name"]), "line name '" + spec.name + "' in " + ctx + " is taken",
                       "a name no other line or force element has");
    segments(y, types, n, ctx, spec);
    spec.anchor = y.required_vector3(n, "anchor", ctx);
    const YAML::Node fn = y.required(n, "fairlead", ctx);
    fairlead(y, s.model, fn, ctx + ".fairlead", spec);
    clumps(y, n, ctx, spec);
    spec.seabed = bed;
    spec.current = flow;
    spec.rho = water.rho;
    spec.g = water.g;
    spec.relaxation_steps = s.options.relaxation_steps;
    if (n["pretension"]) {
      // The anchor moves along its bearing from the fairlead to the span that gives this
      // fairlead tension at rest (mooring::anchor_for_pretension).
      const double T = y.optional_double(n, "pretension", ctx, 0.0);
      if (!(T > 0.0) || !std::isfinite(T))
        throw InputError(y.where(n["pretension"]), fmt::format("key 'pretension' in {} is {}", ctx, T),
                         "a fairlead tension > 0 N");
      if (!bed.present || std::abs(bed.normal.z() - 1.0) > 1e-12)
        throw InputError(y.where(n["pretension"]), "key 'pretension' in " + ctx + " needs a flat seabed",
                         "a finite environment.depth and no seabed.normal, or an anchor position instead");
      try {
        spec.anchor = mooring::anchor_for_pretension(spec, initial.state().global(spec.fairlead), T);
      } catch (const std::invalid_argument& e) {
        const auto [message, expected] = split_expected(e.what(), "a pretension the line can take");
        throw InputError(y.where(n["pretension"]), message, expected);
      }
    }

    refuse_hull_crossing(y, s.model, boxes, spec, initial.state(), n);

    MooringLineInfo info;
    info.name = spec.name;
    info.length = spec.length();
    info.elements = spec.element_count();
    for (const auto& seg : spec.segments)
      if (!std::isnan(seg.type.mbl)) info.mbl = std::isnan(info.mbl) ? seg.type.mbl : std::min(info.mbl, seg.type.mbl);
    // Set up (the checks of LineSpec::validate and MooringLine::setup) and settle a copy
    // whose fairlead is fixed at its t = 0 point (the header).
    mooring::LineSpec held = spec;
    const mbd::ForceState s0 = initial.state();
    held.fairlead.point = s0.global(spec.fairlead);
    held.fairlead.body = mbd::kGround;
    held.fairlead.body_axes = false;
    held.fairlead_amplitude = Vec3::Zero();
    held.fairlead_velocity = Vec3::Zero();
    held.fairlead_period = 0.0;
    mooring::MooringLine line(held);
    try {
      line.setup(s0, out->settle ? out->settle_time_step : s.options.time_step);
      if (out->settle) {
        info.settle_time = line.settle(out->settle_time_step, out->settle_max_time, out->settle_speed_tolerance);
        info.settled = true;
        info.settle_converged = info.settle_time < out->settle_max_time - 0.5 * out->settle_time_step;
      }
    } catch (const std::runtime_error& e) {
      // The settle's step matrix lost definiteness: the damped steps diverged (seen with a
      // settle step too long for a stiff seabed).
      throw InputError(y.where(n), std::string(e.what()) + fmt::format(" while settling with steps of {} s",
                                                                       out->settle_time_step),
                       "a shorter line_settle.time_step");
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      const std::string head = "line '" + spec.name + "': ";
      const std::string rest = what.rfind(head, 0) == 0 ? what.substr(head.size()) : what;
      YAML::Node at = n;
      std::string fallback = "a line that can hang between its anchor and fairlead";
      if (rest.rfind("the fairlead", 0) == 0) at = fn;
      if (rest.rfind("anchor [", 0) == 0) at = n["anchor"];
      if (rest.find("below the seabed") != std::string::npos)
        fallback = fmt::format("anchor and fairlead on or above the seabed z = {:.6g} m", -water.depth);
      const auto [message, expected] = split_expected(what, fallback);
      throw InputError(y.where(at), message, expected);
    }
    info.initial = line.output();
    if (info.settled) {
      for (int k = 0; k < line.node_count(); ++k) {
        spec.initial_position.push_back(line.node_position(k));
        spec.initial_gradient.push_back(line.node_gradient(k));
      }
    } else {
      // Not settled: nothing to report before the first step.
      const double nan = mooring::kNaN;
      std::fill(info.initial.element_tension.begin(), info.initial.element_tension.end(), nan);
      info.initial.fairlead_force = info.initial.anchor_force = Vec3::Constant(nan);
      info.initial.grounded_length = info.initial.touchdown = nan;
    }
    info.element = static_cast<int>(s.model.elements.size());
    s.model.elements.push_back(std::make_shared<mooring::MooringLine>(std::move(spec)));
    out->lines.push_back(std::move(info));
  }
  out->setup_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace abreast::io
