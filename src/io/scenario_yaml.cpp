// See scenario_yaml.hpp.
#include "io/scenario_yaml.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <set>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/force_yaml.hpp"
#include "io/loading_yaml.hpp"
#include "io/scenario_arms.hpp"
#include "io/scenario_floating.hpp"
#include "io/scenario_mooring.hpp"
#include "io/scenario_relative.hpp"
#include "io/yaml_util.hpp"

namespace abreast::io {

namespace {

using mbd::Vec3;
constexpr double kUnitTol = 1e-6;  // |axis| = 1 within this

struct Parser {
  const YamlReader& y;
  mbd::Model& model;
  FloatingScenario* floating = nullptr;  // with `hydrodynamics`
  std::vector<std::string>* loading_files = nullptr;  // Scenario::loading_files

  std::string item(const std::string& list, std::size_t i) const { return list + "[" + std::to_string(i) + "]"; }

  int body(const YAML::Node& map, const std::string& key, const std::string& ctx) const {
    const YAML::Node v = y.required(map, key, ctx);
    const std::string name = y.to_string(v, YamlReader::key_in(key, ctx));
    const int b = model.body_index(name);
    if (b == -2) {
      std::string names = "ground";
      for (const auto& body : model.bodies) names += ", " + body.name;
      throw InputError(y.where(v), "unknown body '" + name + "' for " + YamlReader::key_in(key, ctx),
                       "one of: " + names);
    }
    return b;
  }

  Vec3 unit(const YAML::Node& map, const std::string& key, const std::string& ctx) const {
    const YAML::Node v = y.required(map, key, ctx);
    const Vec3 a = y.to_vector3(v, YamlReader::key_in(key, ctx));
    if (std::abs(a.norm() - 1.0) > kUnitTol)
      throw InputError(y.where(v), YamlReader::key_in(key, ctx) + " has length " + std::to_string(a.norm()),
                       "a unit vector");
    return a;
  }

  // The point under `key` (global at t = 0) or under the one alternative key given (body
  // axes): (point, true when in body axes). Exactly one of them is required.
  std::pair<Vec3, bool> point(const YAML::Node& n, const std::string& ctx, const std::string& key,
                              const std::vector<std::string>& body_keys) const {
    std::string given;
    for (const std::string& k : body_keys) {
      if (!y.optional(n, k).IsDefined()) continue;
      if (y.optional(n, key).IsDefined() || !given.empty())
        throw InputError(y.where(n[k]), ctx + " has both " + (given.empty() ? key : given) + " and " + k,
                         "one joint point (global at t = 0, or in one body's axes)");
      given = k;
    }
    if (given.empty()) return {y.required_vector3(n, key, ctx), false};
    return {y.to_vector3(n[given], YamlReader::key_in(given, ctx)), true};
  }

  // A single-point joint's point: `point` (global), `point1_body` or `point2_body`; which:
  // 0, 1 or 2.
  std::pair<Vec3, int> point_of_joint(const YAML::Node& n, const std::string& ctx) const {
    const auto [p, body] = point(n, ctx, "point", {"point1_body", "point2_body"});
    return {p, !body ? 0 : (y.optional(n, "point1_body").IsDefined() ? 1 : 2)};
  }

  void simulation(Scenario& s) const {
    const YAML::Node sim = y.required(y.root(), "simulation", "the scenario");
    const std::string ctx = "simulation";
    y.check_keys(sim, ctx, {"duration", "time_step", "output_step", "gravity", "relaxation_steps", "equilibrium"});
    s.duration = y.required_double(sim, "duration", ctx);
    s.options.time_step = y.required_double(sim, "time_step", ctx);
    if (!(s.options.time_step > 0.0))
      throw InputError(y.where(sim["time_step"]), "key 'time_step' in simulation is not positive", "h > 0 s");
    if (!(s.duration >= 0.0))
      throw InputError(y.where(sim["duration"]), "key 'duration' in simulation is negative", "a duration ≥ 0 s");
    s.output_step = y.optional_double(sim, "output_step", ctx, s.options.time_step);
    const double ratio = s.output_step / s.options.time_step;
    if (!(ratio >= 1.0 - 1e-9) || std::abs(ratio - std::round(ratio)) > 1e-6 * ratio)
      throw InputError(y.where(sim["output_step"]), "key 'output_step' in simulation is not a multiple of time_step",
                       "a whole number of time steps");
    model.gravity = y.optional_vector3(sim, "gravity", ctx, Vec3(0, 0, -9.81));
    s.options.relaxation_steps = y.optional_double(sim, "relaxation_steps", ctx, s.options.relaxation_steps);
    if (!(s.options.relaxation_steps > 0.125))
      throw InputError(y.where(sim["relaxation_steps"]), "key 'relaxation_steps' in simulation is too small",
                       "more than 1/8 step (SPOOK stability)");
    if (const YAML::Node e = y.optional(sim, "equilibrium"); e.IsDefined()) equilibrium(e, s);
  }

