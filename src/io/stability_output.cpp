// See stability_output.hpp.
#include "io/stability_output.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <stdexcept>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/netcdf_file.hpp"

namespace abreast::io {
namespace {

constexpr const char* kTitle = "abreast stability";

// A CSV field (RFC 4180 §2): quoted when it holds a comma, a quote or a line break.
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    q += c;
    if (c == '"') q += c;
  }
  q += '"';
  return q;
}

std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.10g}", v) : std::string(); }

struct Vars {
  int displacement, draft, heel, trim, kg, gm, gm_fluid, gz, value, required, margin, pass;
};

Vars define_block(NetcdfFile& f, const std::string& prefix, const std::vector<int>& lead, int ship, int heel, int criterion) {
  const auto dims = [&](std::vector<int> d) {
    std::vector<int> all = lead;
    all.insert(all.end(), d.begin(), d.end());
    return all;
  };
  const auto var = [&](const std::string& name, std::vector<int> d, const std::string& units, const std::string& what) {
    const int v = f.define_double(prefix + name, dims(std::move(d)));
    f.put_attribute(v, "units", units);
    f.put_attribute(v, "long_name", what);
    return v;
  };
  Vars v{};
  v.displacement = var("displacement", {ship}, "kg", "displacement (mass of the loading condition)");
  v.draft = var("draft", {ship}, "m", "draft of the ship's origin at equilibrium");
  v.heel = var("equilibrium_heel", {ship}, "rad", "heel at equilibrium, positive starboard down");
  v.trim = var("equilibrium_trim", {ship}, "rad", "trim at equilibrium, positive bow down");
  v.kg = var("KG", {ship}, "m", "centre of gravity above the origin, upright");
  v.gm = var("GM", {ship}, "m", "upright metacentric height (solid)");
  v.gm_fluid = var("GM_fluid", {ship}, "m", "upright metacentric height corrected for free surfaces");
  v.gz = var("gz", {ship, heel}, "m", "righting lever GZ with free trim");
  v.value = var("criterion_value", {ship, criterion}, "see criterion_unit", "value of the criterion");
  v.required = var("criterion_required", {ship, criterion}, "see criterion_unit", "required value of the criterion");
  v.margin = var("criterion_margin", {ship, criterion}, "see criterion_unit",
                 "margin of the criterion, positive when it passes (see criterion_limit_type)");
  v.pass = f.define_int(prefix + "criterion_pass", dims({ship, criterion}));
  f.put_attribute(v.pass, "units", "1");
  f.put_attribute(v.pass, "long_name", "1 passes, 0 fails, -1 not evaluated for that ship");
  return v;
}

void put_block(NetcdfFile& f, const Vars& v, const StabilityTable& t, const std::vector<const StabilityBlock*>& blocks) {
  std::vector<double> disp, draft, heel, trim, kg, gm, gmf, gz, value, required, margin;
  std::vector<int> pass;
  const auto add = [](std::vector<double>& to, const std::vector<double>& from) { to.insert(to.end(), from.begin(), from.end()); };
  for (const StabilityBlock* b : blocks) {
    add(disp, b->displacement);
    add(draft, b->draft);
    add(heel, b->heel);
    add(trim, b->trim);
    add(kg, b->kg);
    add(gm, b->gm);
    add(gmf, b->gm_fluid);
    add(gz, b->gz);
    add(value, b->criterion_value);
    add(required, b->criterion_required);
    for (std::size_t s = 0; s < t.ships.size(); ++s)
      for (std::size_t c = 0; c < t.criteria.size(); ++c) margin.push_back(t.margin(*b, s, c));
    pass.insert(pass.end(), b->criterion_pass.begin(), b->criterion_pass.end());
  }
  f.put(v.displacement, disp);
  f.put(v.draft, draft);
  f.put(v.heel, heel);
  f.put(v.trim, trim);
  f.put(v.kg, kg);
  f.put(v.gm, gm);
  f.put(v.gm_fluid, gmf);
  f.put(v.gz, gz);
  f.put(v.value, value);
  f.put(v.required, required);
  f.put(v.margin, margin);
  f.put(v.pass, pass);
}

