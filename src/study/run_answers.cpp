// See run_answers.hpp.
#include "study/run_answers.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include <fmt/format.h>

#include "post/fatigue.hpp"
#include "post/statistics.hpp"

namespace abreast::study {

std::vector<AnswerSeries> answer_series(const io::Scenario& sc, const io::SimulationRecord& r) {
  std::vector<AnswerSeries> out;
  const std::size_t nt = r.time.size();
  const char* xyz[3] = {"x", "y", "z"};
  // Joints: three components and the magnitude of force and moment.
  const std::size_t nj = r.joints.size();
  const std::vector<double>* loads[2] = {&r.joint_force, &r.joint_torque};
  const char* lq[2] = {"joint_force", "joint_torque"};
  const char* lu[2] = {"N", "N m"};
  for (std::size_t j = 0; j < nj; ++j)
    for (int q = 0; q < 2; ++q) {
      if (loads[q]->size() != nt * nj * 3) continue;
      std::vector<double> c[4];
      for (std::size_t t = 0; t < nt; ++t) {
        double m2 = 0.0;
        for (int k = 0; k < 3; ++k) {
          const double v = (*loads[q])[(t * nj + j) * 3 + static_cast<std::size_t>(k)];
          c[k].push_back(v);
          m2 += v * v;
        }
        c[3].push_back(std::sqrt(m2));
      }
      for (int k = 0; k < 4; ++k) out.push_back({lq[q], r.joints[j], k < 3 ? xyz[k] : "magnitude", lu[q], std::move(c[k])});
    }
  // Force elements: the built-in two-point kinds (the model's forces come first).
  const std::size_t ne = r.force_elements.size();
  if (r.element_force.size() == nt * ne)
    for (std::size_t e = 0; e < sc.model.forces.size() && e < ne; ++e) {
      const mbd::ForceType type = sc.model.forces[e].type;
      if (type != mbd::ForceType::spring && type != mbd::ForceType::hawser && type != mbd::ForceType::fender) continue;
      std::vector<double> v(nt);
      for (std::size_t t = 0; t < nt; ++t) v[t] = r.element_force[t * ne + e];
      out.push_back({"element_force", r.force_elements[e], "", "N", std::move(v)});
    }
  // Lines.
  const std::size_t nl = r.lines.size();
  const std::vector<double>* tensions[2] = {&r.fairlead_tension, &r.anchor_tension};
  const char* tq[2] = {"fairlead_tension", "anchor_tension"};
  for (int q = 0; q < 2; ++q)
    if (tensions[q]->size() == nt * nl)
      for (std::size_t l = 0; l < nl; ++l) {
        std::vector<double> v(nt);
        for (std::size_t t = 0; t < nt; ++t) v[t] = (*tensions[q])[t * nl + l];
        out.push_back({tq[q], r.lines[l], "", "N", std::move(v)});
      }
  // Motions of the bodies.
  const std::size_t nb = r.bodies.size();
  const char* dofs[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  if (r.floating && r.motion.size() == nt * nb * 6)
    for (std::size_t b = 0; b < nb; ++b)
      for (std::size_t k = 0; k < 6; ++k) {
        std::vector<double> v(nt);
        for (std::size_t t = 0; t < nt; ++t) v[t] = r.motion[(t * nb + b) * 6 + k];
        out.push_back({"motion", r.bodies[b], dofs[k], k < 3 ? "m" : "rad", std::move(v)});
      }
  return out;
}

io::RunAnswers run_answers(const std::vector<double>& time, const std::vector<AnswerSeries>& series,
                           const std::vector<io::FatigueSpec>& fatigue, double start_time) {
  io::RunAnswers a;
  std::size_t i0 = 0;
  // The record at t = 0 is the initial state, before any step: joints and lines have no
  // multipliers there yet (their loads read 0 or the settle's); the window starts after it.
  if (time.size() > 1) i0 = 1;
  while (i0 < time.size() && time[i0] < start_time) ++i0;
  a.start_time = i0 < time.size() ? time[i0] : start_time;
  a.end_time = time.empty() ? start_time : time.back();
  const std::span<const double> t = std::span<const double>(time).subspan(std::min(i0, time.size()));
  for (const AnswerSeries& s : series) {
    if (s.values.size() != time.size()) continue;
    const post::SeriesStatistics st = post::statistics(t, std::span<const double>(s.values).subspan(std::min(i0, s.values.size())));
    io::AnswerRow row{s.quantity, s.item, s.component, s.unit, {st.mean, st.std, st.min, st.max, st.mpm, st.mean_standard_error, st.std_standard_error},
                      st.up_crossings, st.up_crossing_rate};
    a.statistics.push_back(row);
  }
  for (const io::FatigueSpec& f : fatigue)
    for (const AnswerSeries& s : series) {
      if (s.quantity != f.quantity || s.item != f.item || !s.component.empty() || s.values.size() != time.size()) continue;
      std::vector<double> v;
      for (std::size_t k = i0; k < s.values.size(); ++k)
        if (!std::isnan(s.values[k])) v.push_back(s.values[k]);
      const double duration = t.empty() ? 0.0 : t.back() - t.front();
      const post::FatigueResult d = post::fatigue_damage(v, duration, f.mbl, f.curve);
      a.fatigue.push_back({f.quantity, f.item, f.curve.name, f.mbl, f.curve.M, d.K, d.mean_ratio, d.cycles, d.damage,
                           d.damage_per_hour});
      break;
    }
  return a;
}

std::vector<io::RatedRow> rated_loads(const std::vector<io::RatedSpec>& specs, const std::vector<io::AnswerRow>& statistics) {
  std::vector<io::RatedRow> out;
  for (const io::RatedSpec& spec : specs)
    for (const io::AnswerRow& a : statistics) {
      if (a.quantity != spec.quantity || a.item != spec.item || !a.component.empty()) continue;
      io::RatedRow r{spec.quantity, spec.item, spec.kind, spec.basis, spec.rated, spec.allowed};
      r.max = a.values[3];
      r.mpm = a.values[4];
      // NaN-safe: a missing MPM (too few crossings) leaves the maximum.
      r.design = std::isnan(r.mpm) ? r.max : std::max(r.max, r.mpm);
      r.utilisation = r.design / r.allowed;
      r.safety_factor = r.rated / r.design;
      r.pass = r.utilisation <= 1.0;
      out.push_back(r);
      break;
    }
  return out;
}

double answers_start_time(const io::Scenario& sc) {
  if (sc.floating && sc.floating->sea) return sc.floating->sea->ramp;
  return 0.0;
}

io::RunAnswers run_answers(const io::Scenario& sc, const io::SimulationRecord& r) {
  io::RunAnswers a = run_answers(r.time, answer_series(sc, r), sc.fatigue, answers_start_time(sc));
  a.rated = rated_loads(sc.rated, a.statistics);
  return a;
}

std::string answers_table(const io::RunAnswers& a) {
  std::string s = fmt::format("answers over t = {:.6g} … {:.6g} s\n", a.start_time, a.end_time);
  bool header = false;
  for (const auto& r : a.statistics) {
    if (r.quantity == "motion" || (r.quantity.rfind("joint_", 0) == 0 && r.component != "magnitude")) continue;
    if (!header) {
      s += fmt::format("  {:<40} {:>12} {:>9} {:>12} {:>9} {:>12} {:>12} {:>12}  unit\n", "quantity", "mean", "± se", "std",
                       "± se", "min", "max", "mpm");
      header = true;
    }
    const std::string label = r.quantity + " " + r.item + (r.component.empty() || r.component == "magnitude" ? "" : " " + r.component);
    s += fmt::format("  {:<40} {:>12.4g} {:>9.2g} {:>12.4g} {:>9.2g} {:>12.4g} {:>12.4g} {:>12.4g}  {}\n", label, r.values[0],
                     r.values[5], r.values[1], r.values[6], r.values[2], r.values[3], r.values[4], r.unit);
  }
  if (!a.fatigue.empty()) {
    s += fmt::format("  {:<40} {:>16} {:>8} {:>12} {:>12} {:>12}\n", "fatigue", "T-N curve", "M", "K", "damage", "damage/h");
    for (const auto& f : a.fatigue)
      s += fmt::format("  {:<40} {:>16} {:>8.3g} {:>12.4g} {:>12.4g} {:>12.4g}\n", f.quantity + " " + f.item, f.tn_curve, f.M,
                       f.K, f.damage, f.damage_per_hour);
  }
  if (!a.rated.empty()) {
    s += fmt::format("  {:<40} {:>12} {:>12} {:>12} {:>8} {:>8}\n", "rated load", "rated", "allowed", "design", "util.", "SF");
    for (const auto& r : a.rated)
      s += fmt::format("  {:<40} {:>12.4g} {:>12.4g} {:>12.4g} {:>8.3f} {:>8.3g}{}\n", r.quantity + " " + r.item, r.rated,
                       r.allowed, r.design, r.utilisation, r.safety_factor, r.pass ? "" : "  EXCEEDED");
  }
  return s;
}

}  // namespace abreast::study