  // simulation.equilibrium: {method: dynamic_relaxation, tolerance, hold_time, max_time, damping_time,
  // pretension_tolerance, pretension_iterations}.
  void equilibrium(const YAML::Node& e, Scenario& s) const {
    const std::string ctx = "simulation.equilibrium";
    y.expect_map(e, ctx);
    y.check_keys(e, ctx, {"method", "tolerance", "hold_time", "max_time", "damping_time", "pretension_tolerance",
                          "pretension_iterations"});
    EquilibriumOptions o;
    if (y.optional(e, "method").IsDefined()) {
      const std::string m = y.required_string(e, "method", ctx);
      if (m != "dynamic_relaxation")
        throw InputError(y.where(e["method"]), "method '" + m + "' in " + ctx, "dynamic_relaxation");
    }
    const auto positive = [&](const char* key, double fallback, const char* what) {
      const double v = y.optional_double(e, key, ctx, fallback);
      if (!(v > 0.0) || !std::isfinite(v))
        throw InputError(y.where(e[key]), "key '" + std::string(key) + "' in " + ctx + " is not positive", what);
      return v;
    };
    o.tolerance = positive("tolerance", o.tolerance, "a speed > 0 m/s");
    o.hold_time = positive("hold_time", o.hold_time, "a time > 0 s");
    o.max_time = positive("max_time", o.max_time, "a time > 0 s");
    o.damping_time = positive("damping_time", o.damping_time, "a time > 0 s");
    o.pretension_tolerance = positive("pretension_tolerance", o.pretension_tolerance, "a relative tolerance > 0");
    const double iterations = y.optional_double(e, "pretension_iterations", ctx, o.pretension_iterations);
    if (!(iterations >= 0.0 && iterations <= 1000.0 && iterations == std::floor(iterations)))
      throw InputError(y.where(e["pretension_iterations"]), "key 'pretension_iterations' in " + ctx + " is not a count",
                       "a whole number 0 ... 1000 of re-settles");
    o.pretension_iterations = static_cast<int>(iterations);
    if (o.max_time / s.options.time_step > 1e7)
      throw InputError(y.where(e), ctx + " asks for more than 1e7 steps", "max_time / simulation.time_step <= 1e7");
    s.equilibrium = o;
  }

