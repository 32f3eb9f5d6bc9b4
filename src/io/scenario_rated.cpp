// See scenario_rated.hpp.
#include "io/scenario_rated.hpp"

#include <cmath>
#include <map>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/force_yaml.hpp"
#include "io/scenario_fatigue.hpp"

namespace abreast::io {
namespace {

std::string item(const std::string& list, std::size_t i) { return list + "[" + std::to_string(i) + "]"; }

}  // namespace

std::vector<RatedSpec> parse_rated_loads(const YamlReader& y) {
  double sf = kLineSafetyFactor, wll = kHawserWll;
  if (const YAML::Node r = y.optional(y.root(), "rated_loads"); r.IsDefined()) {
    const std::string ctx = "rated_loads";
    y.expect_map(r, ctx);
    y.check_keys(r, ctx, {"line_safety_factor", "hawser_wll"});
    sf = y.optional_double(r, "line_safety_factor", ctx, sf);
    if (!(sf >= 1.0))
      throw InputError(y.where(r["line_safety_factor"]), "key 'line_safety_factor' in rated_loads is below 1",
                       "a safety factor >= 1 on the breaking load");
    wll = y.optional_double(r, "hawser_wll", ctx, wll);
    if (!(wll > 0.0 && wll <= 1.0))
      throw InputError(y.where(r["hawser_wll"]), "key 'hawser_wll' in rated_loads is outside (0, 1]",
                       "the working load limit as a fraction of the MBL, e.g. 0.55");
  }
  std::vector<RatedSpec> out;
  // Lines: the MBL of their anchor and fairlead segments' types.
  const std::map<std::string, double> type_mbl = line_type_mbls(y);  // io/scenario_fatigue.hpp
  const std::string line_basis = fmt::format("MBL / {:g} (line_safety_factor; API RP 2SK intact, dynamic: 1.67)", sf);
  const YAML::Node lines = y.optional(y.root(), "lines");
  if (lines.IsDefined() && lines.IsSequence())
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const std::string ctx = item("lines", i);
      const YAML::Node segs = y.required(lines[i], "segments", ctx);
      if (!segs.IsSequence() || segs.size() == 0) continue;
      const std::string name = y.required_string(lines[i], "name", ctx);
      const std::string sctx = YamlReader::key_in("segments", ctx);
      const auto mbl_of = [&](std::size_t k) {
        const auto it = type_mbl.find(y.required_string(segs[k], "type", item(sctx, k)));
        return it == type_mbl.end() ? std::nan("") : it->second;
      };
      const double fairlead = mbl_of(segs.size() - 1), anchor = mbl_of(0);
      if (!std::isnan(fairlead)) out.push_back({"fairlead_tension", name, "line", fairlead, fairlead / sf, line_basis});
      if (!std::isnan(anchor)) out.push_back({"anchor_tension", name, "line", anchor, anchor / sf, line_basis});
    }
  // Hawsers with an MBL, every fender.
  const std::string hawser_basis = fmt::format("WLL = {:g} MBL (hawser_wll; OCIMF MEG4: 0.55 steel wire, 0.50 synthetic)", wll);
  const YAML::Node forces = y.optional(y.root(), "forces");
  if (forces.IsDefined() && forces.IsSequence())
    for (std::size_t i = 0; i < forces.size(); ++i) {
      const YAML::Node n = forces[i];
      const std::string ctx = item("forces", i);
      if (!n.IsMap() || !y.optional(n, "type").IsDefined()) continue;
      const std::string type = y.to_string(n["type"], ctx);
      const std::string name = force_entry_name(y, n, type, i);
      if (type == "hawser") {
        const double mbl = hawser_mbl(y, n, ctx);
        if (std::isnan(mbl)) continue;
        out.push_back({"element_force", name, "hawser", mbl, wll * mbl, hawser_basis});
      } else if (type == "fender") {
        double rated = std::nan("");
        std::string basis = "rated_reaction";
        if (y.optional(n, "rated_reaction").IsDefined()) {
          rated = y.required_double(n, "rated_reaction", ctx);
          if (!(rated > 0.0))
            throw InputError(y.where(n["rated_reaction"]), "key 'rated_reaction' in " + ctx + " is not positive",
                             "the fender's rated reaction > 0 N");
        } else {
          // The curve's last reaction (the fender parser has checked the curve).
          const YAML::Node c = y.optional(n, "curve");
          if (!c.IsDefined() || !c.IsSequence() || c.size() == 0 || !c[c.size() - 1].IsSequence() || c[c.size() - 1].size() != 2)
            continue;
          rated = y.to_double(c[c.size() - 1][1], YamlReader::key_in("curve", ctx));
          basis = "rated reaction = the curve's last reaction (no rated_reaction given)";
        }
        if (rated > 0.0) out.push_back({"element_force", name, "fender", rated, rated, basis});
      }
    }
  return out;
}

}  // namespace abreast::io
