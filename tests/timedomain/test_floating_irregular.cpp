// The floating barge in an irregular sea (issue 11, "Done when" 3): a JONSWAP sea (Hs = 1 cm,
// Tp = 1.1 s, γ = 3.3: the peak ω_p = 5.7 rad/s on the heave, roll and pitch resonances),
// heading 45° so that every DOF moves, 200 components (random in their bins over the
// database's band 0.2-14 rad/s), seeds 1 and 2, 1230 s each (the first 30 s dropped: the
// 10 s ramp and the transients, which decay by e^{−0.5·20} or faster), h = 10 ms, the
// external springs and dampers of tests/timedomain/data, drift off (the linear response).
// Both radiation methods.
//
// Reference: `abreast stats` (the built binary, on the same database, spectrum and heading):
// m0 = ∫|H(ω)|² S(ω) dω over the band, trapezoidal on the database frequencies, with H the
// database's RAO (response) and F = F_FK + F_diff (excitation force). Criteria: the std of
// each response DOF (the pooled variance of both records) within 5 % of √m0, of each
// excitation force component (the `wave_excitation` element's body_forces) within 2 %.
// Where the difference comes from (measured, printed per DOF): the quadrature of the
// synthesis (random nodes in 200 bins) against the trapezoid, ≤ 0.8 % in std; the records'
// length (cross terms of components ω_i ≠ ω_j average out as 1/(|ω_i − ω_j| T): the std of
// the excitation force against Σ a_i²|F_TD(ω_i)|²/2 of the same components, ≤ 0.6 % per seed);
// the time domain's linear interpolation of the complex F between database frequencies
// 0.2 rad/s apart, which shrinks |F| between them (std −0.5 % against |F|² interpolated).
// The sea is small because the engine's kinematics are exact: at Hs = 4 cm (roll and pitch
// std 4 and 9 mrad) their products add 2 % to the yaw std (measured), at 1 cm < 0.1 %.
// Measured (pooled, h = 10 ms), both methods alike within 0.04 %: response std −0.42 (surge),
// −0.61 (sway), −0.56 (heave), −0.44 (roll), −0.71 (pitch), −0.53 % (yaw); excitation std
// −0.43 to −0.65 %; per seed the force against its components' variance within 0.61 %.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/run_command.hpp"
#include "timedomain/floating.hpp"
#include "timedomain/floating_support.hpp"

namespace {

using abreast::test::database_dir;

constexpr double kHs = 0.01, kTp = 1.1, kGamma = 3.3, kHeadingDeg = 45.0;  // m, s, -, deg
constexpr int kComponents = 200;
constexpr double kDt = 0.01;                        // s: 45 steps per period at 14 rad/s
constexpr double kDuration = 1230.0, kFrom = 30.0;  // s
constexpr double kResponseTol = 0.05, kForceTol = 0.02;  // the criteria
const char* const kDofs[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};

// m0 per quantity ("RAO:Heave", "excitation_force:Heave", ...) of body `body` at the heading,
// from `abreast stats --csv` (columns by their header names).
std::map<std::string, double> stats_m0(const std::string& database, const std::string& body) {
  abreast::test::ScratchDir dir("td_irregular_stats");
  const auto r = abreast::test::run_abreast(fmt::format("stats '{}' --spectrum jonswap --hs {} --tp {} --gamma {} --csv",
                                                        (database_dir() / database).string(), kHs, kTp, kGamma),
                                            dir.path);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  const auto split = [](const std::string& line) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    return f;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> head = split(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < head.size(); ++i) col[head[i]] = i;
  for (const char* c : {"body", "heading_deg", "quantity", "m0"})
    if (!col.count(c)) ADD_FAILURE() << "abreast stats --csv has no column " << c << ": " << line;
  std::map<std::string, double> m;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line);
    if (f.size() != head.size() || f[col["body"]] != body) continue;
    if (std::abs(std::stod(f[col["heading_deg"]]) - kHeadingDeg) > 1e-9) continue;
    m[f[col["quantity"]]] = std::stod(f[col["m0"]]);
  }
  return m;
}

struct Moments {
  Eigen::VectorXd s1 = Eigen::VectorXd::Zero(6), s2 = Eigen::VectorXd::Zero(6);
  double n = 0;
  void add(const Eigen::VectorXd& x) {
    s1 += x;
    s2 += x.cwiseProduct(x);
    n += 1;
  }
  double variance(int k) const { return s2[k] / n - (s1[k] / n) * (s1[k] / n); }
};

