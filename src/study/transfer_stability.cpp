// See transfer_stability.hpp.
#include "study/transfer_stability.hpp"

#include <map>
#include <mutex>

#include <fmt/format.h>

#include "io/checkpoint.hpp"
#include "io/stability_case.hpp"
#include "study/stability_study.hpp"

namespace abreast::study {
namespace {

const io::BodyLoading* first_with_transfer(const io::Scenario& sc) {
  for (const auto& b : sc.body_loading)
    if (b.transfer) return &b;
  return nullptr;
}

}  // namespace

bool has_transfer_stability(const io::Scenario& sc) { return first_with_transfer(sc) != nullptr; }

io::RunStability transfer_stability_table(const io::Scenario& sc, std::vector<std::string>& warnings) {
  io::RunStability out;
  const io::BodyLoading* first = first_with_transfer(sc);
  if (!first) return out;
  // The table depends on the case file alone: computed once per process for each file content
  // (a sweep's or a seeds study's runs share it; the key is the path and io::file_digest).
  static std::mutex mutex;
  static std::map<std::string, io::StabilityTable> tables;
  const std::string key = first->file + "\n" + io::file_digest(first->file);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = tables.find(key); it != tables.end()) out.table = it->second;
  }
  if (out.table.time.empty()) {
    const io::StabilityCase c = io::read_stability_case(first->file);
    out.table = stability_table(run_stability(c), c);
    const std::lock_guard<std::mutex> lock(mutex);
    tables.emplace(key, out.table);
  }
  for (const auto& b : sc.body_loading) {
    if (b.file != first->file) {
      warnings.push_back(fmt::format("body '{}': its loading case {} is not {}, whose transfer the run's stability table "
                                     "follows: left out of it",
                                     b.body, b.file, first->file));
      continue;
    }
    out.bodies.push_back(b.body);
    out.body_ships.push_back(b.ship);
    out.run_start_h.push_back(b.time_h);
    out.run_end_h.push_back(b.time_h);
    out.follow_transfer.push_back(b.follow_transfer ? 1 : 0);
  }
  return out;
}

void set_run_coverage(io::RunStability& s, double duration_s) {
  for (std::size_t i = 0; i < s.run_start_h.size(); ++i) s.run_end_h[i] = s.run_start_h[i] + duration_s / 3600.0;
}

io::RunStability transfer_stability(const io::Scenario& sc, double duration_s, std::vector<std::string>& warnings) {
  io::RunStability out = transfer_stability_table(sc, warnings);
  set_run_coverage(out, duration_s);
  return out;
}

}  // namespace abreast::study
