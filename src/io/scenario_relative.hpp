// `relative_motion` of a multibody scenario (added for the reference job, issue 14;
// docs/design/INTERFACES.md "The reference job"): two bodies and gap stations between them.
//   relative_motion:
//     bodies: [flng, lngc]             # body1, body2: the motion of body2 relative to body1
//     gaps:                            # optional: gap widths
//       - {name: midship, point1: [x, y, z], point2: [x, y, z], direction: [0, 1, 0]}
// point1 (on body1) and point2 (on body2) are global at t = 0, or `point1_body`/`point2_body`
// in the body's axes about its COG; direction is a unit vector, global at t = 0, turning with
// body1. The gap width is direction·(x2 − x1) with both points moving with their bodies (the
// hull-to-hull distance along the direction when the points are on the facing sides).
// Output (study/simulation_study.cpp, io/simulation_output.cpp): relative_motion (time, dof) =
// motion(body2) − motion(body1) (metres and radians: the relative yaw is its Yaw column) and
// gap_width (time, gap). Internal to io/scenario_yaml.cpp: complaints are InputErrors
// "FILE:LINE: what (expected what)".
#pragma once

#include "io/scenario_yaml.hpp"
#include "io/yaml_util.hpp"

namespace abreast::io {

/// Reads `relative_motion` into s.relative_motion (nothing without the key). Call after the bodies.
void parse_relative_motion(const YamlReader& y, Scenario& s);

}  // namespace abreast::io
