// See run_answers_output.hpp.
#include "io/run_answers_output.hpp"

#include "io/json_writer.hpp"
#include "io/netcdf_file.hpp"

namespace abreast::io {

void write_run_answers(NetcdfFile& nc, const RunAnswers& a) {
  if (a.empty()) return;
  nc.put_attribute(NetcdfFile::kGlobal, "answers_start_time", a.start_time);
  nc.put_attribute(NetcdfFile::kGlobal, "answers_end_time", a.end_time);
  const int st = nc.define_dimension("statistic", kStatisticNames.size());
  const int v_st = nc.define_string("statistic", {st});
  nc.put(v_st, std::vector<std::string>(kStatisticNames.begin(), kStatisticNames.end()));
  auto strings = [&](const char* name, int dim, const std::vector<std::string>& v) {
    nc.put(nc.define_string(name, {dim}), v);
  };
  auto doubles = [&](const char* name, std::vector<int> dims, const char* units, const char* what,
                     const std::vector<double>& v) {
    const int id = nc.define_double(name, dims);
    nc.put_attribute(id, "units", std::string(units));
    nc.put_attribute(id, "long_name", std::string(what));
    nc.put(id, v);
  };
  if (!a.statistics.empty()) {
    const int d = nc.define_dimension("answer", a.statistics.size());
    std::vector<std::string> name, q, it, c, u;
    std::vector<double> values, rate;
    std::vector<int> ups;
    for (const auto& r : a.statistics) {
      name.push_back(r.name());
      q.push_back(r.quantity);
      it.push_back(r.item);
      c.push_back(r.component);
      u.push_back(r.unit);
      values.insert(values.end(), r.values.begin(), r.values.end());
      rate.push_back(r.up_crossing_rate);
      ups.push_back(static_cast<int>(r.up_crossings));
    }
    strings("answer", d, name);
    strings("answer_quantity", d, q);
    strings("answer_item", d, it);
    strings("answer_component", d, c);
    strings("answer_unit", d, u);
    doubles("answer_statistics", {d, st}, "answer_unit",
            "mean, std, min, max and most probable maximum (mean + std sqrt(2 ln N)) over the analysed window, "
            "and the standard errors of the mean and std estimated from the record",
            values);
    doubles("answer_up_crossing_rate", {d}, "Hz", "zero-up-crossing rate (crossings of the mean)", rate);
    const int v_up = nc.define_int("answer_up_crossings", {d});
    nc.put_attribute(v_up, "long_name", std::string("zero-up-crossings N in the analysed window"));
    nc.put(v_up, ups);
  }
  if (!a.fatigue.empty()) {
    const int d = nc.define_dimension("fatigue_item", a.fatigue.size());
    std::vector<std::string> name, q, it, c;
    std::vector<double> mbl, M, K, lm, cyc, dmg, dph;
    for (const auto& r : a.fatigue) {
      name.push_back(r.name());
      q.push_back(r.quantity);
      it.push_back(r.item);
      c.push_back(r.tn_curve);
      mbl.push_back(r.mbl);
      M.push_back(r.M);
      K.push_back(r.K);
      lm.push_back(r.mean_ratio);
      cyc.push_back(r.cycles);
      dmg.push_back(r.damage);
      dph.push_back(r.damage_per_hour);
    }
    strings("fatigue_item", d, name);
    strings("fatigue_quantity", d, q);
    strings("fatigue_name", d, it);
    strings("fatigue_tn_curve", d, c);
    doubles("fatigue_mbl", {d}, "N", "reference breaking strength of the T-N curve", mbl);
    doubles("fatigue_M", {d}, "1", "T-N slope M (N R^M = K)", M);
    doubles("fatigue_K", {d}, "1", "T-N intercept K at the mean load ratio", K);
    doubles("fatigue_mean_ratio", {d}, "1", "mean tension / MBL over the analysed window", lm);
    doubles("fatigue_cycles", {d}, "1", "rainflow cycles counted (half cycles count 1/2)", cyc);
    doubles("fatigue_damage", {d}, "1", "Miner's sum over the analysed window", dmg);
    doubles("fatigue_damage_per_hour", {d}, "h-1", "Miner's sum per hour of the analysed window", dph);
  }
  if (!a.rated.empty()) {
    const int d = nc.define_dimension("rated_item", a.rated.size());
    std::vector<std::string> name, q, it, k, b;
    std::vector<double> rated, allowed, mx, mpm, design, util, sf;
    std::vector<int> pass;
    for (const auto& r : a.rated) {
      name.push_back(r.name());
      q.push_back(r.quantity);
      it.push_back(r.item);
      k.push_back(r.kind);
      b.push_back(r.basis);
      rated.push_back(r.rated);
      allowed.push_back(r.allowed);
      mx.push_back(r.max);
      mpm.push_back(r.mpm);
      design.push_back(r.design);
      util.push_back(r.utilisation);
      sf.push_back(r.safety_factor);
      pass.push_back(r.pass ? 1 : 0);
    }
    strings("rated_item", d, name);
    strings("rated_quantity", d, q);
    strings("rated_name", d, it);
    strings("rated_kind", d, k);
    strings("rated_basis", d, b);
    doubles("rated_load", {d}, "N", "rated load: breaking load (lines, hawsers) or rated reaction (fenders)", rated);
    doubles("rated_allowed", {d}, "N", "load allowed: MBL / safety factor (lines), WLL (hawsers), rated reaction (fenders)",
            allowed);
    doubles("rated_max", {d}, "N", "largest load in the analysed window", mx);
    doubles("rated_mpm", {d}, "N", "most probable maximum over the analysed window", mpm);
    doubles("rated_design", {d}, "N", "design load: the larger of rated_max and rated_mpm", design);
    doubles("rated_utilisation", {d}, "1", "rated_design / rated_allowed", util);
    doubles("rated_safety_factor", {d}, "1", "rated_load / rated_design", sf);
    const int v_pass = nc.define_int("rated_pass", {d});
    nc.put_attribute(v_pass, "long_name", std::string("1: rated_utilisation <= 1, 0: exceeded"));
    nc.put(v_pass, pass);
  }
}

std::string run_answers_json(const RunAnswers& a) {
  std::string s = "{\"start_time\": " + json_number(a.start_time) + ", \"end_time\": " + json_number(a.end_time) +
                  ", \"statistics\": [";
  for (std::size_t i = 0; i < a.statistics.size(); ++i) {
    const AnswerRow& r = a.statistics[i];
    s += (i ? ", " : "") + std::string("{\"name\": ") + json_string(r.name()) + ", \"quantity\": " + json_string(r.quantity) +
         ", \"item\": " + json_string(r.item) + ", \"component\": " + json_string(r.component) +
         ", \"unit\": " + json_string(r.unit);
    for (std::size_t k = 0; k < kStatisticNames.size(); ++k)
      s += ", \"" + std::string(kStatisticNames[k]) + "\": " + json_number(r.values[k]);
    s += ", \"up_crossing_rate\": " + json_number(r.up_crossing_rate) + "}";
  }
  s += "], \"fatigue\": [";
  for (std::size_t i = 0; i < a.fatigue.size(); ++i) {
    const FatigueRow& r = a.fatigue[i];
    s += (i ? ", " : "") + std::string("{\"name\": ") + json_string(r.name()) + ", \"quantity\": " + json_string(r.quantity) +
         ", \"item\": " + json_string(r.item) + ", \"tn_curve\": " + json_string(r.tn_curve) +
         ", \"mbl\": " + json_number(r.mbl) + ", \"M\": " + json_number(r.M) + ", \"K\": " + json_number(r.K) +
         ", \"mean_ratio\": " + json_number(r.mean_ratio) + ", \"cycles\": " + json_number(r.cycles) +
         ", \"damage\": " + json_number(r.damage) + ", \"damage_per_hour\": " + json_number(r.damage_per_hour) + "}";
  }
  s += "], \"rated\": [";
  for (std::size_t i = 0; i < a.rated.size(); ++i) {
    const RatedRow& r = a.rated[i];
    s += (i ? ", " : "") + std::string("{\"name\": ") + json_string(r.name()) + ", \"quantity\": " + json_string(r.quantity) +
         ", \"item\": " + json_string(r.item) + ", \"kind\": " + json_string(r.kind) + ", \"basis\": " + json_string(r.basis) +
         ", \"rated\": " + json_number(r.rated) + ", \"allowed\": " + json_number(r.allowed) +
         ", \"max\": " + json_number(r.max) + ", \"mpm\": " + json_number(r.mpm) + ", \"design\": " + json_number(r.design) +
         ", \"utilisation\": " + json_number(r.utilisation) + ", \"safety_factor\": " + json_number(r.safety_factor) +
         ", \"pass\": " + (r.pass ? "true" : "false") + "}";
  }
  return s + "]}";
}

}  // namespace abreast::io
