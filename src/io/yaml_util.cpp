// See yaml_util.hpp.
#include "io/yaml_util.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"

namespace abreast::io {

namespace {
std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
  return s;
}
std::string kind(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Null: return "nothing";
    default: return "nothing";
  }
}
}  // namespace

YamlReader::YamlReader(const std::string& text, std::string file) : file_(std::move(file)) {
  try {
    root_ = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file_line(file_, e.mark.line + 1), "YAML syntax error: " + e.msg, "valid YAML");
  }
}

YamlOverride parse_override(const std::string& argument, const std::string& option) {
  const std::size_t eq = argument.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(option + " " + argument, "no KEY=VALUE", "a dotted key, '=' and a YAML value, e.g. waves.heading_deg=90");
  YamlOverride o;
  o.key = argument.substr(0, eq);
  o.value = argument.substr(eq + 1);
  o.option = option;
  return o;
}

std::string overrides_text(const std::vector<YamlOverride>& overrides) {
  std::string s;
  for (const auto& o : overrides) s += "\n# override " + o.key + "=" + o.value;
  return s.empty() ? s : s + "\n";
}

YamlReader::YamlReader(const std::string& text, std::string file, const std::vector<YamlOverride>& overrides)
    : YamlReader(text, std::move(file)) {
  for (const auto& o : overrides) apply(o);
}

namespace {
// Every node of a value (itself, and the keys and values inside it).
void collect(const YAML::Node& n, const std::string& label, std::vector<std::pair<YAML::Node, std::string>>& out) {
  out.emplace_back(n, label);
  if (n.IsSequence())
    for (const auto& c : n) collect(c, label, out);
  else if (n.IsMap())
    for (const auto& kv : n) collect(kv.first, label, out), collect(kv.second, label, out);
}
}  // namespace

void YamlReader::apply(const YamlOverride& o) {
  const std::string label = o.where();
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw InputError(label, "YAML syntax error in '" + o.value + "': " + e.msg, "a YAML scalar or flow value");
  }
  std::vector<std::string> parts;
  std::string part;
  std::stringstream ss(o.key);
  while (std::getline(ss, part, '.')) parts.push_back(part);
  if (!o.key.empty() && o.key.back() == '.') parts.emplace_back();
  for (const auto& p : parts)
    if (p.empty()) throw InputError(label, "empty key in '" + o.key + "'", "a dotted key path, e.g. waves.heading_deg");
  // Walk down to the parent of the leaf: every step must exist.
  YAML::Node node = root_;
  std::string path = file_;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& k = parts[i];
    const bool leaf = i + 1 == parts.size();
    YAML::Node next;
    if (node.IsSequence()) {
      char* end = nullptr;
      const long idx = std::strtol(k.c_str(), &end, 10);
      if (*end != '\0' || idx < 0 || static_cast<std::size_t>(idx) >= node.size())
        throw InputError(label, fmt::format("'{}' is not an item of {} (a list of {})", k, path, node.size()),
                         fmt::format("an index 0 to {}", node.size() == 0 ? 0 : node.size() - 1));
      next = node[static_cast<std::size_t>(idx)];
      if (leaf) {
        node[static_cast<std::size_t>(idx)] = value;
        collect(node[static_cast<std::size_t>(idx)], label, overridden_);
        return;
      }
    } else if (node.IsMap() || (node.IsNull() && i == 0)) {
      const YAML::Node& view = node;  // const: looking up does not add the key
      const YAML::Node existing = view[k];
      if (leaf) {
        node[k] = value;
        collect(node[k], label, overridden_);
        for (const auto& kv : node)  // the key too: "unknown key" of a new leaf names the argument
          if (kv.first.IsScalar() && kv.first.Scalar() == k) overridden_.emplace_back(kv.first, label);
        return;
      }
      if (!existing.IsDefined() || existing.IsNull())
        throw InputError(label, fmt::format("no key '{}' in {}", k, path),
                         "a key path that is in the file (only its last key may be new)");
      next = node[k];
    } else {
      throw InputError(label, fmt::format("{} is a value, not a map or a list, so it has no '{}'", path, k),
                       "a key path that is in the file (only its last key may be new)");
    }
    path = (i == 0 ? "" : path + ".") + k;
    node.reset(next);
  }
}

YamlReader YamlReader::from_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot read the file", "a readable YAML file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return YamlReader(ss.str(), path);
}

std::string YamlReader::where(const YAML::Node& node) const {
  for (auto it = overridden_.rbegin(); it != overridden_.rend(); ++it)  // the last override of a key wins
    if (it->first.is(node)) return it->second;
  const YAML::Mark m = node.Mark();
  return file_line(file_, m.line >= 0 ? m.line + 1 : 0);
}

std::string YamlReader::key_in(const std::string& key, const std::string& context) {
  return context.empty() ? "key '" + key + "'" : "key '" + key + "' in " + context;
}

void YamlReader::expect_map(const YAML::Node& node, const std::string& context) const {
  if (!node.IsMap()) throw InputError(where(node), context + " is " + kind(node), "a map of keys and values");
}