  void bodies() const {
    const YAML::Node list = y.required(y.root(), "bodies", "the scenario");
    y.expect_sequence(list, "bodies");
    std::set<std::string> names;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node n = list[i];
      const std::string ctx = item("bodies", i);
      std::vector<std::string> keys = {"name", "mass", "inertia", "position", "euler_deg", "quaternion", "velocity",
                                       "angular_velocity"};
      if (floating) keys.insert(keys.end(), {"hydrodynamic_body", "viscous_damping"});
      keys.push_back("loading");
      keys.push_back("hull_box");  // read by the mooring lines' crossing check (io/scenario_mooring.cpp)
      y.check_keys(n, ctx, keys);
      mbd::Body b;
      b.name = y.required_string(n, "name", ctx);
      if (b.name == "ground" || !names.insert(b.name).second)
        throw InputError(y.where(n["name"]), "body name '" + b.name + "' in " + ctx + " is taken",
                         "a unique name other than 'ground'");
      // A floating body takes mass, inertia and position from the database unless given.
      const bool hydro_body = floating && y.optional(n, "hydrodynamic_body").IsDefined();
      if (hydro_body) {
        floating_body_defaults(y, *floating, n, ctx, static_cast<int>(i), b);
      } else if (floating && y.optional(n, "viscous_damping").IsDefined()) {
        throw InputError(y.where(n["viscous_damping"]), "key 'viscous_damping' in " + ctx + " without hydrodynamic_body",
                         "viscous damping on a floating body (one with hydrodynamic_body)");
      }
      // `loading:` (io/loading_yaml.hpp): mass and inertia from a loading condition.
      const YAML::Node loading = y.optional(n, "loading");
      if (loading.IsDefined()) {
        for (const char* key : {"mass", "inertia"})
          if (y.optional(n, key).IsDefined())
            throw InputError(y.where(n[key]), std::string("key '") + key + "' in " + ctx + " with 'loading'",
                             "the loading condition's mass and inertia, or these keys without loading");
        std::optional<double> rho;
        if (hydro_body) rho = floating->database.rho;
        const LoadedCondition lc = read_loading(y, loading, ctx + ".loading", rho, {"follow_transfer"});
        if (loading_files) loading_files->push_back(lc.source.file);
        if (auto ms = follow_transfer(y, loading, ctx + ".loading", lc, static_cast<int>(i), hydro_body))
          model.mass_schedules.push_back(std::move(ms));
        if (hydro_body && std::abs(lc.properties.mass - b.mass) > 1e-9 * b.mass)
          throw InputError(y.where(loading), fmt::format("the loading condition of {}.loading has {:.10g} kg, the database's "
                                                         "body {:.10g} kg",
                                                         ctx, lc.properties.mass, b.mass),
                           "the condition the hydrodynamic database was computed for (abreast solve with the same loading)");
        b.mass = lc.properties.mass;
        b.inertia = body_axes_inertia(lc);
      }
      if (!loading.IsDefined() && (!hydro_body || y.optional(n, "mass").IsDefined())) {
        b.mass = y.required_double(n, "mass", ctx);
        if (!(b.mass > 0.0)) throw InputError(y.where(n["mass"]), "key 'mass' in " + ctx + " is not positive", "kg > 0");
      }
      if (!loading.IsDefined() && (!hydro_body || y.optional(n, "inertia").IsDefined())) {
        const YAML::Node I = y.required(n, "inertia", ctx);
        const std::string iw = YamlReader::key_in("inertia", ctx);
        if (I.IsSequence() && I.size() == 3 && I[0].IsSequence()) {
          const auto rows = y.to_matrix(I, iw, 3);
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) b.inertia(r, c) = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
        } else {
          const Vec3 d = y.to_vector3(I, iw);
          b.inertia = d.asDiagonal();
        }
        if ((b.inertia - b.inertia.transpose()).norm() > 1e-9 * b.inertia.norm() ||
            Eigen::LLT<mbd::Mat3>(b.inertia).info() != Eigen::Success)
          throw InputError(y.where(I), iw + " is not symmetric positive definite",
                           "positive principal moments or an SPD 3×3 matrix, kg·m²");
      }
      if (!hydro_body || y.optional(n, "position").IsDefined()) b.position = y.required_vector3(n, "position", ctx);
      const YAML::Node e = y.optional(n, "euler_deg"), q = y.optional(n, "quaternion");
      if (e.IsDefined() && q.IsDefined())
        throw InputError(y.where(q), ctx + " has both euler_deg and quaternion", "one of them");
      if (e.IsDefined()) {
        const Vec3 a = y.to_vector3(e, YamlReader::key_in("euler_deg", ctx)) * (M_PI / 180.0);
        b.orientation = mbd::Quat(Eigen::AngleAxisd(a.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(a.y(), Vec3::UnitY()) *
                                  Eigen::AngleAxisd(a.x(), Vec3::UnitX()));
      }
      if (q.IsDefined()) {
        const auto w = y.to_doubles(q, YamlReader::key_in("quaternion", ctx), 4);
        b.orientation = mbd::Quat(w[0], w[1], w[2], w[3]);
        if (std::abs(b.orientation.norm() - 1.0) > kUnitTol)
          throw InputError(y.where(q), YamlReader::key_in("quaternion", ctx) + " is not a unit quaternion",
                           "[w, x, y, z] with norm 1");
        b.orientation.normalize();
      }
      b.velocity = y.optional_vector3(n, "velocity", ctx, Vec3::Zero());
      b.angular_velocity = y.optional_vector3(n, "angular_velocity", ctx, Vec3::Zero());
      if (hydro_body) check_floating_body(y, *floating, n, ctx, b);
      model.bodies.push_back(b);
    }
  }

