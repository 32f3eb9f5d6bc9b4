// See scenario_fatigue.hpp.
#include "io/scenario_fatigue.hpp"

#include <cmath>
#include <map>

#include "core/error.hpp"
#include "io/force_yaml.hpp"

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

std::map<std::string, double> line_type_mbls(const YamlReader& y) {
  std::map<std::string, double> out;
  const YAML::Node lt = y.optional(y.root(), "line_types");
  if (lt.IsDefined() && lt.IsSequence())
    for (std::size_t i = 0; i < lt.size(); ++i)
      out[y.required_string(lt[i], "name", item("line_types", i))] =
          y.optional_double(lt[i], "mbl", item("line_types", i), std::nan(""));
  return out;
}

double hawser_mbl(const YamlReader& y, const YAML::Node& hawser, const std::string& ctx) {
  const double mbl = y.optional_double(hawser, "mbl", ctx, std::nan(""));
  if (!std::isnan(mbl) && !(mbl > 0.0))
    throw InputError(y.where(hawser["mbl"]), "key 'mbl' in " + ctx + " is not positive", "a minimum breaking load > 0 N");
  return mbl;
}

std::vector<FatigueSpec> parse_fatigue(const YamlReader& y) {
  std::vector<FatigueSpec> out;
  // Line types: their MBL and curve (default chain_studless).
  const std::map<std::string, double> mbls = line_type_mbls(y);
  std::map<std::string, post::TnCurve> curves;
  const YAML::Node lt = y.optional(y.root(), "line_types");
  if (lt.IsDefined() && lt.IsSequence())
    for (std::size_t i = 0; i < lt.size(); ++i) {
      const YAML::Node n = lt[i];
      const std::string ctx = item("line_types", i);
      post::TnCurve curve;
      post::TnCurve::preset("chain_studless", curve);
      const YAML::Node f = y.optional(n, "fatigue");
      if (f.IsDefined()) curve = tn_curve(y, f, ctx);
      curves[y.required_string(n, "name", ctx)] = curve;
    }
  const YAML::Node lines = y.optional(y.root(), "lines");
  if (lines.IsDefined() && lines.IsSequence())
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const YAML::Node n = lines[i];
      const std::string ctx = item("lines", i);
      const YAML::Node segs = y.required(n, "segments", ctx);
      if (!segs.IsSequence() || segs.size() == 0) continue;
      const std::string type = y.required_string(segs[segs.size() - 1], "type", item(YamlReader::key_in("segments", ctx), segs.size() - 1));
      const auto it = mbls.find(type);
      if (it == mbls.end() || std::isnan(it->second)) continue;
      out.push_back({"fairlead_tension", y.required_string(n, "name", ctx), it->second, curves.at(type)});
    }
  // Hawsers with `fatigue`.
  const YAML::Node forces = y.optional(y.root(), "forces");
  if (forces.IsDefined() && forces.IsSequence())
    for (std::size_t i = 0; i < forces.size(); ++i) {
      const YAML::Node n = forces[i];
      const std::string ctx = item("forces", i);
      if (!n.IsMap() || y.optional(n, "type").IsDefined() == false || y.to_string(n["type"], ctx) != "hawser") continue;
      const double mbl = hawser_mbl(y, n, ctx);
      const YAML::Node f = y.optional(n, "fatigue");
      if (!f.IsDefined()) continue;
      if (std::isnan(mbl))
        throw InputError(y.where(f), "key 'fatigue' in " + ctx + " without 'mbl'", "the hawser's mbl (N) beside fatigue");
      out.push_back({"element_force", force_entry_name(y, n, "hawser", i), mbl, tn_curve(y, f, ctx)});
    }
  return out;
}

}  // namespace abreast::io