void YamlReader::expect_sequence(const YAML::Node& node, const std::string& context) const {
  if (!node.IsSequence()) throw InputError(where(node), context + " is " + kind(node), "a list");
}

void YamlReader::check_keys(const YAML::Node& map, const std::string& context,
                            const std::vector<std::string>& allowed) const {
  expect_map(map, context);
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.Scalar();
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == key;
    if (!ok) throw InputError(where(it->first), "unknown key '" + key + "' in " + context, "one of: " + join(allowed));
  }
}

YAML::Node YamlReader::required(const YAML::Node& map, const std::string& key, const std::string& context) const {
  expect_map(map, context);
  YAML::Node v = map[key];
  if (!v.IsDefined() || v.IsNull()) throw InputError(where(map), "missing " + key_in(key, context));
  return v;
}

YAML::Node YamlReader::optional(const YAML::Node& map, const std::string& key) const {
  if (!map.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node v = map[key];
  return v;
}

double YamlReader::to_double(const YAML::Node& value, const std::string& what, bool allow_inf) const {
  const std::string expected = allow_inf ? "a real number or inf" : "a finite real number";
  if (!value.IsScalar()) throw InputError(where(value), what + " is " + kind(value), expected);
  const std::string s = value.Scalar();
  std::string t = s;
  if (t == ".inf" || t == "+.inf" || t == ".Inf" || t == "inf" || t == "+inf" || t == "Infinity") t = "inf";
  if (t == "-.inf" || t == "-.Inf" || t == "-inf" || t == "-Infinity") t = "-inf";
  if (t == ".nan" || t == ".NaN" || t == ".NAN" || t == "nan" || t == "NaN")
    throw InputError(where(value), what + " is NaN", expected);
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size())
    throw InputError(where(value), what + " is '" + s + "', not a number", expected);
  if (std::isnan(x)) throw InputError(where(value), what + " is NaN", expected);
  if (std::isinf(x) && !allow_inf) throw InputError(where(value), what + " is infinite", expected);
  return x;
}

std::string YamlReader::to_string(const YAML::Node& value, const std::string& what) const {
  if (!value.IsScalar()) throw InputError(where(value), what + " is " + kind(value), "a string");
  return value.Scalar();
}

bool YamlReader::to_bool(const YAML::Node& value, const std::string& what) const {
  const std::string s = value.IsScalar() ? value.Scalar() : "";
  if (s == "true" || s == "True" || s == "yes") return true;
  if (s == "false" || s == "False" || s == "no") return false;
  throw InputError(where(value), what + " is " + kind(value), "true or false");
}

std::vector<double> YamlReader::to_doubles(const YAML::Node& value, const std::string& what, int size) const {
  const std::string expected = size >= 0 ? "a list of " + std::to_string(size) + " real numbers" : "a list of real numbers";
  if (!value.IsSequence()) throw InputError(where(value), what + " is " + kind(value), expected);
  if (size >= 0 && static_cast<int>(value.size()) != size)
    throw InputError(where(value), what + " has " + std::to_string(value.size()) + " entries", expected);
  std::vector<double> out;
  for (std::size_t i = 0; i < value.size(); ++i)
    out.push_back(to_double(value[i], what + "[" + std::to_string(i) + "]"));
  return out;
}

Eigen::Vector3d YamlReader::to_vector3(const YAML::Node& value, const std::string& what) const {
  const auto v = to_doubles(value, what, 3);
  return {v[0], v[1], v[2]};
}

std::vector<std::vector<double>> YamlReader::to_matrix(const YAML::Node& value, const std::string& what,
                                                       int cols) const {
  if (!value.IsSequence()) throw InputError(where(value), what + " is " + kind(value), "a list of rows");
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const int n = cols >= 0 ? cols : (rows.empty() ? -1 : static_cast<int>(rows[0].size()));
    rows.push_back(to_doubles(value[i], what + "[" + std::to_string(i) + "]", n));
  }
  return rows;
}

double YamlReader::required_double(const YAML::Node& map, const std::string& key, const std::string& context,
                                   bool allow_inf) const {
  return to_double(required(map, key, context), key_in(key, context), allow_inf);
}

double YamlReader::optional_double(const YAML::Node& map, const std::string& key, const std::string& context,
                                   double fallback, bool allow_inf) const {
  const YAML::Node v = optional(map, key);
  return v.IsDefined() && !v.IsNull() ? to_double(v, key_in(key, context), allow_inf) : fallback;
}

std::string YamlReader::required_string(const YAML::Node& map, const std::string& key,
                                        const std::string& context) const {
  return to_string(required(map, key, context), key_in(key, context));
}

Eigen::Vector3d YamlReader::required_vector3(const YAML::Node& map, const std::string& key,
                                             const std::string& context) const {
  return to_vector3(required(map, key, context), key_in(key, context));
}

Eigen::Vector3d YamlReader::optional_vector3(const YAML::Node& map, const std::string& key, const std::string& context,
                                             const Eigen::Vector3d& fallback) const {
  const YAML::Node v = optional(map, key);
  return v.IsDefined() && !v.IsNull() ? to_vector3(v, key_in(key, context)) : fallback;
}

}  // namespace abreast::io
