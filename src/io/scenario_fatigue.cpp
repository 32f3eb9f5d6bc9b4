// See scenario_fatigue.hpp.
#include "io/scenario_fatigue.hpp"

#include <cmath>
#include <map>

#include "core/error.hpp"

namespace abreast::io {
namespace {

std::string item(const std::string& list, std::size_t i) { return list + "[" + std::to_string(i) + "]"; }

// `fatigue: {tn_curve: NAME | {M, K}}` of context ctx.
post::TnCurve tn_curve(const YamlReader& y, const YAML::Node& f, const std::string& ctx) {
  const std::string fctx = YamlReader::key_in("fatigue", ctx);
  y.expect_map(f, fctx);
  y.check_keys(f, fctx, {"tn_curve"});
  const YAML::Node c = y.required(f, "tn_curve", fctx);
  const std::string cctx = YamlReader::key_in("tn_curve", fctx);
  if (c.IsMap()) {
    y.check_keys(c, cctx, {"M", "K"});
    const double M = y.required_double(c, "M", cctx), K = y.required_double(c, "K", cctx);
    if (!(M > 0.0)) throw InputError(y.where(c["M"]), "key 'M' in " + cctx + " is not positive", "a T-N slope M > 0");
    if (!(K > 0.0)) throw InputError(y.where(c["K"]), "key 'K' in " + cctx + " is not positive", "a T-N intercept K > 0");
    return post::TnCurve::user(M, K);
  }
  const std::string name = y.to_string(c, cctx);
  post::TnCurve curve;
  if (!post::TnCurve::preset(name, curve))
    throw InputError(y.where(c), "unknown T-N curve '" + name + "' in " + cctx,
                     "one of " + post::TnCurve::preset_names() + ", or {M, K}");
  return curve;
}

}  // namespace

std::vector<FatigueSpec> parse_fatigue(const YamlReader& y) {
  std::vector<FatigueSpec> out;
  // Line types: their MBL and curve (default chain_studless).
  struct TypeFatigue {
    double mbl = std::nan("");
    post::TnCurve curve;
  };
  std::map<std::string, TypeFatigue> types;
  const YAML::Node lt = y.optional(y.root(), "line_types");
  if (lt.IsDefined() && lt.IsSequence())
    for (std::size_t i = 0; i < lt.size(); ++i) {
      const YAML::Node n = lt[i];
      const std::string ctx = item("line_types", i);
      TypeFatigue t;
      post::TnCurve::preset("chain_studless", t.curve);
      t.mbl = y.optional_double(n, "mbl", ctx, std::nan(""));
      const YAML::Node f = y.optional(n, "fatigue");
      if (f.IsDefined()) t.curve = tn_curve(y, f, ctx);
      types[y.required_string(n, "name", ctx)] = t;
    }
  const YAML::Node lines = y.optional(y.root(), "lines");
  if (lines.IsDefined() && lines.IsSequence())
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const YAML::Node n = lines[i];
      const std::string ctx = item("lines", i);
      const YAML::Node segs = y.required(n, "segments", ctx);
      if (!segs.IsSequence() || segs.size() == 0) continue;
      const std::string type = y.required_string(segs[segs.size() - 1], "type", item(YamlReader::key_in("segments", ctx), segs.size() - 1));
      const auto it = types.find(type);
      if (it == types.end() || std::isnan(it->second.mbl)) continue;
      out.push_back({"fairlead_tension", y.required_string(n, "name", ctx), it->second.mbl, it->second.curve});
    }
  // Hawsers with `fatigue`.
  const YAML::Node forces = y.optional(y.root(), "forces");
  if (forces.IsDefined() && forces.IsSequence())
    for (std::size_t i = 0; i < forces.size(); ++i) {
      const YAML::Node n = forces[i];
      const std::string ctx = item("forces", i);
      if (!n.IsMap() || y.optional(n, "type").IsDefined() == false || y.to_string(n["type"], ctx) != "hawser") continue;
      const double mbl = y.optional_double(n, "mbl", ctx, std::nan(""));
      if (!std::isnan(mbl) && !(mbl > 0.0))
        throw InputError(y.where(n["mbl"]), "key 'mbl' in " + ctx + " is not positive", "a minimum breaking load > 0 N");
      const YAML::Node f = y.optional(n, "fatigue");
      if (!f.IsDefined()) continue;
      if (std::isnan(mbl))
        throw InputError(y.where(f), "key 'fatigue' in " + ctx + " without 'mbl'", "the hawser's mbl (N) beside fatigue");
      const std::string name = y.optional(n, "name").IsDefined() ? y.to_string(n["name"], ctx) : "hawser" + std::to_string(i);  // ForceYaml::name()
      out.push_back({"element_force", name, mbl, tn_curve(y, f, ctx)});
    }
  return out;
}

}  // namespace abreast::io
