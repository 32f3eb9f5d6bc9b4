// See database.hpp.
#include "hydro/database.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace abreast::hydro {

DriftTable drift_table(const Database& d, std::size_t heading, std::size_t dof) {
  if (d.drift_force.size() != d.omegas.size() || d.drift_force.empty()) {
    throw std::invalid_argument("drift_table: the results have no drift_force (expected a run with 'drift:' in the case)");
  }
  if (heading >= d.headings.size() || dof >= d.dof_names.size()) {
    throw std::invalid_argument("drift_table: heading " + std::to_string(heading) + " / dof " + std::to_string(dof) +
                                " out of range (expected < " + std::to_string(d.headings.size()) + " / " +
                                std::to_string(d.dof_names.size()) + ")");
  }
  std::vector<std::pair<double, double>> rows;
  for (std::size_t w = 0; w < d.omegas.size(); ++w) {
    const double value = d.drift_force[w](static_cast<Eigen::Index>(heading), static_cast<Eigen::Index>(dof));
    if (d.omegas[w] > 0 && std::isfinite(d.omegas[w]) && std::isfinite(value)) rows.emplace_back(d.omegas[w], value);
  }
  std::sort(rows.begin(), rows.end());
  DriftTable t;
  for (const auto& [w, v] : rows) {
    if (!t.omega.empty() && w == t.omega.back()) continue;  // a repeated frequency: keep the first
    t.omega.push_back(w);
    t.drift.push_back(v);
  }
  if (t.omega.size() < 2) {
    throw std::invalid_argument("drift_table: " + std::to_string(t.omega.size()) +
                                " finite drift value(s) for " + d.dof_names[dof] + " (expected at least 2 frequencies)");
  }
  return t;
}

}  // namespace abreast::hydro
