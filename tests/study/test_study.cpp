// study::run_frequency_study and study::run_simulation called as a library: what the
// summary reports must be what the solver and the stepper did (symmetry planes of mirrored
// and off-centre bodies, lids chosen by `auto` for a surface-piercing and a submerged body,
// unknowns), the options stop or reject as documented, the progress callback keeps its
// contract, and the summary's maxima bound those of the recorded histories.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli/run_command.hpp"
#include "io/dataset.hpp"
#include "io/frequency_case.hpp"
#include "io/scenario_yaml.hpp"
#include "study/frequency_study.hpp"
#include "study/simulation_study.hpp"

using abreast::test::ScratchDir;
using ::testing::HasSubstr;
using ::testing::StartsWith;
namespace io = abreast::io;
namespace study = abreast::study;

namespace {

// Two identical barges 2.47 x 0.6 x 0.1 m at y = -0.36 and +0.36 (examples/two_barges.yaml)
// with 0.095 m panels: 26 x 7 on the bottom, 2 rows on the sides; 26 along x is even, so
// the pair maps onto itself under x -> -x and y -> -y. (At 0.1 m, 25 panels along x: a
// panel column straddles x = 0 and only y = 0 is used; at 0.05 both planes are.)
const char* kMirroredBarges = R"(environment: {rho: 1000.0, g: 9.81, depth: inf}
bodies:
  - name: barge1
    mesh: {box: {length: 2.47, beam: 0.6, draft: 0.1, panel_size: 0.095}}
    position: [0.0, -0.36, 0.0]
    center_of_gravity: [0.0, 0.0, 0.0]
    mass: displaced
    radii_of_gyration: [0.2, 0.7, 0.7]
  - name: barge2
    mesh: {box: {length: 2.47, beam: 0.6, draft: 0.1, panel_size: 0.095}}
    position: [0.0, 0.36, 0.0]
    center_of_gravity: [0.0, 0.0, 0.0]
    mass: displaced
    radii_of_gyration: [0.2, 0.7, 0.7]
frequencies: [6.6]
headings_deg: [30]
irregular_frequency_lid: off
)";

// One box off the origin in x and y: no plane maps it onto itself.
const char* kOffCentreBox = R"(environment: {rho: 1000.0, g: 9.81, depth: inf}
bodies:
  - name: box
    mesh: {box: {length: 2.0, beam: 0.8, draft: 0.2, panel_size: 0.1}}
    position: [0.3, 0.1, 0.0]
    center_of_gravity: [0.0, 0.0, 0.0]
    mass: displaced
    radii_of_gyration: [0.25, 0.6, 0.6]
frequencies: [3.0, 4.0, 5.0]
headings_deg: [0]
free_surface_grid: {x: [-2, 2, 5], y: [-2, 2, 5], omega: 4.0}
)";

// A surface-piercing box and a sphere submerged 0.6 m (centre) with `auto` lids.
const char* kPiercingAndSubmerged = R"(environment: {rho: 1000.0, g: 9.81, depth: inf}
bodies:
  - name: barge
    mesh: {box: {length: 2.0, beam: 0.6, draft: 0.2, panel_size: 0.1}}
    position: [0.0, 0.0, 0.0]
    center_of_gravity: [0.0, 0.0, 0.0]
    mass: displaced
    radii_of_gyration: [0.2, 0.6, 0.6]
  - name: sphere
    mesh: {sphere: {radius: 0.25, center: [0, 0, -0.6], panel_size: 0.1}}
    position: [2.0, 0.0, 0.0]
    center_of_gravity: [0.0, 0.0, -0.6]
    mass: displaced
    radii_of_gyration: [0.15, 0.15, 0.15]
frequencies: [4.0]
headings_deg: [0]
irregular_frequency_lid: auto
)";

io::FrequencyCase parse(const std::string& text) { return io::parse_frequency_case(text, "case.yaml"); }

template <class M>
double max_abs(const Eigen::MatrixBase<M>& m) {
  return m.cwiseAbs().maxCoeff();
}

}  // namespace

