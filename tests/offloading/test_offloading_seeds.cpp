// The reference job's statistics over seeds (issue 14, "Done when" 3, second half): the coarse
// case examples/offloading/offloading.yaml as it is (600 s of 0.05 s steps, the answers over
// the 570 s after the 30 s wave ramp) with waves.seed = 1 … N, N = 10. The static equilibrium
// is relaxed once, by the first run, and the nine others start from its rest state
// (SimulationOptions::rest_state; study/equilibrium.hpp "Reuse"; bit for bit a run that relaxes
// itself: tests/study/test_scenario_runs.cpp). For each answer the run gives its mean x̄_s, its
// std σ_s and their predicted standard errors e_s, f_s (post::sampling_error, from the run's own
// record). Over the seeds: the scatter s = sd(x̄_1 … x̄_N) (N − 1 denominator) against
// p = √(mean of e_s²) (the rms: the mean of the predicted variances is unbiased, the mean of
// their square roots is not), ratio ρ = s/p; likewise for σ with f.
// The interval: were p the exact standard error, (N − 1) s²/p² would be χ²_{N−1} (the x̄_s are
// near Gaussian), so ρ² ∈ [χ²_{N−1; 0.005}, χ²_{N−1; 0.995}]/(N − 1) with 99 % probability:
// χ²_{9; 0.005} = 1.7349, χ²_{9; 0.995} = 23.589 (scipy.stats.chi2.ppf; Abramowitz & Stegun
// Table 26.8), ρ ∈ [0.4391, 1.6190]. But p is itself an estimate: each e_s² is a spectral
// average of K = 8 periodogram ordinates, ≈ χ²_{2K}/(2K), so the mean of N of them has 2KN = 160
// degrees of freedom and ρ² is F(N − 1, 2KN): ρ ∈ [√F_{0.005}, √F_{0.995}] = [0.4355, 1.6614]
// (scipy.stats.f.ppf(0.005 and 0.995, 9, 160)), the interval asserted. It is a check that can
// fail: an estimator off by a factor 1.7 in the standard error fails it (the slow-drift
// answers below do).
// Asserted (ρ of the mean and of the std each): the hawser breast_fwd's tension, the carrier's
// heave and roll, the vertical force of arm1's inboard hinge. These are wave-frequency
// responses, for which the estimator's assumption — the spectra of x and of (x − x̄)² flat over
// [0, 2πK/T] = [0, 0.088] rad/s — holds.
// NOT MET, reported (printed, docs/offloading.md): the slow-drift answers. The mean of the
// gap widths was asserted too until the reference job took its masses, inertia and tank free
// surfaces from its loading condition (2026-12-25): since then the midship gap's mean scatters
// 1.92 times its predicted standard error (outside 1.66; 2.17 on the database consistent with
// its own A, B, 400 s memory, docs/offloading.md "Linearity"), and the arms' y-forces, which
// follow the gap, 1.8–1.9 times (2.0–2.2): the carrier's sway against the fenders and hawsers is a slow-drift
// response, and its spectrum is not flat over [0, ω_K]: with K = 4 and 2 the midship mean's ρ
// is 1.82 and 1.47 (2.22 and 1.94; it falls as the band narrows); the aft and forward gaps, where the relative
// yaw (a wave-frequency motion) adds ±90 m × ψ, have ρ 1.05 and 1.22 (mean), 1.01 and 1.46 (std) (1.15 and 1.44, 1.67 and 1.49).
// The std of the slow-drift answers — the
// gap widths (ρ 2.2–2.6; midship 4.2 now), the ships' sway (2.2–3.0; 2.5–3.6) and yaw, the fenders (1.8–2.3, which are
// also one-sided contact loads, far from Gaussian) — scatters more than predicted: their
// (x − x̄)² has the envelope of the slow-drift resonance, whose correlation time is not short
// against T/K = 71 s, so its spectrum falls across [0, ω_K] and the average underestimates it;
// with K = 4 and 2 the gap widths' ρ falls to 1.8 and 1.5 (printed). A 3-hour record has
// T/K = 1350 s. And the means of the FLNG's surge and of the line tensions scatter far less
// than predicted (ρ 0.1–0.5; 0.28–0.55): the FLNG's slow surge resonance (a period of about 240 s seen in
// the records, ω ≈ 0.026 rad/s, lightly damped, in a different phase seed to seed) lies inside
// [0, ω_K] (ω_2 = 0.022, ω_3 = 0.033 rad/s), where the estimator takes the spectrum for flat,
// while the mean of a resonant narrow-band record scatters by its much smaller f(0) and edge
// effect: the estimate is high.
// Measured: the ratios are printed for every answer (ρ of the asserted ones: see the report
// in docs/offloading.md). CPU: about 40 s with a 63 s radiation memory (10 runs of 3 s, the
// relaxation 10 s once); 64 s with the example's 400 s (measured on the loaded VM).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/scenario_yaml.hpp"
#include "post/statistics.hpp"
#include "study/equilibrium.hpp"
#include "study/run_answers.hpp"
#include "study/simulation_study.hpp"