void check_sizes(const StabilityTable& t, const StabilityBlock& b) {
  const std::size_t ns = t.ships.size(), nc = t.criteria.size();
  for (const auto* v : {&b.displacement, &b.draft, &b.heel, &b.trim, &b.kg, &b.gm, &b.gm_fluid})
    if (v->size() != ns) throw std::logic_error("stability table: a per-ship column of the wrong length");
  if (b.gz.size() != ns * t.heels.size() || b.criterion_value.size() != ns * nc || b.criterion_required.size() != ns * nc ||
      b.criterion_pass.size() != ns * nc)
    throw std::logic_error("stability table: a (ship, heel) or (ship, criterion) column of the wrong length");
}

// Runs `write` on a temporary file renamed over `path`; any failure (NetCDF's or the file
// system's) becomes one InputError naming the path, the temporary file removed.
void write_or_fail(const std::filesystem::path& path, const std::function<void(const std::filesystem::path&)>& write) {
  if (std::filesystem::is_directory(path)) throw InputError(path.string(), "is a directory", "a file path to write");
  try {
    write_atomically(path, write);
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    std::string what = e.what();
    const std::size_t colon = what.rfind(": ");  // nc_strerror's text, without the temporary name
    throw InputError(path.string(),
                     fmt::format("cannot write the file ({})", colon == std::string::npos ? what : what.substr(colon + 2)),
                     "a writable path");
  }
}

// The ship names, the GZ heels (rad and degrees) and the criteria's names, units and limit
// types of t into their variables (a stand-alone stability file and a run's file alike).
struct AxisVars {
  int ship, heel, heel_deg, criterion, unit, kind;
};
void put_axes(NetcdfFile& f, const AxisVars& v, const StabilityTable& t) {
  f.put(v.ship, t.ships);
  f.put(v.heel, t.heels);
  std::vector<double> deg;
  for (double h : t.heels) deg.push_back(h * (180.0 / M_PI));
  f.put(v.heel_deg, deg);
  f.put(v.criterion, t.criteria);
  f.put(v.unit, t.criterion_units);
  std::vector<std::string> kind;
  for (bool m : t.criterion_maximum) kind.emplace_back(m ? "maximum" : "minimum");
  f.put(v.kind, kind);
}

}  // namespace

double StabilityTable::margin(const StabilityBlock& b, std::size_t ship, std::size_t criterion) const {
  const std::size_t i = ship * criteria.size() + criterion;
  if (b.criterion_pass[i] < 0) return std::numeric_limits<double>::quiet_NaN();
  const double d = b.criterion_value[i] - b.criterion_required[i];
  return criterion_maximum[criterion] ? -d : d;
}

