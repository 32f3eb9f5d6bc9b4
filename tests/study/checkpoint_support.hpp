// Shared by the checkpoint tests (test_checkpoint.cpp, test_checkpoint_floating.cpp): the
// bit-for-bit comparison of two simulation records, series by series (io::record_series():
// every per-time series the output file writes), and a run interrupted by an exception from
// the progress callback — what a killed job looks like to the study: the steps after its
// last checkpoint are lost and recomputed when it is resumed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "io/simulation_output.hpp"
#include "study/simulation_study.hpp"

namespace abreast::test {

/// Entries of a and b whose bit patterns differ (NaN = NaN when the bits are the same;
/// +0 ≠ −0), plus the size difference.
inline long bit_differences(const std::vector<double>& a, const std::vector<double>& b) {
  long n = static_cast<long>(a.size() > b.size() ? a.size() - b.size() : b.size() - a.size());
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) n += std::memcmp(&a[i], &b[i], sizeof(double)) != 0;
  return n;
}

/// Every series of the two records equal bit for bit; `min_records` guards against
/// comparing two empty records. Reports each differing series by name.
inline void expect_records_identical(const io::SimulationRecord& a, const io::SimulationRecord& b,
                                     std::size_t min_records) {
  ASSERT_GE(a.time.size(), min_records);
  std::size_t non_empty = 0;
  for (const io::RecordSeries& s : io::record_series()) {
    const std::vector<double>& x = a.*s.values;
    const std::vector<double>& y = b.*s.values;
    EXPECT_EQ(bit_differences(x, y), 0) << s.name << ": " << x.size() << " vs " << y.size() << " values";
    non_empty += !x.empty();
  }
  // Something was compared beyond the time axis.
  EXPECT_GE(non_empty, 10u);
}

struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted by the test") {}
};

/// Runs `sc` with the options given and aborts it (as a kill would) at the first progress
/// report at or after step `kill_step`; the progress total is every step (one report per
/// step). Returns true when it was interrupted.
inline bool run_until_killed(const io::Scenario& sc, study::SimulationOptions o, long kill_step) {
  const long n_steps = std::lround(sc.duration / sc.options.time_step);
  o.progress_updates = static_cast<int>(n_steps);
  try {
    study::run_simulation(sc, o, [&](int done, int, const std::string&) {
      if (done >= kill_step) throw Interrupted();
    });
  } catch (const Interrupted&) {
    return true;
  }
  return false;
}

/// Files in `dir` (names), to check that no temporary file was left behind.
inline std::vector<std::string> files_in(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace abreast::test
