// The registry of force-element types of the scenario file (docs/design/INTERFACES.md,
// "Multibody simulation", `forces:`): type name → its keys and its YAML factory, which reads
// one entry and appends the element to the model (a plain-value mbd::ForceElement for the
// built-in kinds, an mbd::Force for any other). The physics classes (mbd/forces.hpp,
// mbd/linear_force.hpp) take plain values and never see YAML; each type's parser lives in
// io/force_yaml_<kind>.cpp next to the others. Adding a type = its mbd::Force class, its
// parser, and one line in force_types() (force_yaml.cpp): see docs/multibody.md.
//
// Anchor points: every point key `K` (point, point1, point2) has the alternative `K_body`,
// the same point given in the body's own axes relative to its centre of gravity (m);
// exactly one of the two may be given.
#pragma once

#include <string>
#include <vector>

#include "io/yaml_util.hpp"
#include "mbd/curve.hpp"
#include "mbd/model.hpp"

namespace abreast::io {

/// The name of the entry `node` of `forces:` (forces[index], of type `type`) as the element
/// gets it: its `name:`, else type + index. (Also what the fatigue and rated-load inputs,
/// which read the same entries, call it.)
std::string force_entry_name(const YamlReader& y, const YAML::Node& node, const std::string& type, std::size_t index);

/// One entry of `forces:` being read: the reader, the model parsed so far (bodies known),
/// the node, its context ("forces[3]") and its type; helpers whose errors name file and line.
struct ForceYaml {
  const YamlReader& y;
  mbd::Model& model;
  YAML::Node node;
  std::string ctx;   ///< "forces[i]"
  std::string type;  ///< the `type:` value
  std::size_t index; ///< i

  /// `name:` or type + index.
  std::string name() const;
  /// The body named by `key` (kGround for "ground"); an unknown name lists the known ones.
  int body(const std::string& key) const;
  /// A body that moves (not the ground).
  int moving_body(const std::string& key) const;
  /// The anchor on `body` given by `key` (global at t = 0) or `key_body` (body axes).
  /// Missing both: an error if required, else the body's COG.
  mbd::Anchor anchor(int body, const std::string& key, bool required) const;
  /// A unit 3-vector (|a| = 1 within 1e-6).
  mbd::Vec3 unit(const std::string& key) const;
  /// `curve:` as [[x, y], ...] with increasing x.
  mbd::Curve curve() const;
  /// An optional real ≥ 0 (fallback when absent); `units` for the message.
  double non_negative(const std::string& key, double fallback, const std::string& units) const;
  /// body1 ≠ body2, or an error at `body2`.
  void distinct(int body1, int body2) const;
};

/// A registered force type: its name, its keys besides `name` and `type`, its factory.
struct ForceTypeInfo {
  std::string name;
  std::vector<std::string> keys;
  void (*parse)(const ForceYaml& entry);
};

/// Every force type the scenario file knows, in the order the documentation lists them.
const std::vector<ForceTypeInfo>& force_types();

/// Reads entry i of `forces:` and appends it to `model` (unknown types and keys are errors
/// listing the allowed ones).
void parse_force(const YamlReader& y, mbd::Model& model, const YAML::Node& node, std::size_t i);

/// Keys of two-point elements: body1, point1, point1_body, body2, point2, point2_body.
std::vector<std::string> two_point_keys(std::vector<std::string> more);

// The factories (io/force_yaml_builtin.cpp, io/force_yaml_linear.cpp).
void parse_spring(const ForceYaml& e);
void parse_hawser(const ForceYaml& e);
void parse_fender(const ForceYaml& e);
void parse_constant(const ForceYaml& e);
void parse_tabulated(const ForceYaml& e);
void parse_linear(const ForceYaml& e);

}  // namespace abreast::io