  void joints() const {
    const YAML::Node list = y.optional(y.root(), "joints");
    if (!list.IsDefined() || list.IsNull()) return;
    y.expect_sequence(list, "joints");
    std::set<std::string> names;
    for (const auto& j : model.joints) names.insert(j.name);  // the loading arms' joints
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node n = list[i];
      const std::string ctx = item("joints", i);
      y.expect_map(n, ctx);
      mbd::Joint j;
      const std::string type = y.required_string(n, "type", ctx);
      const std::vector<std::pair<std::string, mbd::JointType>> types = {
          {"hinge", mbd::JointType::hinge},         {"spherical", mbd::JointType::spherical},
          {"fixed", mbd::JointType::fixed},         {"prismatic", mbd::JointType::prismatic},
          {"distance", mbd::JointType::distance},   {"point_on_plane", mbd::JointType::point_on_plane}};
      bool found = false;
      for (const auto& [s, t] : types)
        if (s == type) j.type = t, found = true;
      if (!found)
        throw InputError(y.where(n["type"]), "unknown joint type '" + type + "' in " + ctx,
                         "hinge, spherical, fixed, prismatic, distance or point_on_plane");
      std::vector<std::string> keys = {"name", "type", "body1", "body2", "stiffness", "relaxation_time"};
      const bool two_points = j.type == mbd::JointType::distance || j.type == mbd::JointType::point_on_plane;
      if (two_points) keys.insert(keys.end(), {"point1", "point1_body", "point2", "point2_body", "unilateral"});
      else keys.insert(keys.end(), {"point", "point1_body", "point2_body"});
      if (j.type == mbd::JointType::hinge || j.type == mbd::JointType::prismatic) keys.push_back("axis");
      if (j.type == mbd::JointType::point_on_plane) keys.push_back("normal");
      if (j.type == mbd::JointType::distance) keys.push_back("length");
      y.check_keys(n, ctx, keys);
      j.name = y.optional(n, "name").IsDefined() ? y.required_string(n, "name", ctx) : type + std::to_string(i);
      if (!names.insert(j.name).second)
        throw InputError(y.where(n), "joint name '" + j.name + "' in " + ctx + " is taken", "unique joint names");
      j.body1 = body(n, "body1", ctx);
      j.body2 = body(n, "body2", ctx);
      if (j.body1 == j.body2)
        throw InputError(y.where(n["body2"]), "body1 and body2 of " + ctx + " are the same", "two different bodies");
      if (two_points) {
        std::tie(j.point1, j.point1_body) = point(n, ctx, "point1", {"point1_body"});
        std::tie(j.point2, j.point2_body) = point(n, ctx, "point2", {"point2_body"});
        if (y.optional(n, "unilateral").IsDefined())
          j.unilateral = y.to_bool(n["unilateral"], YamlReader::key_in("unilateral", ctx));
      } else {
        const auto [p, which] = point_of_joint(n, ctx);
        j.point1 = j.point2 = p;
        j.point1_body = which == 1;
        j.point2_body = which == 2;
      }
      if (j.type == mbd::JointType::hinge || j.type == mbd::JointType::prismatic) j.axis = unit(n, "axis", ctx);
      if (j.type == mbd::JointType::point_on_plane) j.axis = unit(n, "normal", ctx);
      if (j.type == mbd::JointType::distance) j.length = y.optional_double(n, "length", ctx, mbd::kNaN);
      j.stiffness = y.optional_double(n, "stiffness", ctx, mbd::kInf, true);
      if (!(j.stiffness > 0.0))
        throw InputError(y.where(n["stiffness"]), "key 'stiffness' in " + ctx + " is not positive", "k > 0 or inf");
      j.relaxation_time = y.optional_double(n, "relaxation_time", ctx, mbd::kNaN);
      if (!std::isnan(j.relaxation_time) && j.relaxation_time < 0.0)
        throw InputError(y.where(n["relaxation_time"]), "key 'relaxation_time' in " + ctx + " is negative", "τ ≥ 0 s");
      model.joints.push_back(j);
    }
  }

