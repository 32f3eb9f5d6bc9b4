// The whole time step of two coupled ships (issue 11's speed target: 12 DOFs, dt = 0.05 s,
// 60 s memory, an irregular sea of 200 components, one core: ≥ 1,000× real time with direct
// convolution, ≥ 10,000× with state space). The database is a real BEM run, built once in
// memory (bench/two_ships.yaml: a 250 × 40 × 12 m and a 200 × 32 × 10 m box side by side, 5 m
// gap, 854 hull panels, 1314 unknowns with the lids, 0.05-2.0 rad/s every 0.05 and ω = ∞,
// heading 150°, mean drift, a damping lid on the gap), timed as BM_DatabaseSetup. A∞ is the
// BEM's ω = ∞ result (added_mass_infinite: bem), as in the numbers of docs/performance.md; on
// this coarse mesh Ogilvie's differs from it by 13 % of the diagonal, and `auto` takes Ogilvie's
// (its asymmetry ρ(M_s⁻¹A_a) = 0.036, accepted). The model is what `abreast simulate` builds
// (timedomain::add_floating_bodies): mass block M + A∞, hydrostatics, radiation memory,
// JONSWAP excitation (Hs 3 m, Tp 10 s, γ 3.3; 200 components over the band), Newman's slow
// drift, linear roll damping, and a linear mooring (surge, sway, yaw springs of 120 s natural
// period on each ship) with a linearised fender/hawser coupling in sway between them.
// BM_Step/<method>/<drift>: mbd::Simulator::step(), 1 h of simulated time (72,000 steps: on
// this coarse mesh neither the kernels nor their state-space fit are passive everywhere, and
// runs of 3 h can diverge; the counter final_abs_heave_m is NaN when one did).
// The element benchmarks time what the step is made of, one at a time: the excitation sum,
// the slow drift, the memory's force() + push(), and the bare SPOOK step (the same model
// without waves and radiation memory). The wave sums and the state-space modes run in AVX2/FMA
// lanes on CPUs that have them (src/timedomain/lanes.hpp), as on the machine of the numbers.
// Counters: x_real_time = simulated seconds per wall-clock second; states = the state-space
// order (report.fit->states); window_steps = the convolution's N. Run with OMP_NUM_THREADS=1
// (one core); ABREAST_BENCH_CASE=FILE.yaml runs another case of two bodies. Results and how
// to rerun: docs/performance.md "Two coupled ships".
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <memory>
#include <numbers>

#include "hydro/database.hpp"
#include "io/frequency_case.hpp"
#include "mbd/linear_force.hpp"
#include "mbd/simulator.hpp"
#include "study/frequency_study.hpp"
#include "timedomain/convolution.hpp"
#include "timedomain/floating.hpp"
#include "timedomain/hydro_forces.hpp"
#include "waves/spectrum.hpp"
#include "waves/synthesis.hpp"

namespace td = abreast::timedomain;
namespace mbd = abreast::mbd;
namespace waves = abreast::waves;

