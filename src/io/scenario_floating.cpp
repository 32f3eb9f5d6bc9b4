// See scenario_floating.hpp.
#include "io/scenario_floating.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/dataset.hpp"

namespace abreast::io {
namespace {

constexpr double kPositionTol = 1e-6;  // m: a floating body sits where the database computed it
constexpr double kEnvironmentTol = 1e-9;  // relative: rho, g and depth equal to the database's

std::string names_of(const hydro::Database& db) {
  std::string s;
  for (const auto& n : db.body_names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

Eigen::Matrix<double, 6, 6> matrix6(const YamlReader& y, const YAML::Node& n, const std::string& what) {
  const auto rows = y.to_matrix(n, what, 6);
  if (rows.size() != 6) throw InputError(y.where(n), what + " has " + std::to_string(rows.size()) + " rows", "6 rows of 6");
  Eigen::Matrix<double, 6, 6> m;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) m(r, c) = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  return m;
}

std::unique_ptr<waves::Spectrum> spectrum_of(const YamlReader& y, const YAML::Node& n, double g) {
  const std::string ctx = "waves.spectrum";
  y.expect_map(n, ctx);
  const std::string type = y.required_string(n, "type", ctx);
  try {
    if (type == "ittc") {
      y.check_keys(n, ctx, {"type", "hs"});
      return std::make_unique<waves::IttcOneParameter>(y.required_double(n, "hs", ctx), g);
    }
    if (type == "ittc2") {
      y.check_keys(n, ctx, {"type", "hs", "t1"});
      return std::make_unique<waves::IttcTwoParameter>(y.required_double(n, "hs", ctx), y.required_double(n, "t1", ctx));
    }
    if (type == "pm" || type == "bretschneider") {
      y.check_keys(n, ctx, {"type", "hs", "tp"});
      const double hs = y.required_double(n, "hs", ctx), tp = y.required_double(n, "tp", ctx);
      if (type == "pm") return std::make_unique<waves::PiersonMoskowitz>(hs, tp);
      return std::make_unique<waves::Bretschneider>(hs, tp);
    }
    if (type == "jonswap") {
      y.check_keys(n, ctx, {"type", "hs", "tp", "gamma"});
      return std::make_unique<waves::Jonswap>(y.required_double(n, "hs", ctx), y.required_double(n, "tp", ctx),
                                              y.optional_double(n, "gamma", ctx, 3.3));
    }
  } catch (const std::invalid_argument& e) {
    throw InputError(y.where(n), std::string(e.what()) + " in " + ctx, "positive spectrum parameters");
  }
  throw InputError(y.where(n["type"]), "unknown spectrum type '" + type + "' in " + ctx,
                   "ittc, ittc2, pm, bretschneider or jonswap");
}

}  // namespace

double FloatingScenario::elevation(double x, double y, double t) const {
  if (!sea) return 0.0;
  return timedomain::ramp_factor(t, sea->ramp) * sea->elevation(x, y, t);
}

std::shared_ptr<FloatingScenario> parse_hydrodynamics(const YamlReader& y) {
  const YAML::Node h = y.optional(y.root(), "hydrodynamics");
  if (!h.IsDefined() || h.IsNull()) return nullptr;
  const std::string ctx = "hydrodynamics";
  y.expect_map(h, ctx);
  y.check_keys(h, ctx, {"database", "case", "radiation", "memory", "drift", "added_mass_infinite", "state_space_tolerance",
                        "state_space_max_order"});
  // `case:` (the frequency-domain case the database is built from) is study::prepare_database's:
  // by now the database is built or reused.
  if (const YAML::Node c = y.optional(h, "case"); c.IsDefined()) y.to_string(c, YamlReader::key_in("case", ctx));
  auto f = std::make_shared<FloatingScenario>();
  const YAML::Node dbn = y.required(h, "database", ctx);
  std::filesystem::path path = y.to_string(dbn, YamlReader::key_in("database", ctx));
  if (path.is_relative()) path = std::filesystem::path(y.file()).parent_path() / path;
  f->database_file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(y.where(dbn), "key 'database' in hydrodynamics: no file '" + path.string() + "'",
                     "a results file of `abreast solve` (path relative to the scenario)");
  try {
    f->database = read_netcdf(path);
  } catch (const std::exception& e) {
    throw InputError(y.where(dbn), std::string("key 'database' in hydrodynamics: ") + e.what(),
                     "a results file of `abreast solve` (Capytaine layout)");
  }
  if (const YAML::Node r = y.optional(h, "radiation"); r.IsDefined()) {
    const std::string m = y.to_string(r, YamlReader::key_in("radiation", ctx));
    if (m == "convolution") f->options.radiation = timedomain::RadiationMethod::convolution;
    else if (m == "state_space") f->options.radiation = timedomain::RadiationMethod::state_space;
    else if (m == "none") f->options.radiation = timedomain::RadiationMethod::none;
    else throw InputError(y.where(r), "unknown radiation method '" + m + "' in hydrodynamics", "convolution, state_space or none");
  }
  if (const YAML::Node a = y.optional(h, "added_mass_infinite"); a.IsDefined()) {
    const std::string m = y.to_string(a, YamlReader::key_in("added_mass_infinite", ctx));
    if (m == "auto") f->options.added_mass_infinite = timedomain::AddedMassInfinite::automatic;
    else if (m == "bem") f->options.added_mass_infinite = timedomain::AddedMassInfinite::bem;
    else if (m == "ogilvie") f->options.added_mass_infinite = timedomain::AddedMassInfinite::ogilvie;
    else throw InputError(y.where(a), "unknown added_mass_infinite '" + m + "' in hydrodynamics", "auto, bem or ogilvie");
  }
  if (y.optional(h, "memory").IsDefined()) {
    f->options.kernels.memory = y.required_double(h, "memory", ctx);
    if (!(f->options.kernels.memory > 0))
      throw InputError(y.where(h["memory"]), "key 'memory' in hydrodynamics is not positive", "a memory window > 0 s");
  }
  if (y.optional(h, "drift").IsDefined()) f->options.drift = y.to_bool(h["drift"], YamlReader::key_in("drift", ctx));
  if (y.optional(h, "state_space_tolerance").IsDefined()) {
    f->options.state_space.tolerance = y.required_double(h, "state_space_tolerance", ctx);
    if (!(f->options.state_space.tolerance > 0 && f->options.state_space.tolerance < 1))
      throw InputError(y.where(h["state_space_tolerance"]), "key 'state_space_tolerance' in hydrodynamics is out of range",
                       "a relative error in (0, 1)");
  }
  if (y.optional(h, "state_space_max_order").IsDefined()) {
    const double o = y.required_double(h, "state_space_max_order", ctx);
    if (!(o >= 1 && o <= 128 && o == std::round(o)))
      throw InputError(y.where(h["state_space_max_order"]), "key 'state_space_max_order' in hydrodynamics is out of range",
                       "a whole number of states 1-128");
    f->options.state_space.max_order = static_cast<int>(o);
  }
  // `environment`, optional: must agree with the database's.
  if (const YAML::Node e = y.optional(y.root(), "environment"); e.IsDefined()) {
    y.expect_map(e, "environment");
    y.check_keys(e, "environment", {"rho", "g", "depth"});
    const auto check = [&](const char* key, double db_value, bool allow_inf) {
      if (!y.optional(e, key).IsDefined()) return;
      const double v = y.required_double(e, key, "environment", allow_inf);
      const bool same = (std::isinf(v) && std::isinf(db_value)) ||
                        std::abs(v - db_value) <= kEnvironmentTol * std::max(std::abs(v), std::abs(db_value));
      if (!same)
        throw InputError(y.where(e[key]), fmt::format("key '{}' in environment is {} but the database was computed with {}",
                                                      key, v, db_value),
                         "the database's value (or leave the key out)");
    };
    check("rho", f->database.rho, false);
    check("g", f->database.g, false);
    check("depth", f->database.water_depth, true);
  }
  return f;
}

void floating_body_defaults(const YamlReader& y, FloatingScenario& f, const YAML::Node& n, const std::string& ctx,
                            int index, mbd::Body& b) {
  const YAML::Node hb = n["hydrodynamic_body"];
  const std::string name = y.to_string(hb, YamlReader::key_in("hydrodynamic_body", ctx));
  const int d = timedomain::database_body_index(f.database, name);
  if (d < 0)
    throw InputError(y.where(hb), "the database has no body '" + name + "' (" + YamlReader::key_in("hydrodynamic_body", ctx) + ")",
                     "one of: " + names_of(f.database));
  for (const auto& other : f.bodies)
    if (other.database_body == d)
      throw InputError(y.where(hb), "database body '" + name + "' is used twice (" + ctx + ")", "each database body once");
  try {
    timedomain::database_rigid_mass(f.database, d, b.mass, b.inertia);
  } catch (const std::invalid_argument& e) {
    throw InputError(y.where(hb), e.what(), "a database with the rigid mass of each body about its COG");
  }
  b.position = timedomain::database_cog(f.database, d);
  timedomain::FloatingBody fb;
  fb.database_body = d;
  fb.model_body = index;
  if (const YAML::Node v = y.optional(n, "viscous_damping"); v.IsDefined()) {
    const std::string vctx = YamlReader::key_in("viscous_damping", ctx);
    y.expect_map(v, vctx);
    y.check_keys(v, vctx, {"linear", "quadratic"});
    if (y.optional(v, "linear").IsDefined()) fb.linear_damping = matrix6(y, v["linear"], YamlReader::key_in("linear", vctx));
    if (y.optional(v, "quadratic").IsDefined())
      fb.quadratic_damping = matrix6(y, v["quadratic"], YamlReader::key_in("quadratic", vctx));
  }
  f.bodies.push_back(fb);
}

void check_floating_body(const YamlReader& y, const FloatingScenario& f, const YAML::Node& n, const std::string& ctx,
                         const mbd::Body& b) {
  const int d = f.bodies.back().database_body;
  const mbd::Vec3 at = timedomain::database_cog(f.database, d);
  if ((b.position - at).norm() > kPositionTol)
    throw InputError(y.where(n["position"]),
                     fmt::format("key 'position' in {} is [{}, {}, {}] but the database computed '{}' with its COG at "
                                 "[{}, {}, {}]",
                                 ctx, b.position.x(), b.position.y(), b.position.z(),
                                 f.database.body_names[static_cast<std::size_t>(d)], at.x(), at.y(), at.z()),
                     "the database's position (or leave the key out)");
  if (b.orientation.angularDistance(mbd::Quat::Identity()) > 1e-9) {
    const YAML::Node o = y.optional(n, "euler_deg").IsDefined() ? n["euler_deg"] : n["quaternion"];
    throw InputError(y.where(o), "a floating body (" + ctx + ") starts rotated",
                     "the database's attitude (no euler_deg or quaternion)");
  }
}

void finish_floating(const YamlReader& y, FloatingScenario& f, Scenario& s) {
  const YAML::Node h = y.root()["hydrodynamics"];
  if (f.bodies.empty())
    throw InputError(y.where(h), "hydrodynamics without a floating body",
                     "at least one body with hydrodynamic_body (one of: " + names_of(f.database) + ")");
  const hydro::Database& db = f.database;
  // Waves.
  const YAML::Node w = y.optional(y.root(), "waves");
  if (w.IsDefined() && !w.IsNull()) {
    const std::string ctx = "waves";
    y.expect_map(w, ctx);
    const std::string type = y.required_string(w, "type", ctx);
    const double beta = y.required_double(w, "heading_deg", ctx) * std::numbers::pi / 180.0;
    timedomain::Sea sea{waves::WaveComponents({}, 0.0), 0.0, {}};
    if (type == "regular") {
      y.check_keys(w, ctx, {"type", "amplitude", "omega", "heading_deg", "phase_deg", "ramp"});
      const double a = y.required_double(w, "amplitude", ctx), om = y.required_double(w, "omega", ctx);
      if (!(a >= 0)) throw InputError(y.where(w["amplitude"]), "key 'amplitude' in waves is negative", "an amplitude ≥ 0 m");
      if (!(om > 0)) throw InputError(y.where(w["omega"]), "key 'omega' in waves is not positive", "ω > 0 rad/s");
      const double phase = y.optional_double(w, "phase_deg", ctx, 0.0) * std::numbers::pi / 180.0;
      waves::WaveComponent c{om, 0.0, a, std::fmod(std::fmod(phase, 2 * std::numbers::pi) + 2 * std::numbers::pi,
                                                   2 * std::numbers::pi), 0.0};
      sea.components = waves::WaveComponents({c}, beta, db.water_depth, db.g);
    } else if (type == "irregular") {
      y.check_keys(w, ctx, {"type", "spectrum", "components", "seed", "heading_deg", "ramp", "band", "spacing", "spreading"});
      f.spectrum = spectrum_of(y, y.required(w, "spectrum", ctx), db.g);
      const double nc = y.optional_double(w, "components", ctx, 200);
      if (!(nc >= 1 && nc <= 100000 && nc == std::round(nc)))
        throw InputError(y.where(w["components"]), "key 'components' in waves is not a whole number 1-100000", "e.g. 200");
      const double seed = y.optional_double(w, "seed", ctx, 1);
      if (!(seed >= 0 && seed == std::round(seed) && seed < 9.007e15))
        throw InputError(y.where(w["seed"]), "key 'seed' in waves is not a whole number ≥ 0", "e.g. 1");
      // Band: the database's finite band unless given (inside it).
      double lo = std::numeric_limits<double>::infinity(), hi = 0;
      for (double om : db.omegas)
        if (om > 0 && std::isfinite(om)) lo = std::min(lo, om), hi = std::max(hi, om);
      if (!(hi > lo))
        throw InputError(y.where(h["database"]), "the database has fewer than 2 finite frequencies", "a frequency band");
      if (y.optional(w, "band").IsDefined()) {
        const auto b = y.to_doubles(w["band"], YamlReader::key_in("band", ctx), 2);
        if (!(b[0] < b[1]) || b[0] < lo * (1 - 1e-9) || b[1] > hi * (1 + 1e-9))
          throw InputError(y.where(w["band"]), fmt::format("key 'band' in waves [{}, {}] is not inside the database's band", b[0], b[1]),
                           fmt::format("lo < hi within {:.6g}-{:.6g} rad/s", lo, hi));
        lo = std::max(lo, b[0]);
        hi = std::min(hi, b[1]);
      }
      waves::SynthesisOptions so;
      so.depth = db.water_depth;
      so.g = db.g;
      if (y.optional(w, "spacing").IsDefined()) {
        const std::string sp = y.to_string(w["spacing"], YamlReader::key_in("spacing", ctx));
        if (sp == "geometric") so.spacing = waves::FrequencySpacing::geometric;
        else if (sp != "random_in_bin")
          throw InputError(y.where(w["spacing"]), "unknown spacing '" + sp + "' in waves", "random_in_bin or geometric");
      }
      if (const YAML::Node sp = y.optional(w, "spreading"); sp.IsDefined()) {
        const std::string sctx = "waves.spreading";
        y.expect_map(sp, sctx);
        y.check_keys(sp, sctx, {"type", "s", "directions"});
        const std::string st = y.required_string(sp, "type", sctx);
        if (st != "cos2s") throw InputError(y.where(sp["type"]), "unknown spreading type '" + st + "' in waves.spreading", "cos2s");
        timedomain::Spreading spr;
        spr.s = y.required_double(sp, "s", sctx);
        if (!(spr.s > 0 && spr.s <= 1000))
          throw InputError(y.where(sp["s"]), "key 's' in waves.spreading is out of range", "a spreading exponent 0 < s ≤ 1000");
        const double nd = y.optional_double(sp, "directions", sctx, 11);
        if (!(nd >= 1 && nd <= 361 && nd == std::round(nd)))
          throw InputError(y.where(sp["directions"]), "key 'directions' in waves.spreading is not a whole number 1-361", "e.g. 11");
        spr.directions = static_cast<int>(nd);
        sea = timedomain::short_crested(*f.spectrum, {lo, hi}, static_cast<int>(nc), beta, static_cast<std::uint64_t>(seed),
                                        spr, so, 0.0);
      } else {
        sea.components = waves::WaveComponents::from_spectrum(*f.spectrum, {lo, hi}, static_cast<int>(nc), beta,
                                                              static_cast<std::uint64_t>(seed), so);
      }
    } else {
      throw InputError(y.where(w["type"]), "unknown wave type '" + type + "' in waves", "regular or irregular");
    }
    sea.ramp = y.optional_double(w, "ramp", ctx, 0.0);
    if (!(sea.ramp >= 0)) throw InputError(y.where(w["ramp"]), "key 'ramp' in waves is negative", "a ramp time ≥ 0 s");
    f.sea = std::move(sea);
  }
  if (const YAML::Node p = y.optional(y.root(), "output_points"); p.IsDefined() && !p.IsNull()) {
    for (const auto& row : y.to_matrix(p, "key 'output_points'", 2)) f.output_points.emplace_back(row[0], row[1]);
  }
  try {
    f.report = timedomain::add_floating_bodies(db, f.bodies, f.sea, f.spectrum.get(), f.options, s.options.time_step, s.model);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const bool step = what.rfind("time step", 0) == 0;
    const YAML::Node at = step ? y.root()["simulation"]["time_step"]
                          : (w.IsDefined() && what.find("wave") != std::string::npos) ? w
                                                                                        : h;
    std::string expected = "a scenario the database can serve";
    if (step && f.sea) {  // the longest step the highest component allows
      double w_max = 0;
      for (const auto& c : f.sea->components.components()) w_max = std::max(w_max, c.omega);
      if (w_max > 0)
        expected = fmt::format("a time_step ≤ {:.4g} s ({:g} steps per period of ω = {:.6g} rad/s)",
                               2 * std::numbers::pi / (w_max * f.options.min_steps_per_period),
                               f.options.min_steps_per_period, w_max);
    }
    throw InputError(y.where(at), what, expected);
  }
}

void refuse_water_keys(const YamlReader& y, bool environment_allowed) {
  for (const char* key : {"environment", "waves", "output_points"}) {
    if (environment_allowed && std::string_view(key) == "environment") continue;
    const YAML::Node n = y.optional(y.root(), key);
    if (n.IsDefined())
      throw InputError(y.where(n), std::string("key '") + key + "' without hydrodynamics",
                       "a 'hydrodynamics: {database: ...}' section for floating bodies");
  }
}

}  // namespace abreast::io