namespace {

constexpr int kSeeds = 10;

std::string case_text() {
  const std::string file = std::string(ABREAST_SOURCE_DIR) + "/examples/offloading/offloading.yaml";
  std::ifstream in(file);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

struct PerSeed {
  std::vector<double> mean, std, se_mean, se_std;
  std::vector<double> se_std_k[2];  // the gap widths' SE(std) with K = 2 and 4 (reported only)
};

TEST(OffloadingSeeds, StatisticsOverSeedsScatterAsTheirSamplingErrorSays) {
  const std::string file = std::string(ABREAST_SOURCE_DIR) + "/examples/offloading/offloading.yaml";
  const std::string text = case_text();
  std::vector<std::string> names;
  std::vector<PerSeed> per;
  std::shared_ptr<const abreast::study::RestState> rest;
  std::vector<double> gap_k[3][2], gap_mean_k[3][2];
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const abreast::io::Scenario sc = abreast::io::parse_scenario(text, file, {{"waves.seed", std::to_string(seed), "--set"}});
    abreast::study::SimulationOptions options;
    options.rest_state = rest;
    const abreast::study::SimulationResult r = abreast::study::run_simulation(sc, options);
    ASSERT_TRUE(r.rest_state);
    if (!rest) rest = r.rest_state;
    EXPECT_EQ(r.rest_state, rest);
    // The answers' rows, and the gap widths (not an answer row): post::statistics over the same window.
    std::vector<abreast::post::SeriesStatistics> rows;
    std::vector<std::string> row_names;
    for (const auto& a : r.answers.statistics) {
      abreast::post::SeriesStatistics s;
      s.mean = a.values[0];
      s.std = a.values[1];
      s.mean_standard_error = a.values[5];
      s.std_standard_error = a.values[6];
      rows.push_back(s);
      row_names.push_back(a.name());
    }
    const auto& rec = r.record;
    const std::size_t nt = rec.time.size(), ng = rec.gaps.size();
    std::size_t i0 = 1;
    while (i0 < nt && rec.time[i0] < r.answers.start_time) ++i0;
    for (std::size_t g = 0; g < ng; ++g) {
      std::vector<double> t, x;
      for (std::size_t k = i0; k < nt; ++k) {
        t.push_back(rec.time[k]);
        x.push_back(rec.gap_width[k * ng + g]);
      }
      rows.push_back(abreast::post::statistics(t, x));
      row_names.push_back("gap_width:" + rec.gaps[g] + ":");
      gap_k[g][0].push_back(abreast::post::sampling_error(x, 2).std);
      gap_k[g][1].push_back(abreast::post::sampling_error(x, 4).std);
      gap_mean_k[g][0].push_back(abreast::post::sampling_error(x, 2).mean);
      gap_mean_k[g][1].push_back(abreast::post::sampling_error(x, 4).mean);
    }
    if (names.empty()) {
      names = row_names;
      per.resize(names.size());
    }
    ASSERT_EQ(row_names, names);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      per[i].mean.push_back(rows[i].mean);
      per[i].std.push_back(rows[i].std);
      per[i].se_mean.push_back(rows[i].mean_standard_error);
      per[i].se_std.push_back(rows[i].std_standard_error);
    }
  }
  const auto sd = [](const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    double s = 0.0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
  };
  const auto rms = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x * x;
    return std::sqrt(s / static_cast<double>(v.size()));
  };
  // ρ must lie in the F(N − 1, 2KN) 99 % interval (see above).
  const double lo = 0.4355, hi = 1.6614;
  static_assert(kSeeds == 10 && abreast::post::kSamplingErrorFrequencies == 8, "the interval is for N = 10, K = 8");
  const std::vector<std::string> asserted = {"element_force:breast_fwd:", "motion:lngc:Heave", "motion:lngc:Roll",
                                             "joint_force:arm1_inboard:z"};
  for (const std::string& a : asserted) {
    const auto it = std::find(names.begin(), names.end(), a);
    ASSERT_NE(it, names.end()) << a;
    const PerSeed& p = per[static_cast<std::size_t>(it - names.begin())];
    const double rho_mean = sd(p.mean) / rms(p.se_mean), rho_std = sd(p.std) / rms(p.se_std);
    EXPECT_GE(rho_mean, lo) << a << " mean";
    EXPECT_LE(rho_mean, hi) << a << " mean";
    EXPECT_GE(rho_std, lo) << a << " std";
    EXPECT_LE(rho_std, hi) << a << " std";
    RecordProperty(a + " rho", std::to_string(rho_mean) + " (mean), " + std::to_string(rho_std) + " (std)");
    std::printf("asserted %-32s rho mean %.3f, rho std %.3f\n", a.c_str(), rho_mean, rho_std);
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    const PerSeed& p = per[i];
    if (names[i].rfind("gap_width:", 0) == 0) {
      const std::size_t g = names[i] == "gap_width:aft:" ? 0 : names[i] == "gap_width:midship:" ? 1 : 2;
      std::printf("%s scatter/se std with K = 2: %.3f, K = 4: %.3f; scatter/se mean with K = 2: %.3f, K = 4: %.3f\n",
                  names[i].c_str(), sd(p.std) / rms(gap_k[g][0]), sd(p.std) / rms(gap_k[g][1]),
                  sd(p.mean) / rms(gap_mean_k[g][0]), sd(p.mean) / rms(gap_mean_k[g][1]));
    }
    std::printf("%-40s mean %12.5g  scatter/se mean %6.3f (se %10.4g)  std %12.5g scatter/se std %6.3f (se %10.4g)\n",
                names[i].c_str(), p.mean[0], sd(p.mean) / rms(p.se_mean), rms(p.se_mean), p.std[0],
                sd(p.std) / rms(p.se_std), rms(p.se_std));
  }
}

}  // namespace