void write_stability_netcdf(const std::filesystem::path& path, const StabilityTable& t) {
  check_sizes(t, t.ships_block);
  for (const auto& b : t.transfer) check_sizes(t, b);
  if (t.transfer.size() != t.time.size()) throw std::logic_error("stability table: transfer blocks and times differ");
  write_or_fail(path, [&](const std::filesystem::path& tmp) {
    NetcdfFile f(tmp);
    const int ds = f.define_dimension("ship", t.ships.size());
    const int dh = f.define_dimension("heel", t.heels.size());
    const int dc = f.define_dimension("criterion", t.criteria.size());
    const int v_ship = f.define_string("ship", {ds});
    f.put_attribute(v_ship, "long_name", "ship names");
    const int v_heel = f.define_double("heel", {dh});
    f.put_attribute(v_heel, "units", "rad");
    f.put_attribute(v_heel, "long_name", "heel of the GZ curve, positive starboard down");
    const int v_heel_deg = f.define_double("heel_deg", {dh});
    f.put_attribute(v_heel_deg, "units", "degree");
    f.put_attribute(v_heel_deg, "long_name", "heel of the GZ curve in degrees");
    const int v_crit = f.define_string("criterion", {dc});
    f.put_attribute(v_crit, "long_name", "criterion names (IMO 2008 IS Code Part A)");
    const int v_unit = f.define_string("criterion_unit", {dc});
    f.put_attribute(v_unit, "long_name", "units of criterion_value, criterion_required and criterion_margin");
    const int v_kind = f.define_string("criterion_limit_type", {dc});
    f.put_attribute(v_kind, "long_name", "minimum: passes when value >= required; maximum: when value <= required");
    const Vars ship_vars = define_block(f, "", {}, ds, dh, dc);
    int v_time = -1;
    Vars transfer_vars{};
    if (!t.time.empty()) {
      const int dt = f.define_dimension("time", t.time.size());
      v_time = f.define_double("time", {dt});
      f.put_attribute(v_time, "units", "h");
      f.put_attribute(v_time, "long_name", "time since the start of the cargo transfer");
      transfer_vars = define_block(f, "transfer_", {dt}, ds, dh, dc);
    }
    const int G = NetcdfFile::kGlobal;
    f.put_attribute(G, "title", std::string(kTitle));
    f.put_attribute(G, "abreast_version", std::string(ABREAST_VERSION));
    f.put_attribute(G, "case_file", t.case_file);
    f.put_attribute(G, "rho", t.rho);
    f.put_attribute(G, "g", t.g);
    f.put_attribute(G, "first_failure_time", t.first_failure_time);
    f.put_attribute(G, "first_failure", t.first_failure);
    f.put_attribute(G, "conventions",
                    std::string("ship axes x forward, y to port, z up; heel positive starboard down, trim bow down; "
                                "docs/stability.md"));

    put_axes(f, {v_ship, v_heel, v_heel_deg, v_crit, v_unit, v_kind}, t);
    put_block(f, ship_vars, t, {&t.ships_block});
    if (v_time >= 0) {
      f.put(v_time, t.time);
      std::vector<const StabilityBlock*> blocks;
      for (const auto& b : t.transfer) blocks.push_back(&b);
      put_block(f, transfer_vars, t, blocks);
    }
    f.close();
  });
}

void write_run_stability(NetcdfFile& f, const RunStability& s) {
  if (s.empty()) return;
  const StabilityTable& t = s.table;
  for (const auto& b : t.transfer) check_sizes(t, b);
  if (t.transfer.size() != t.time.size()) throw std::logic_error("stability table: transfer blocks and times differ");
  const std::size_t nb = s.bodies.size();
  if (s.body_ships.size() != nb || s.run_start_h.size() != nb || s.run_end_h.size() != nb || s.follow_transfer.size() != nb)
    throw std::logic_error("run stability: per-body columns of different lengths");
  const int dt = f.define_dimension("stability_time", t.time.size());
  const int ds = f.define_dimension("stability_ship", t.ships.size());
  const int dh = f.define_dimension("stability_heel", t.heels.size());
  const int dc = f.define_dimension("stability_criterion", t.criteria.size());
  const int dbody = f.define_dimension("stability_body", nb);
  const auto described = [&](int v, const std::string& units, const std::string& what) {
    if (!units.empty()) f.put_attribute(v, "units", units);
    f.put_attribute(v, "long_name", what);
    return v;
  };
  const int v_time = described(f.define_double("stability_time", {dt}), "h", "time since the start of the cargo transfer");
  const int v_ship = described(f.define_string("stability_ship", {ds}), "", "ships of the stability case");
  const int v_heel = described(f.define_double("stability_heel", {dh}), "rad", "heel of the GZ curve, positive starboard down");
  const int v_heel_deg = described(f.define_double("stability_heel_deg", {dh}), "degree", "heel of the GZ curve in degrees");
  const int v_crit = described(f.define_string("stability_criterion", {dc}), "", "criterion names (IMO 2008 IS Code Part A)");
  const int v_unit = described(f.define_string("stability_criterion_unit", {dc}), "",
                               "units of stability_criterion_value, _required and _margin");
  const int v_kind = described(f.define_string("stability_criterion_limit_type", {dc}), "",
                               "minimum: passes when value >= required; maximum: when value <= required");
  const Vars vars = define_block(f, "stability_", {dt}, ds, dh, dc);
  const int v_body = described(f.define_string("stability_body", {dbody}), "", "bodies of the run with a loading: key");
  const int v_body_ship = described(f.define_string("stability_body_ship", {dbody}), "", "the body's ship in the stability case");
  const int v_start = described(f.define_double("stability_run_start_h", {dbody}), "h",
                                "transfer time at the run's start (the body's loading time_h)");
  const int v_end = described(f.define_double("stability_run_end_h", {dbody}), "h",
                              "transfer time at the run's end: time_h + duration / 3600 (not clipped at the schedule's end)");
  const int v_follow = described(f.define_int("stability_follow_transfer", {dbody}), "1",
                                 "1: the body's mass properties follow the transfer in the run; 0: they stay at time_h");
  const int G = NetcdfFile::kGlobal;
  f.put_attribute(G, "stability_case_file", t.case_file);
  f.put_attribute(G, "stability_first_failure_time", t.first_failure_time);
  f.put_attribute(G, "stability_first_failure", t.first_failure);
  f.put(v_time, t.time);
  put_axes(f, {v_ship, v_heel, v_heel_deg, v_crit, v_unit, v_kind}, t);
  std::vector<const StabilityBlock*> blocks;
  for (const auto& b : t.transfer) blocks.push_back(&b);
  put_block(f, vars, t, blocks);
  f.put(v_body, s.bodies);
  f.put(v_body_ship, s.body_ships);
  f.put(v_start, s.run_start_h);
  f.put(v_end, s.run_end_h);
  f.put(v_follow, s.follow_transfer);
}

