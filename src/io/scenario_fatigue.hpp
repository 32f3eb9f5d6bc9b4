// Fatigue inputs of a scenario (docs/design/INTERFACES.md "Answers of a run"; post/fatigue.hpp):
//   line_types: [{..., mbl: 6.0e6, fatigue: {tn_curve: chain_studless}}]   # default chain_studless
//   forces: [{type: hawser, ..., mbl: 2.0e6, fatigue: {tn_curve: wire_six_strand}}]
// tn_curve is a preset name (chain_studless | chain_stud | wire_six_strand | wire_spiral) or
// {M: 3.0, K: 1000} (N R^M = K, R = tension range / MBL). A line's fatigue is that of its
// fairlead tension, with its fairlead segment's type (the last segment): its mbl and curve
// (a line whose fairlead segment has no mbl has no fatigue). A hawser has fatigue when it
// gives `fatigue`, which then needs its `mbl`. Errors: FILE:LINE: what (expected what).
// Read after the rest of the scenario (the keys are already known to be well formed there).
// Depends on: io/yaml_util, post/fatigue.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "io/yaml_util.hpp"
#include "post/fatigue.hpp"

namespace abreast::io {

struct FatigueSpec {
  std::string quantity;  ///< "fairlead_tension" (a line) or "element_force" (a hawser)
  std::string item;      ///< the line's or force element's name
  double mbl = 0.0;      ///< N, the reference breaking strength
  post::TnCurve curve;
};

/// The `mbl` (N) of every entry of `line_types:` by name, NaN where none is given.
std::map<std::string, double> line_type_mbls(const YamlReader& y);

/// The `mbl` (N) of a hawser entry of `forces:` (context ctx), NaN when none is given.
/// @throws InputError when it is given and not positive.
double hawser_mbl(const YamlReader& y, const YAML::Node& hawser, const std::string& ctx);

/// The fatigue inputs of the scenario read by `y`, lines first (in file order), then hawsers.
std::vector<FatigueSpec> parse_fatigue(const YamlReader& y);

}  // namespace abreast::io
