// See stability_study.hpp.
#include "study/stability_study.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/json_writer.hpp"

namespace abreast::study {
namespace {

ShipStability judge(const std::string& name, const stability::ClosedHull& hull, const stability::LoadingCondition& lc,
                    double rho, const std::vector<double>& heels) {
  ShipStability s;
  s.name = name;
  s.displacement = lc.mass();
  s.floating = stability::equilibrium(hull, lc, rho);
  s.gm = stability::metacentric_height(hull, lc, rho);
  s.kg = lc.center_of_gravity({}).z();
  s.heels = heels;
  s.gz = stability::gz_curve(hull, lc, rho, heels);
  s.criteria = stability::imo_general_criteria(heels, s.gz, s.gm.gm_corrected);
  return s;
}

std::string numbers(const std::vector<double>& v, double scale = 1.0) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + io::json_number(v[i] * scale);
  return s + "]";
}

std::string ship_json(const ShipStability& s) {
  std::string c = "[";
  for (std::size_t i = 0; i < s.criteria.size(); ++i) {
    const auto& k = s.criteria[i];
    c += fmt::format("{}{{\"name\": {}, \"value\": {}, \"required\": {}, \"unit\": {}, \"pass\": {}}}", i ? ", " : "",
                     io::json_string(k.name), io::json_number(k.value), io::json_number(k.limit), io::json_string(k.unit),
                     k.pass ? "true" : "false");
  }
  c += "]";
  const double r2d = 180.0 / M_PI;
  std::string form;
  if (!s.curves_of_form.empty()) {
    const auto column = [&](auto get) {
      std::vector<double> v;
      for (const auto& p : s.curves_of_form) v.push_back(get(p));
      return numbers(v);
    };
    form = fmt::format(", \"curves_of_form\": {{\"draft\": {}, \"displacement\": {}, \"KB\": {}, \"LCB\": {}, \"BM\": {}, "
                       "\"BML\": {}, \"KM\": {}, \"KML\": {}, \"waterplane_area\": {}, \"LCF\": {}, \"TPC\": {}, \"MCT\": {}}}",
                       column([](const auto& p) { return p.draft; }), column([](const auto& p) { return p.displacement; }),
                       column([](const auto& p) { return p.kb; }), column([](const auto& p) { return p.lcb; }),
                       column([](const auto& p) { return p.bm; }), column([](const auto& p) { return p.bml; }),
                       column([](const auto& p) { return p.km; }), column([](const auto& p) { return p.kml; }),
                       column([](const auto& p) { return p.waterplane_area; }), column([](const auto& p) { return p.lcf; }),
                       column([](const auto& p) { return p.tpc; }), column([](const auto& p) { return p.mct; }));
  }
  return fmt::format("{{\"name\": {}, \"displacement\": {}, \"draft\": {}, \"heel_deg\": {}, \"trim_deg\": {}, \"KG\": {}, "
                     "\"GM\": {}, \"GM_fluid\": {}, \"gz\": {{\"heel_deg\": {}, \"GZ\": {}}}, \"criteria\": {}{}}}",
                     io::json_string(s.name), io::json_number(s.displacement), io::json_number(s.floating.attitude.draft),
                     io::json_number(s.floating.attitude.heel * r2d), io::json_number(s.floating.attitude.trim * r2d),
                     io::json_number(s.kg), io::json_number(s.gm.gm_solid), io::json_number(s.gm.gm_corrected),
                     numbers(s.heels, r2d), numbers(s.gz), c, form);
}

}  // namespace

StabilityResult run_stability(const io::StabilityCase& c) {
  StabilityResult r;
  try {
    for (const auto& s : c.ships) {
      r.ships.push_back(judge(s.name, *s.hull, s.condition, c.rho, c.heels));
      if (!c.form_drafts.empty()) r.ships.back().curves_of_form = stability::curves_of_form(*s.hull, c.form_drafts, c.rho);
    }
    if (c.transfer) {
      const auto& t = *c.transfer;
      const auto& s = t.schedule;
      const long n = static_cast<long>(std::ceil(s.duration / s.time_step - 1e-9));
      for (long k = 0; k <= n; ++k) {
        const double time = std::min(s.duration, static_cast<double>(k) * s.time_step);
        const double moved = s.rate * time;
        std::vector<ShipStability> ships;
        for (std::size_t i = 0; i < c.ships.size(); ++i) {
          stability::LoadingCondition lc = c.ships[i].condition;
          if (static_cast<int>(i) == t.from) stability::move_cargo(c.ships[i].condition, s.donor_tanks, moved, false, s.max_fill, lc);
          if (static_cast<int>(i) == t.to) stability::move_cargo(c.ships[i].condition, s.receiver_tanks, moved, true, s.max_fill, lc);
          ships.push_back(judge(c.ships[i].name, *c.ships[i].hull, lc, c.rho, c.heels));
          if (std::isnan(r.first_failure_time))
            for (const auto& cr : ships.back().criteria)
              if (!cr.pass && std::isnan(r.first_failure_time)) {
                r.first_failure_time = time;
                r.first_failure = c.ships[i].name + ": " + cr.name;
              }
        }
        r.transfer_time.push_back(time);
        r.transfer_ships.push_back(std::move(ships));
      }
    }
  } catch (const std::invalid_argument& e) {
    throw InputError(c.file, e.what(), "a loading condition that floats");
  }
  return r;
}

std::string stability_json(const StabilityResult& r) {
  std::string s = "{\"ships\": [";
  for (std::size_t i = 0; i < r.ships.size(); ++i) s += (i ? ", " : "") + ship_json(r.ships[i]);
  s += "], \"transfer\": [";
  for (std::size_t k = 0; k < r.transfer_time.size(); ++k) {
    s += fmt::format("{}{{\"time_h\": {}, \"ships\": [", k ? ", " : "", io::json_number(r.transfer_time[k]));
    for (std::size_t i = 0; i < r.transfer_ships[k].size(); ++i) s += (i ? ", " : "") + ship_json(r.transfer_ships[k][i]);
    s += "]}";
  }
  s += fmt::format("], \"first_failure_time_h\": {}, \"first_failure\": {}}}", io::json_number(r.first_failure_time),
                   io::json_string(r.first_failure));
  return s;
}

}  // namespace abreast::study