namespace {

constexpr double kDt = 0.05, kMemory = 60.0;
constexpr int kComponents = 200;
constexpr long kSteps = 72000;  // 1 h at dt = 0.05 s
constexpr auto kAddedMassInfinite = td::AddedMassInfinite::bem;

struct Setup {
  abreast::hydro::Database db;
  double seconds = 0.0;  // wall clock of the frequency study
};

const Setup& database() {
  static const Setup s = [] {
    Setup r;
    const auto t0 = std::chrono::steady_clock::now();
    const char* other = std::getenv("ABREAST_BENCH_CASE");  // another case file (same two bodies)
    const abreast::io::FrequencyCase c = abreast::io::read_frequency_case(other && *other ? other : ABREAST_BENCH_CASE);
    r.db = abreast::study::run_frequency_study(c).dataset;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }();
  return s;
}

const waves::Jonswap& spectrum() {
  static const waves::Jonswap j(3.0, 10.0, 3.3);
  return j;
}

struct Built {
  mbd::Model model;
  td::FloatingReport report;
};

// The two ships as `abreast simulate` builds them (io/scenario_floating.cpp), in memory.
Built build(td::RadiationMethod method, bool waves_on, bool drift) {
  const auto& db = database().db;
  Built b;
  std::vector<td::FloatingBody> fb;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(12, 12);
  for (int i = 0; i < 2; ++i) {
    mbd::Body body;
    body.name = db.body_names[static_cast<std::size_t>(i)];
    td::database_rigid_mass(db, i, body.mass, body.inertia);
    body.position = td::database_cog(db, i);
    b.model.bodies.push_back(body);
    td::FloatingBody f;
    f.database_body = i;
    f.model_body = i;
    // Roll damping, 5 % of critical with the rigid roll inertia and the database's C44.
    const double c44 = db.hydrostatic_stiffness(6 * i + 3, 6 * i + 3);
    f.linear_damping(3, 3) = 0.05 * 2 * std::sqrt(c44 * body.inertia(0, 0));
    fb.push_back(f);
    // Mooring: surge, sway, yaw springs of 120 s natural period (rigid mass or inertia).
    const double w2 = std::pow(2 * std::numbers::pi / 120.0, 2);
    K(6 * i, 6 * i) = K(6 * i + 1, 6 * i + 1) = w2 * body.mass;
    K(6 * i + 5, 6 * i + 5) = w2 * body.inertia(2, 2);
  }
  // Fenders and hawsers linearised: a sway spring between the ships (a tenth of the moorings').
  const double ks = 0.1 * K(1, 1);
  K(1, 1) += ks, K(7, 7) += ks, K(1, 7) -= ks, K(7, 1) -= ks;
  b.model.elements.push_back(std::make_shared<mbd::LinearForce>("mooring", std::vector<int>{0, 1}, K, Eigen::MatrixXd()));
  std::optional<td::Sea> sea;
  if (waves_on) {
    double lo = 1e300, hi = 0;
    for (double w : db.omegas)
      if (w > 0 && std::isfinite(w)) lo = std::min(lo, w), hi = std::max(hi, w);
    waves::SynthesisOptions so;
    so.depth = db.water_depth;
    so.g = db.g;
    sea = td::Sea{waves::WaveComponents::from_spectrum(spectrum(), {lo, hi}, kComponents, db.headings.at(0), 1, so),
                  20.0, {}};
  }
  td::FloatingOptions o;
  o.radiation = method;
  o.kernels.memory = kMemory;
  o.drift = drift;
  o.added_mass_infinite = kAddedMassInfinite;
  b.report = td::add_floating_bodies(db, fb, sea, &spectrum(), o, kDt, b.model);
  static bool said = false;
  if (!said) {
    for (const auto& w : b.report.warnings) std::fprintf(stderr, "bench_timedomain_ships: warning: %s\n", w.c_str());
    said = true;
  }
  return b;
}

void rate(benchmark::State& state) {
  state.counters["x_real_time"] = benchmark::Counter(static_cast<double>(state.iterations()) * kDt, benchmark::Counter::kIsRate);
}

void BM_DatabaseSetup(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(database().db.n_panels);
  state.counters["study_s"] = database().seconds;
  state.counters["panels"] = database().db.n_panels;
  state.counters["frequencies"] = static_cast<double>(database().db.omegas.size());
}
BENCHMARK(BM_DatabaseSetup)->Iterations(1)->Unit(benchmark::kMillisecond);

// add_floating_bodies alone: kernels (and the fit), excitation interpolation, drift table.
void BM_FloatingSetup(benchmark::State& state) {
  const auto method = static_cast<td::RadiationMethod>(state.range(0));
  (void)database();
  int states = 0;
  bool reused = false;
  for (auto _ : state) {
    Built b = build(method, true, true);
    states = b.report.fit ? b.report.fit->states : 0;
    reused = b.report.fit && b.report.fit->reused;
    benchmark::DoNotOptimize(b.model.elements.size());
  }
  state.counters["states"] = states;
  // 1: the fit was the process's previous one, copied (fit_state_space's reuse), not timed.
  state.counters["fit_reused"] = reused ? 1 : 0;
  state.SetLabel(td::to_string(method));
}
BENCHMARK(BM_FloatingSetup)
    ->Arg(static_cast<int>(td::RadiationMethod::convolution))
    ->Arg(static_cast<int>(td::RadiationMethod::state_space))
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// The whole step: range(0) the radiation method, range(1) drift on (1) or off (0).
void BM_Step(benchmark::State& state) {
  const auto method = static_cast<td::RadiationMethod>(state.range(0));
  const bool drift = state.range(1) != 0;
  Built b = build(method, true, drift);
  mbd::Simulator sim(b.model, mbd::StepOptions{kDt});
  for (auto _ : state) sim.step();
  rate(state);
  // A sanity check: the ships float (NaN: the run diverged).
  double heave = 0;
  for (const auto& s : sim.state()) heave = std::isfinite(s.position.z()) ? std::max(heave, std::abs(s.position.z())) : NAN;
  state.counters["final_abs_heave_m"] = heave;
  if (b.report.fit) state.counters["states"] = b.report.fit->states;
  state.counters["kernel_samples"] = b.report.kernels.n_samples();
  state.SetLabel(std::string(td::to_string(method)) + (drift ? ", drift" : ", no drift"));
}
BENCHMARK(BM_Step)
    ->Args({static_cast<int>(td::RadiationMethod::convolution), 0})
    ->Args({static_cast<int>(td::RadiationMethod::convolution), 1})
    ->Args({static_cast<int>(td::RadiationMethod::state_space), 0})
    ->Args({static_cast<int>(td::RadiationMethod::state_space), 1})
    ->Iterations(kSteps)
    ->Unit(benchmark::kMicrosecond);

// The bare SPOOK step: mass block, hydrostatics, roll damping and mooring; calm water, no memory.
void BM_StepBare(benchmark::State& state) {
  Built b = build(td::RadiationMethod::none, false, false);
  mbd::Simulator sim(b.model, mbd::StepOptions{kDt});
  for (auto _ : state) sim.step();
  rate(state);
}
BENCHMARK(BM_StepBare)->Iterations(kSteps)->Unit(benchmark::kMicrosecond);

template <class T>
const T* element(const Built& b, const std::string& type) {
  for (const auto& e : b.model.elements)
    if (e->type() == type) return dynamic_cast<const T*>(e.get());
  return nullptr;
}

// e.force(t, F) at successive steps (a time-dependent load's sum alone).
template <class Load>
void time_force(benchmark::State& state, const Load& e) {
  Eigen::VectorXd F(12);
  double t = 0;
  for (auto _ : state) {
    e.force(t, F);
    benchmark::DoNotOptimize(F.data());
    t += kDt;
  }
  rate(state);
}

// The excitation sum: 200 components × 12 DOFs, Re Σ H_i e^{−iω_i t}.
void BM_Excitation(benchmark::State& state) {
  const Built b = build(td::RadiationMethod::none, true, false);
  time_force(state, *element<td::WaveExcitationForce>(b, "wave_excitation"));
}
BENCHMARK(BM_Excitation)->Iterations(kSteps)->Unit(benchmark::kMicrosecond);

// Newman's slow drift: 200 components, 12 DOFs.
void BM_Drift(benchmark::State& state) {
  const Built b = build(td::RadiationMethod::none, true, true);
  const auto* e = element<td::WaveDriftForce>(b, "wave_drift");
  if (!e) {
    state.SkipWithError("no drift element (the database has no drift table)");
    return;
  }
  time_force(state, *e);
}
BENCHMARK(BM_Drift)->Iterations(kSteps)->Unit(benchmark::kMicrosecond);

// The memory alone: force() + push() of the BEM kernels.
void BM_Memory(benchmark::State& state) {
  const auto method = static_cast<td::RadiationMethod>(state.range(0));
  const Built b = build(method, false, false);
  const auto* r = element<td::RadiationForce>(b, "radiation");
  std::unique_ptr<td::RadiationMemory> mem = r->memory().clone();
  Eigen::VectorXd v(12), mu(12);
  double t = 0;
  for (auto _ : state) {
    for (int i = 0; i < 12; ++i) v(i) = std::sin(0.3 * t + i);
    mem->force(v, mu);
    mem->push(v);
    benchmark::DoNotOptimize(mu.data());
    t += kDt;
  }
  rate(state);
  if (b.report.fit) state.counters["states"] = b.report.fit->states;
  state.SetLabel(td::to_string(method));
}
BENCHMARK(BM_Memory)
    ->Arg(static_cast<int>(td::RadiationMethod::convolution))
    ->Arg(static_cast<int>(td::RadiationMethod::state_space))
    ->Iterations(kSteps)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