void irregular(const std::string& radiation) {
  const abreast::io::Dataset d = abreast::io::read_netcdf(database_dir() / "td_barge.nc");
  const std::map<std::string, double> m0 = stats_m0("td_barge.nc", "barge");
  ASSERT_EQ(m0.size(), 12u) << "abreast stats gives RAO and excitation_force rows for 6 DOFs at 45°";
  // Pooled over the seeds; per seed the force's variance against Σ a_i²|F_TD(ω_i)|²/2 too.
  double pooled_motion[6] = {}, pooled_force[6] = {};
  double worst_sampling = 0;
  for (const int seed : {1, 2}) {
    const std::string waves = fmt::format(
        "waves: {{type: irregular, spectrum: {{type: jonswap, hs: {}, tp: {}, gamma: {}}}, components: {}, seed: {}, "
        "heading_deg: {}, ramp: 10}}\n",
        kHs, kTp, kGamma, kComponents, seed, kHeadingDeg);
    std::string text = abreast::test::floating_scenario("td_barge.nc", {"barge"}, radiation, kDt, kDuration, waves);
    text.replace(text.find("radiation: "), 0, "drift: false, ");
    const auto sc = abreast::io::parse_scenario(text, "irregular.yaml");
    ASSERT_TRUE(sc.floating && sc.floating->sea);
    ASSERT_EQ(sc.floating->report.n_components, kComponents);
    Moments motion, force;
    Eigen::VectorXd F(6);
    int exc = -1;
    const abreast::test::Record r = abreast::test::run(sc, kFrom, 1, [&](const abreast::mbd::Simulator& sim) {
      if (exc < 0) exc = abreast::test::element_index(sim, "wave_excitation");
      ASSERT_GE(exc, 0);
      ASSERT_TRUE(sim.element_body_forces(exc, F));
      force.add(F);
    });
    for (const auto& x : r.x) motion.add(x);
    // The components' own variance of the force (the time domain's interpolated F).
    std::vector<double> omega;
    for (const auto& c : sc.floating->sea->components.components()) omega.push_back(c.omega);
    const Eigen::MatrixXcd H =
        abreast::timedomain::interpolate_excitation(d, {0, 1, 2, 3, 4, 5}, omega, kHeadingDeg * M_PI / 180);
    for (int k = 0; k < 6; ++k) {
      double v = 0;
      for (std::size_t i = 0; i < omega.size(); ++i)
        v += std::norm(sc.floating->sea->components.complex_amplitude(i) * H(static_cast<Eigen::Index>(i), k)) / 2;
      worst_sampling = std::max(worst_sampling, std::abs(std::sqrt(force.variance(k) / v) - 1));
      pooled_motion[k] += motion.variance(k) / 2;
      pooled_force[k] += force.variance(k) / 2;
    }
  }
  std::printf("%s: per seed, the force's std against its components' Σ a²|F|²/2 within %.2g %% (record length)\n",
              radiation.c_str(), 100 * worst_sampling);
  for (int k = 0; k < 6; ++k) {
    const double ref_x = std::sqrt(m0.at(std::string("RAO:") + kDofs[k]));
    const double ref_f = std::sqrt(m0.at(std::string("excitation_force:") + kDofs[k]));
    const double ex = std::sqrt(pooled_motion[k]) / ref_x - 1, ef = std::sqrt(pooled_force[k]) / ref_f - 1;
    std::printf("  %-5s response std %.4g vs √m0 %.4g (%+.2f %%); excitation std %.4g vs √m0 %.4g (%+.2f %%)\n", kDofs[k],
                std::sqrt(pooled_motion[k]), ref_x, 100 * ex, std::sqrt(pooled_force[k]), ref_f, 100 * ef);
    EXPECT_LE(std::abs(ex), kResponseTol) << radiation << " " << kDofs[k] << " response";
    EXPECT_LE(std::abs(ef), kForceTol) << radiation << " " << kDofs[k] << " excitation force";
  }
}

TEST(FloatingIrregularSea, StandardDeviationsEqualSpectralWithConvolution) { irregular("convolution"); }
TEST(FloatingIrregularSea, StandardDeviationsEqualSpectralWithStateSpace) { irregular("state_space"); }

}  // namespace