// The mirrored pair: the solver uses both planes (4 blocks of a quarter of the unknowns);
// the full solve (use_symmetry = false) reports none and gives the same A, B, F to the
// round-off of two different LU factorisations (measured 3e-15 to 6e-15 of the largest
// entry; the criterion 1e-10 of tests/bem BemSymmetry). Not on every mesh: with square 0.1 m panels
// on a 0.1 m draft (2.4 m barges) bottom-to-side centroid distances fall exactly on the
// 7-radius tier boundary of bem/influence.hpp (d^2/r^2 = 2m^2 + 2n^2 + 2n + 1 = 49), mirror
// pairs (432 of them) take different quadratures and the two solves differ by 6e-7 (A) to
// 3e-6 (F).
TEST(FrequencySummary, MirroredIdenticalBargesUseBothPlanes) {
  const io::FrequencyCase c = parse(kMirroredBarges);
  const study::FrequencyStudyResult sym = study::run_frequency_study(c);
  const study::FrequencySummary& f = sym.summary.frequency;
  EXPECT_TRUE(f.symmetry_x0);
  EXPECT_TRUE(f.symmetry_y0);
  EXPECT_EQ(f.symmetry, "x = 0 and y = 0");
  EXPECT_EQ(sym.dataset.symmetry_used, "x = 0 and y = 0");
  EXPECT_EQ(f.n_symmetry_blocks, 4);
  EXPECT_EQ(f.n_panels, 2 * (26 * 7 + 2 * 26 * 2 + 2 * 7 * 2));  // bottom, sides, ends of each box
  EXPECT_EQ(f.n_lid_panels, 0);
  EXPECT_EQ(f.n_unknowns, f.n_panels);
  EXPECT_EQ(4 * f.block_unknowns, f.n_unknowns);
  EXPECT_EQ(f.n_radiating_dofs, 12);
  EXPECT_EQ(sym.summary.termination, study::Termination::completed);

  study::FrequencyStudyOptions full;
  full.use_symmetry = false;
  const study::FrequencyStudyResult none = study::run_frequency_study(c, full);
  EXPECT_FALSE(none.summary.frequency.symmetry_x0);
  EXPECT_FALSE(none.summary.frequency.symmetry_y0);
  EXPECT_EQ(none.summary.frequency.symmetry, "none");
  EXPECT_EQ(none.summary.frequency.n_symmetry_blocks, 1);
  EXPECT_EQ(none.summary.frequency.block_unknowns, f.n_unknowns);
  constexpr double kRoundOff = 1e-10;  // relative to the largest entry, see above
  const auto& a = sym.dataset;
  const auto& b = none.dataset;
  EXPECT_LE(max_abs(a.added_mass[0] - b.added_mass[0]), kRoundOff * max_abs(a.added_mass[0]));
  EXPECT_LE(max_abs(a.radiation_damping[0] - b.radiation_damping[0]), kRoundOff * max_abs(a.radiation_damping[0]));
  EXPECT_LE(max_abs(a.diffraction[0] - b.diffraction[0]), kRoundOff * max_abs(a.diffraction[0]));
}

TEST(FrequencySummary, OffCentreBodyUsesNoSymmetry) {
  const study::FrequencyStudyResult r = study::run_frequency_study(parse(kOffCentreBox));
  const study::FrequencySummary& f = r.summary.frequency;
  EXPECT_FALSE(f.symmetry_x0);
  EXPECT_FALSE(f.symmetry_y0);
  EXPECT_EQ(f.symmetry, "none");
  EXPECT_EQ(r.dataset.symmetry_used, "none");
  EXPECT_EQ(f.n_symmetry_blocks, 1);
  EXPECT_EQ(f.block_unknowns, f.n_unknowns);
  EXPECT_EQ(f.n_frequencies, 3);
  EXPECT_TRUE(f.free_surface_grid);
  EXPECT_EQ(r.summary.study, "frequency");
  EXPECT_EQ(r.summary.input_file, "case.yaml");
  // The timings add up: the per-frequency mean lies between 0 and the max, the BEM phases
  // fit inside the frequencies' time, and everything inside the total.
  EXPECT_GT(f.frequency_time_mean, 0.0);
  EXPECT_LE(f.frequency_time_mean, f.frequency_time_max);
  EXPECT_LE(f.assembly_time + f.factorisation_time + f.solution_time, 3 * f.frequency_time_mean);
  EXPECT_LE(r.summary.setup_time + 3 * f.frequency_time_mean + f.grid_time, r.summary.total_time);
  EXPECT_GT(r.summary.peak_memory_mb, 0.0);
}

