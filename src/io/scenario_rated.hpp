// Rated loads of a scenario's lines, hawsers and fenders (issue 14, "fender reactions, hawser and
// line tensions against their rated loads"; docs/design/INTERFACES.md "Answers of a run";
// study/run_answers.hpp checks them). What each is checked against, and why:
//  - a mooring line's fairlead tension against the breaking load of its fairlead segment's line
//    type (`mbl`; the last segment), its anchor tension against that of its anchor segment (the
//    first), each divided by the safety factor `rated_loads.line_safety_factor` (default 1.67:
//    API RP 2SK, 3rd ed. 2005, Table 2, intact system, dynamic analysis; 1.25 damaged);
//  - a hawser with `mbl` against its working load limit WLL = `rated_loads.hawser_wll` × MBL
//    (default 0.55: OCIMF MEG4, 2018, steel wire ropes; 0.50 for synthetic lines and tails);
//  - a fender against its rated reaction: `rated_reaction` (N) on the fender, by default the
//    reaction at the end of its load–deflection curve (a pneumatic fender's curve given to its
//    rated deflection, 60 % for ISO 17357 fenders, ends at its rated reaction).
// A line segment type without `mbl`, a hawser without `mbl`: nothing checked. Errors:
// FILE:LINE: what (expected what).
// Depends on: io/yaml_util.
#pragma once

#include <string>
#include <vector>

#include "io/yaml_util.hpp"

namespace abreast::io {

struct RatedSpec {
  std::string quantity;  ///< "fairlead_tension", "anchor_tension" (a line) or "element_force" (hawser, fender)
  std::string item;      ///< the line's or force element's name
  std::string kind;      ///< "line", "hawser", "fender"
  double rated = 0.0;    ///< N: MBL (lines, hawsers) or rated reaction (fenders)
  double allowed = 0.0;  ///< N: MBL / safety factor, WLL, rated reaction
  std::string basis;     ///< how `allowed` follows from `rated`, with its source
};

inline constexpr double kLineSafetyFactor = 1.67;  ///< API RP 2SK (2005) Table 2: intact, dynamic
inline constexpr double kHawserWll = 0.55;         ///< OCIMF MEG4 (2018): steel wire WLL / MBL

/// The rated loads of the scenario read by `y`: lines first (fairlead, anchor; in file order),
/// then hawsers and fenders in the order of `forces`.
std::vector<RatedSpec> parse_rated_loads(const YamlReader& y);

}  // namespace abreast::io