std::string stability_csv(const StabilityTable& t) {
  std::string out = "time_h,ship,displacement_kg,draft_m,heel_deg,trim_deg,KG_m,GM_m,GM_fluid_m";
  for (std::size_t c = 0; c < t.criteria.size(); ++c)
    out += fmt::format(",{}", field(fmt::format("{} margin ({})", t.criteria[c], t.criterion_units[c])));
  out += ",all_pass\n";
  const double r2d = 180.0 / M_PI;
  const auto rows = [&](const StabilityBlock& b, const std::string& time) {
    for (std::size_t s = 0; s < t.ships.size(); ++s) {
      out += fmt::format("{},{},{},{},{},{},{},{},{}", time, field(t.ships[s]), number(b.displacement[s]), number(b.draft[s]),
                         number(b.heel[s] * r2d), number(b.trim[s] * r2d), number(b.kg[s]), number(b.gm[s]),
                         number(b.gm_fluid[s]));
      bool all = true;
      for (std::size_t c = 0; c < t.criteria.size(); ++c) {
        out += fmt::format(",{}", number(t.margin(b, s, c)));
        all = all && b.criterion_pass[s * t.criteria.size() + c] != 0;
      }
      out += all ? ",1\n" : ",0\n";
    }
  };
  if (t.time.empty()) {
    rows(t.ships_block, "");
  } else {
    for (std::size_t k = 0; k < t.time.size(); ++k) rows(t.transfer[k], number(t.time[k]));
  }
  return out;
}

void write_stability_csv(const std::filesystem::path& path, const StabilityTable& t) {
  check_sizes(t, t.ships_block);
  const std::string text = stability_csv(t);
  write_or_fail(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error(tmp.string() + ": cannot open: no permission or not a directory");
    out << text;
    out.close();
    if (!out) throw std::runtime_error(tmp.string() + ": write failed: no space?");
  });
}

bool is_stability_file(const std::filesystem::path& path) {
  try {
    const NetcdfReader r(path);
    return r.has_attribute("title") && r.text_attribute("title") == kTitle;
  } catch (const std::runtime_error&) {
    return false;
  }
}

}  // namespace abreast::io
