// Marine loading arms of a multibody scenario (docs/loading_arms.md; docs/design/INTERFACES.md
// "Loading arms"): the `loading_arms` section → per arm three bodies (NAME_riser, NAME_inboard,
// NAME_outboard) and four joints (NAME_slew, NAME_inboard, NAME_outboard hinges, NAME_swivel
// spherical at the manifold) in Scenario::model, placed by the closed-form inverse kinematics of
// mbd/loading_arm.hpp so that each tip sits on its manifold point at t = 0. Internal to
// io/scenario_yaml.cpp: every complaint is an InputError "FILE:LINE: what (expected what)".
//
//   loading_arms:
//     count: 4                 # optional (default 1, or the entries of `arms`): arms arm1 … arm4
//     spacing: [5.0, 0, 0]     # optional, m: arm k's base and manifold points + (k − 1) spacing
//                              # (in each body's axes; both bodies' axes taken as parallel)
//     base: {body: flng, point: [x, y, z]}        # riser foot, body axes about its COG (ground: global)
//     manifold: {body: lngc, point: [x, y, z]}    # the tip's spherical joint
//     riser_height: 6.0        # m
//     inboard_length: 12.0     # m
//     outboard_length: 10.0    # m
//     riser_mass: 4000.0       # kg
//     inboard_mass: 3000.0     # kg
//     outboard_mass: 2500.0    # kg, coupler included
//     counterweight: {mass: 2000.0, distance: 3.0}   # optional; m behind the inboard hinge
//     pipe_radius: 0.2         # optional, m (links' inertia)
//     envelope: {slew_deg: {alarm: [-20, 20], disconnect: [-30, 30]},
//                inboard_deg: {...}, outboard_deg: {...}}   # optional, mbd::default_arm_envelope()
//     arms:                    # optional: one map per arm, any key above (but count, spacing,
//       - {name: arm1}         # arms) overriding the section's; name defaults to armK
//
// An arm that cannot reach its manifold is refused at its entry (or at the section, for arms
// made by `count`): "arm 'arm2' cannot reach its manifold: distance 31.2 m, reach 2.0–22.0 m
// (expected …)"; so is a manifold straight above the slew axis and an arm whose inverse
// kinematics lies outside its disconnection envelope.
#pragma once

#include <memory>

#include "io/scenario_yaml.hpp"
#include "io/yaml_util.hpp"

namespace abreast::io {

/// Parses `loading_arms` (when present) and appends the arms to s.model; null without it.
/// Call after the bodies are in s.model.
std::shared_ptr<ArmsScenario> parse_loading_arms(const YamlReader& y, Scenario& s);

}  // namespace abreast::io
