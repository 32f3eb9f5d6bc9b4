// Precise errors for YAML input (docs/design/STYLE.md habit 9): every value is read through a
// YamlReader that knows the file name, so each complaint is "FILE:LINE: what (expected
// what)" with the line of the offending node (YAML::Mark, 1-based here) and its key path,
// e.g. "arm.yaml:14: unknown key 'stiffnes' in forces[0] (expected one of: type, ...)".
// Generic: used by the multibody scenario and the frequency-domain case parsers.
// Command-line overrides (`abreast simulate|solve --set KEY=VALUE`, `--sweep`): a YamlOverride
// replaces (or adds, as a new leaf of an existing map) the node at a dotted key path
// ("waves.heading_deg", "lines.3.pretension": a number indexes a list, 0-based) by VALUE
// parsed as YAML (a scalar or a flow collection, "[0, 0, -9.8]"). A path through a missing
// key, a list index out of range or a scalar is an InputError naming the argument
// ("--set lines.9.pretension: ..."). The reader built with overrides reports the nodes they
// put in as "--set KEY" (where()), not as a line of the file.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <yaml-cpp/yaml.h>

namespace abreast::io {

/// One `--set KEY=VALUE` (or `--sweep KEY=...` value): `option` names it in messages.
struct YamlOverride {
  std::string key;    ///< dotted path, "waves.heading_deg"
  std::string value;  ///< YAML text of the new value
  std::string option = "--set";
  /// "--set waves.heading_deg": where the reader locates errors in the value.
  std::string where() const { return option + " " + key; }
};

/// Splits "KEY=VALUE" given to `option`; InputError (naming the option) without '=' or key.
YamlOverride parse_override(const std::string& argument, const std::string& option = "--set");

/// Text that identifies a list of overrides ("" when empty): a scenario's or case's text is
/// followed by it where the run's identity is recorded (checkpoint, run file, database).
std::string overrides_text(const std::vector<YamlOverride>& overrides);

class YamlReader {
 public:
  /// Parses `text`; `file` names it in messages. @throws InputError on a syntax error.
  YamlReader(const std::string& text, std::string file);
  /// Parses `text`, then applies `overrides` in order. @throws InputError for a syntax error
  /// (file line or override) or a key path that is not there.
  YamlReader(const std::string& text, std::string file, const std::vector<YamlOverride>& overrides);
  /// Reads and parses a file. @throws InputError if it cannot be read or parsed.
  static YamlReader from_file(const std::string& path);

  const YAML::Node& root() const { return root_; }
  const std::string& file() const { return file_; }
  /// "FILE:LINE" of a node; "--set KEY" for a node an override put in (or inside one).
  std::string where(const YAML::Node& node) const;

  /// Throws unless `node` is a map; `context` names it ("bodies[0]", "the top level").
  void expect_map(const YAML::Node& node, const std::string& context) const;
  /// Throws unless `node` is a sequence.
  void expect_sequence(const YAML::Node& node, const std::string& context) const;
  /// Throws on the first key of the map not in `allowed`, listing them.
  void check_keys(const YAML::Node& map, const std::string& context, const std::vector<std::string>& allowed) const;

  /// The value of a required key; throws "missing key 'k' in context".
  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& context) const;
  /// The value of an optional key, or an undefined node.
  YAML::Node optional(const YAML::Node& map, const std::string& key) const;

  /// A finite real (or ±inf when allow_inf): "inf", ".inf", 1e4 ... NaN is refused.
  double to_double(const YAML::Node& value, const std::string& what, bool allow_inf = false) const;
  std::string to_string(const YAML::Node& value, const std::string& what) const;
  bool to_bool(const YAML::Node& value, const std::string& what) const;
  /// A list of reals; `size` ≥ 0 requires that many.
  std::vector<double> to_doubles(const YAML::Node& value, const std::string& what, int size = -1) const;
  Eigen::Vector3d to_vector3(const YAML::Node& value, const std::string& what) const;
  /// A list of rows of reals, each of `cols` entries (cols < 0: any, all equal).
  std::vector<std::vector<double>> to_matrix(const YAML::Node& value, const std::string& what, int cols = -1) const;

  double required_double(const YAML::Node& map, const std::string& key, const std::string& context,
                         bool allow_inf = false) const;
  double optional_double(const YAML::Node& map, const std::string& key, const std::string& context, double fallback,
                         bool allow_inf = false) const;
  std::string required_string(const YAML::Node& map, const std::string& key, const std::string& context) const;
  Eigen::Vector3d required_vector3(const YAML::Node& map, const std::string& key, const std::string& context) const;
  Eigen::Vector3d optional_vector3(const YAML::Node& map, const std::string& key, const std::string& context,
                                   const Eigen::Vector3d& fallback) const;

  /// "key 'k' in context" (or "key 'k'" when context is empty).
  static std::string key_in(const std::string& key, const std::string& context);

 private:
  void apply(const YamlOverride& o);
  YAML::Node root_;
  std::string file_;
  std::vector<std::pair<YAML::Node, std::string>> overridden_;  // node, "--set KEY"
};

}  // namespace abreast::io