// `auto`: the surface-piercing barge gets a waterplane lid, the submerged sphere none, and
// the summary says why; the lid's panels are the problem's lid panels and, in the source
// formulation, unknowns.
TEST(FrequencySummary, AutoLidOnThePiercingBodyNotOnTheSubmergedOne) {
  // `auto` lids a body only if its lid would act within the band (docs/theory_bem.md §9): the
  // barge's first irregular frequency is >= 8.197 rad/s (its box), its lid acts from 0.9 x that
  // = 7.378 rad/s, so at 4 rad/s it gets none (and the summary says why), at 7.5 rad/s one.
  const study::FrequencyStudyResult low = study::run_frequency_study(parse(kPiercingAndSubmerged));
  ASSERT_EQ(low.summary.frequency.lids.size(), 2u);
  EXPECT_FALSE(low.summary.frequency.lids[0].lid);
  EXPECT_THAT(low.summary.frequency.lids[0].reason,
              HasSubstr("auto: not needed: first irregular frequency >= 8.197 rad/s (enclosing box 2 x 0.6 x 0.2 m), "
                        "a lid acts from 7.378 rad/s (0.9 x), above the highest frequency 4 rad/s"));
  std::string high = kPiercingAndSubmerged;
  high.replace(high.find("frequencies: [4.0]"), 18, "frequencies: [7.5]");
  const study::FrequencyStudyResult r = study::run_frequency_study(parse(high));
  const study::FrequencySummary& f = r.summary.frequency;
  EXPECT_EQ(f.irregular_frequency_lid, "auto");
  ASSERT_EQ(f.lids.size(), 2u);
  EXPECT_EQ(f.lids[0].body, "barge");
  EXPECT_TRUE(f.lids[0].lid);
  EXPECT_GT(f.lids[0].n_panels, 0);
  EXPECT_THAT(f.lids[0].reason, HasSubstr("surface-piercing: lid meshed on the waterplane; first irregular frequency >= 8.197"));
  EXPECT_EQ(f.lids[1].body, "sphere");
  EXPECT_FALSE(f.lids[1].lid);
  EXPECT_EQ(f.lids[1].n_panels, 0);
  EXPECT_THAT(f.lids[1].reason, HasSubstr("submerged"));
  EXPECT_EQ(f.n_lid_panels, f.lids[0].n_panels);
  EXPECT_EQ(f.n_unknowns, f.n_panels + f.n_lid_panels);
  EXPECT_THAT(r.dataset.lids, HasSubstr("barge: on (surface-piercing"));
  EXPECT_THAT(r.dataset.lids, HasSubstr("sphere: off (no waterline (submerged)"));

  std::string off = high;
  off.replace(off.find("irregular_frequency_lid: auto"), 29, "irregular_frequency_lid: off");
  const study::FrequencyStudyResult o = study::run_frequency_study(parse(off));
  EXPECT_EQ(o.summary.frequency.n_lid_panels, 0);
  for (const auto& l : o.summary.frequency.lids) {
    EXPECT_FALSE(l.lid) << l.body;
    EXPECT_THAT(l.reason, StartsWith("irregular_frequency_lid: off")) << l.body;
  }
}

// A wall-time budget below one frequency: the study stops after the first one, the dataset
// holds it alone (and no grid), and the summary says how it ended.
TEST(FrequencyStudy, WallTimeLimitStopsAfterTheFrequencyThatPassesIt) {
  study::FrequencyStudyOptions o;
  o.max_wall_time_s = 1e-9;
  const study::FrequencyStudyResult r = study::run_frequency_study(parse(kOffCentreBox), o);
  EXPECT_EQ(r.summary.termination, study::Termination::wall_time_limit);
  EXPECT_EQ(r.dataset.termination, "wall_time_limit");
  EXPECT_EQ(r.summary.frequency.n_frequencies, 1);
  EXPECT_EQ(r.summary.frequency.n_frequencies_requested, 3);
  EXPECT_FALSE(r.summary.frequency.free_surface_grid);
  ASSERT_EQ(r.dataset.omegas.size(), 1u);
  EXPECT_EQ(r.dataset.omegas[0], 3.0);
  EXPECT_EQ(r.dataset.added_mass.size(), 1u);
  EXPECT_TRUE(r.dataset.grid_x.empty());
  EXPECT_THAT(r.summary.message, HasSubstr("stopped after 1 of 3 frequencies"));
}

TEST(StudyOptions, IsValidSaysWhy) {
  std::string why;
  EXPECT_TRUE(study::FrequencyStudyOptions{}.is_valid(&why));
  study::FrequencyStudyOptions f;
  f.max_wall_time_s = 0;
  EXPECT_FALSE(f.is_valid(&why));
  EXPECT_EQ(why, "max_wall_time_s = 0 (expected > 0 s, or inf for no limit)");
  f.max_wall_time_s = NAN;
  EXPECT_FALSE(f.is_valid());
  EXPECT_THROW(
      {
        try {
          study::run_frequency_study(parse(kOffCentreBox), f);
        } catch (const std::invalid_argument& e) {
          EXPECT_THAT(e.what(), HasSubstr("study::run_frequency_study: max_wall_time_s = nan"));
          throw;
        }
      },
      std::invalid_argument);
  EXPECT_TRUE(study::SimulationOptions{}.is_valid());
  study::SimulationOptions s;
  s.progress_updates = 0;
  EXPECT_FALSE(s.is_valid(&why));
  EXPECT_EQ(why, "progress_updates = 0 (expected >= 1)");
}