  void forces() const {
    const YAML::Node list = y.optional(y.root(), "forces");
    if (!list.IsDefined() || list.IsNull()) return;
    y.expect_sequence(list, "forces");
    for (std::size_t i = 0; i < list.size(); ++i) parse_force(y, model, list[i], i);  // io/force_yaml.hpp
  }

  void mass_blocks() const {
    const YAML::Node list = y.optional(y.root(), "mass_blocks");
    if (!list.IsDefined() || list.IsNull()) return;
    y.expect_sequence(list, "mass_blocks");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node n = list[i];
      const std::string ctx = item("mass_blocks", i);
      y.check_keys(n, ctx, {"bodies", "matrix"});
      mbd::MassBlock blk;
      const YAML::Node names = y.required(n, "bodies", ctx);
      y.expect_sequence(names, YamlReader::key_in("bodies", ctx));
      for (std::size_t k = 0; k < names.size(); ++k) {
        const std::string name = y.to_string(names[k], YamlReader::key_in("bodies", ctx));
        const int b = model.body_index(name);
        if (b < 0) throw InputError(y.where(names[k]), "unknown body '" + name + "' in " + ctx, "a moving body's name");
        blk.bodies.push_back(b);
      }
      const int m = static_cast<int>(6 * blk.bodies.size());
      const YAML::Node mat = y.required(n, "matrix", ctx);
      const auto rows = y.to_matrix(mat, YamlReader::key_in("matrix", ctx), m);
      if (static_cast<int>(rows.size()) != m)
        throw InputError(y.where(mat), YamlReader::key_in("matrix", ctx) + " has " + std::to_string(rows.size()) + " rows",
                         std::to_string(m) + " rows of " + std::to_string(m));
      blk.matrix.resize(m, m);
      for (int r = 0; r < m; ++r)
        for (int c = 0; c < m; ++c) blk.matrix(r, c) = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      if ((blk.matrix - blk.matrix.transpose()).norm() > 1e-9 * blk.matrix.norm() ||
          Eigen::LLT<Eigen::MatrixXd>(blk.matrix).info() != Eigen::Success)
        throw InputError(y.where(mat), YamlReader::key_in("matrix", ctx) + " is not symmetric positive definite",
                         "an SPD 6N×6N matrix");
      model.mass_blocks.push_back(blk);
    }
  }
};

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& file, const std::vector<YamlOverride>& overrides) {
  const YamlReader y(text, file, overrides);
  Scenario s;
  s.file = file;
  s.text = text + overrides_text(overrides);  // the overrides are part of the run's identity
  y.check_keys(y.root(), "the scenario", {"simulation", "bodies", "joints", "forces", "mass_blocks", "environment",
                                          "hydrodynamics", "waves", "output_points", "line_types", "seabed", "current",
                                          "lines", "line_settle", "loading_arms", "relative_motion", "rated_loads"});
  Parser p{y, s.model};
  p.loading_files = &s.loading_files;
  p.simulation(s);
  // The water first: floating bodies take their defaults from the database.
  std::shared_ptr<FloatingScenario> floating = parse_hydrodynamics(y);
  p.floating = floating.get();
  p.bodies();
  s.arms = parse_loading_arms(y, s);  // bodies and joints of the arms (io/scenario_arms.hpp)
  p.joints();
  p.forces();
  p.mass_blocks();
  if (floating) {
    finish_floating(y, *floating, s);
    s.floating = floating;
  } else {
    refuse_water_keys(y, has_lines(y));
  }
  // Mooring lines last: they are set up at the bodies' initial state (io/scenario_mooring.hpp).
  if (has_lines(y)) s.mooring = parse_mooring(y, line_water(y, floating.get(), s.model), s);
  else refuse_line_keys(y);
  s.fatigue = parse_fatigue(y);  // io/scenario_fatigue.hpp
  s.rated = parse_rated_loads(y);  // io/scenario_rated.hpp
  parse_relative_motion(y, s);
  try {
    s.model.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(file, e.what(), "a consistent model");
  }
  return s;
}

Scenario read_scenario(const std::string& path, const std::vector<YamlOverride>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot read the scenario file", "a readable YAML file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path, overrides);
}

}  // namespace abreast::io
