// See checkpoint.hpp.
#include "io/checkpoint.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/netcdf_file.hpp"

namespace abreast::io {
namespace {

constexpr int kFormat = 1;
constexpr const char* kTitle = "abreast simulation checkpoint";

// 1-based line of the first difference between two texts.
long first_differing_line(const std::string& a, const std::string& b) {
  long line = 1;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (a[i] != b[i]) return line;
    if (a[i] == '\n') ++line;
  }
  return line;
}

}  // namespace

std::string file_digest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "unreadable";
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const std::string b = bytes.str();
  return fmt::format("{} bytes, hash {:016x}", b.size(), std::hash<std::string_view>{}(b));
}

std::string scenario_inputs_digest(const Scenario& sc) {
  std::string d = sc.floating ? file_digest(sc.floating->database_file) : std::string();
  for (const auto& f : sc.loading_files) d += "; loading: " + file_digest(f);  // none: as before
  return d;
}

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c, const SimulationRecord& record) {
  NetcdfFile::write(path, [&](NetcdfFile& nc) {
    auto doubles = [&](const std::string& name, const std::vector<double>& v) {
      if (v.empty()) return;  // absent reads back as empty (a zero-length dimension would be unlimited)
      const int d = nc.define_dimension("n_" + name, v.size());
      nc.put(nc.define_double(name, {d}), v);
    };
    auto strings = [&](const std::string& name, const std::vector<std::string>& v) {
      if (v.empty()) return;
      const int d = nc.define_dimension("n_" + name, v.size());
      nc.put(nc.define_string(name, {d}), v);
    };
    nc.put_attribute(NetcdfFile::kGlobal, "title", std::string(kTitle));
    nc.put_attribute(NetcdfFile::kGlobal, "abreast_version", c.abreast_version);
    nc.put_attribute(NetcdfFile::kGlobal, "checkpoint_format", kFormat);
    nc.put_attribute(NetcdfFile::kGlobal, "scenario_file", c.scenario_file);
    nc.put_attribute(NetcdfFile::kGlobal, "time_step", c.time_step);
    nc.put_attribute(NetcdfFile::kGlobal, "steps", static_cast<double>(c.steps));
    nc.put_attribute(NetcdfFile::kGlobal, "time", c.time);
    // Texts of any length as string variables (large attributes are an HDF5 limit).
    strings("scenario_text", {c.scenario_text});
    strings("inputs_digest", {c.inputs_digest});
    doubles("simulator_data", c.simulator);
    std::vector<std::string> names;
    std::vector<double> values;
    for (const auto& [n, v] : c.statistics) names.push_back(n), values.push_back(v);
    strings("statistic_name", names);
    doubles("statistic", values);
    strings("run_warning", c.warnings);
    for (const RecordSeries& s : record_series()) doubles(std::string("record_") + s.name, record.*s.values);
    doubles("record_connection_stiffness", record.connection_stiffness);
  });
}

Checkpoint read_checkpoint(const std::filesystem::path& path, SimulationRecord& record) {
  const std::string file = path.string();
  const auto bad = [&](const std::string& what) {
    return InputError(file, what, "a checkpoint written by abreast simulate --checkpoint");
  };
  if (!std::filesystem::exists(path)) throw bad("no such file");
  try {
    const NetcdfReader nc(path);
    if (!nc.has_attribute("title") || nc.text_attribute("title") != kTitle) throw bad("not a simulation checkpoint");
    if (const double f = nc.double_attribute("checkpoint_format"); f != kFormat)
      throw bad(fmt::format("checkpoint format {} (this abreast reads format {})", f, kFormat));
    Checkpoint c;
    c.abreast_version = nc.text_attribute("abreast_version");
    c.scenario_file = nc.text_attribute("scenario_file");
    c.time_step = nc.double_attribute("time_step");
    const double steps = nc.double_attribute("steps");
    if (!(steps >= 0) || steps != std::floor(steps)) throw bad(fmt::format("steps = {} is not a count", steps));
    c.steps = static_cast<long>(steps);
    c.time = nc.double_attribute("time");
    const auto one = [&](const std::string& name) {
      const std::vector<std::string> v = nc.strings(name);
      if (v.size() != 1) throw bad(fmt::format("'{}' has {} entries (expected 1)", name, v.size()));
      return v.front();
    };
    const auto doubles = [&](const std::string& name) {
      return nc.has_variable(name) ? nc.doubles(name) : std::vector<double>{};
    };
    const auto strings = [&](const std::string& name) {
      return nc.has_variable(name) ? nc.strings(name) : std::vector<std::string>{};
    };
    c.scenario_text = one("scenario_text");
    c.inputs_digest = one("inputs_digest");
    c.simulator = doubles("simulator_data");
    const std::vector<std::string> names = strings("statistic_name");
    const std::vector<double> values = doubles("statistic");
    if (names.size() != values.size()) throw bad("statistic_name and statistic differ in length");
    for (std::size_t i = 0; i < names.size(); ++i) c.statistics.emplace_back(names[i], values[i]);
    c.warnings = strings("run_warning");
    for (const RecordSeries& s : record_series()) record.*s.values = doubles(std::string("record_") + s.name);
    record.connection_stiffness = doubles("record_connection_stiffness");
    return c;
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw bad(fmt::format("unreadable ({})", e.what()));
  }
}

void check_checkpoint(const Checkpoint& c, const Scenario& sc, const std::filesystem::path& path) {
  const std::string ckpt = path.string();
  if (c.scenario_text != sc.text)
    throw InputError(file_line(sc.file, first_differing_line(c.scenario_text, sc.text)),
                     fmt::format("the scenario differs from the one checkpoint '{}' was written for ('{}'); a run "
                                 "resumes only with the scenario it started with",
                                 ckpt, c.scenario_file),
                     "the same scenario text");
  if (const std::string d = scenario_inputs_digest(sc); c.inputs_digest != d)
    throw InputError(sc.file,
                     fmt::format("the hydrodynamic database '{}' or a loading case differs from the one checkpoint '{}' was written "
                                 "with ({} then, {} now)",
                                 sc.floating ? sc.floating->database_file : std::string(), ckpt, c.inputs_digest, d),
                     "the same database file");
  if (c.abreast_version != ABREAST_VERSION)
    throw InputError(ckpt, fmt::format("written by abreast {}, this is {}", c.abreast_version, ABREAST_VERSION),
                     "a checkpoint of the same abreast version (bit-for-bit continuation)");
  if (c.time_step != sc.options.time_step)
    throw InputError(ckpt, fmt::format("time step {} s, the scenario's {} s", c.time_step, sc.options.time_step),
                     "the scenario's time step");
}

}  // namespace abreast::io