// The callback's contract (study/progress.hpp): first done = 0 with what runs, then done
// strictly increasing to total, total fixed; frequencies plus one for the grid.
TEST(StudyProgress, FrequencyCallbackCountsFrequenciesAndTheGrid) {
  struct Call {
    int done, total;
    std::string detail;
  };
  std::vector<Call> calls;
  study::run_frequency_study(parse(kOffCentreBox), {},
                             [&](int done, int total, const std::string& d) { calls.push_back({done, total, d}); });
  ASSERT_EQ(calls.size(), 5u);
  EXPECT_EQ(calls[0].done, 0);
  EXPECT_EQ(calls[0].detail, "1 bodies, 272 panels, 3 frequencies, 1 headings, source formulation");
  for (std::size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].total, 4);
    EXPECT_EQ(calls[i].done, static_cast<int>(i));
  }
  EXPECT_EQ(calls[1].detail, "omega = 3 rad/s");
  EXPECT_EQ(calls[4].detail, "free-surface grid at omega = 4 rad/s");
}

namespace {
io::Scenario pendulum() { return io::read_scenario(std::string(ABREAST_SOURCE_DIR) + "/examples/pendulum.yaml"); }
}  // namespace

// The pendulum (5 s, h = 1 ms, records every 10 ms): the summary counts the steps and the
// records, and its maxima over every step bound the maxima over the recorded steps (a
// subset). Energy: the existing bound of tests/mbd (1 % of m g Δz over the run).
TEST(SimulationSummary, PendulumStepsRecordsAndBounds) {
  std::vector<int> done;
  study::SimulationOptions o;
  o.progress_updates = 10;
  const study::SimulationResult r =
      study::run_simulation(pendulum(), o, [&](int d, int total, const std::string&) {
        EXPECT_EQ(total, 10);
        done.push_back(d);
      });
  const study::SimulationSummary& m = r.summary.simulation;
  EXPECT_EQ(r.summary.study, "simulation");
  EXPECT_EQ(r.summary.termination, study::Termination::completed);
  EXPECT_EQ(m.n_steps, 5000);
  EXPECT_EQ(m.n_steps_requested, 5000);
  EXPECT_EQ(m.n_records, 501);
  EXPECT_EQ(r.record.time.size(), 501u);
  EXPECT_NEAR(m.duration, 5.0, 1e-9);  // 5000 sums of 1e-3: round-off only
  EXPECT_EQ(m.time_step, 1e-3);
  EXPECT_TRUE(std::isnan(m.nan_time));
  double cv_records = 0, drift_records = 0;
  const double e0 = r.record.kinetic_energy[0] + r.record.potential_energy[0];
  EXPECT_EQ(m.energy_initial, e0);
  for (std::size_t k = 0; k < r.record.time.size(); ++k) {
    cv_records = std::max(cv_records, r.record.constraint_violation[k]);
    drift_records = std::max(drift_records, std::abs(r.record.kinetic_energy[k] + r.record.potential_energy[k] - e0));
  }
  EXPECT_GE(m.constraint_violation_max, cv_records);
  EXPECT_GE(m.energy_drift_max, drift_records);
  EXPECT_EQ(m.energy_final, r.record.kinetic_energy.back() + r.record.potential_energy.back());
  const double budget = 2.0 * 9.81 * 0.25;  // m g Δz of the COG from release to bottom
  EXPECT_LT(m.energy_drift_max, 0.01 * budget);
  EXPECT_EQ(done, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
}

TEST(SimulationStudy, WallTimeLimitStopsAndRecordsTheLastStep) {
  study::SimulationOptions o;
  o.max_wall_time_s = 1e-9;
  const study::SimulationResult r = study::run_simulation(pendulum(), o);
  EXPECT_EQ(r.summary.termination, study::Termination::wall_time_limit);
  EXPECT_EQ(r.summary.simulation.n_steps, 1);
  ASSERT_EQ(r.record.time.size(), 2u);  // t = 0 and the step it stopped at
  EXPECT_DOUBLE_EQ(r.record.time[1], 1e-3);
  EXPECT_THAT(r.summary.message, HasSubstr("step 1 of 5000"));
}

// A callback that throws aborts the run: the exception reaches the caller.
TEST(SimulationStudy, ThrowingCallbackAbortsTheRun) {
  int calls = 0;
  EXPECT_THROW(study::run_simulation(pendulum(), {},
                                     [&](int done, int, const std::string&) {
                                       ++calls;
                                       if (done == 3) throw std::runtime_error("stop");
                                     }),
               std::runtime_error);
  EXPECT_EQ(calls, 4);
}

// The dataset's summary attributes round-trip through NetCDF; a file without them (as
// written before they existed) reads back with them empty and wall_time_s NaN.
TEST(SummaryAttributes, RoundTripAndAbsent) {
  ScratchDir dir("study_attributes");
  study::FrequencyStudyResult r = study::run_frequency_study(parse(kPiercingAndSubmerged));
  io::write_netcdf(r.dataset, dir.path / "with.nc");
  const io::Dataset w = io::read_netcdf(dir.path / "with.nc");
  EXPECT_EQ(w.summary, r.summary.to_json());
  EXPECT_EQ(w.termination, "completed");
  EXPECT_EQ(w.symmetry_used, r.summary.frequency.symmetry);
  EXPECT_EQ(w.lids, r.dataset.lids);
  EXPECT_EQ(w.wall_time_s, r.summary.total_time);
  r.dataset.summary.clear();
  io::write_netcdf(r.dataset, dir.path / "without.nc");
  const io::Dataset wo = io::read_netcdf(dir.path / "without.nc");
  EXPECT_TRUE(wo.summary.empty());
  EXPECT_TRUE(wo.termination.empty());
  EXPECT_TRUE(wo.symmetry_used.empty());
  EXPECT_TRUE(wo.lids.empty());
  EXPECT_TRUE(std::isnan(wo.wall_time_s));
  EXPECT_EQ(wo.added_mass[0], r.dataset.added_mass[0]);
}

// The fast linear solves (issue 16) say in the results' `summary` attribute what they did,
// one line per frequency, and give the dense solve's A, B and F within their tolerance
// (relative to the largest entry of each at that frequency; bem/fast_solve.hpp).
TEST(FrequencySummary, FastLinearSolversReportWhatTheyDid) {
  const study::FrequencyStudyResult dense = study::run_frequency_study(parse(kOffCentreBox));
  EXPECT_THAT(dense.dataset.summary, ::testing::Not(HasSubstr("linear_solver")));
  for (const char* method : {"mixed", "reuse"}) {
    const study::FrequencyStudyResult r = study::run_frequency_study(
        parse(std::string(kOffCentreBox) + "linear_solver: {method: " + method + ", tolerance: 1e-6}\n"));
    const study::FrequencySummary& f = r.summary.frequency;
    EXPECT_EQ(f.linear_solver, method);
    ASSERT_EQ(f.linear_solver_log.size(), 3u) << "one line per frequency of the sweep";
    EXPECT_THAT(f.linear_solver_log[0], HasSubstr("omega = 3 rad/s: 1 LU"));
    EXPECT_EQ(f.linear_fallbacks, 0);
    EXPECT_GT(f.linear_iterations, 0);
    EXPECT_LE(f.linear_residual_max, std::string(method) == "reuse" ? 3e-7 : 1e-7)
        << "mixed: tolerance / 10, reuse: 0.3 tolerance (bem/fast_solve.hpp)";
    EXPECT_THAT(r.dataset.summary, HasSubstr(std::string("\"linear_solver\": \"") + method + "\""));
    EXPECT_THAT(r.dataset.summary, HasSubstr("\"linear_solver_log\": [\"omega = 3 rad/s"));
    if (std::string(method) == "reuse") {
      EXPECT_GE(f.reused_factorisations, 1) << f.linear_solver_log[1];
    } else {
      EXPECT_EQ(f.factorisations, 3) << "mixed: one single-precision LU per frequency (the grid's solve is not counted)";
    }
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_LE(max_abs(r.dataset.added_mass[i] - dense.dataset.added_mass[i]), 1e-6 * max_abs(dense.dataset.added_mass[i]));
      EXPECT_LE(max_abs(r.dataset.radiation_damping[i] - dense.dataset.radiation_damping[i]),
                1e-6 * max_abs(dense.dataset.radiation_damping[i]));
      EXPECT_LE(max_abs(r.dataset.diffraction[i] - dense.dataset.diffraction[i]), 1e-6 * max_abs(dense.dataset.diffraction[i]));
    }
  }
}
