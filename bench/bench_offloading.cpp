// The reference job's time step (issue 14's speed target: the whole offloading scenario,
// examples/offloading/offloading.yaml — 2 ships with 12 × 12 radiation memory, 12 arm bodies
// on 16 joints, 8 chains of 20 ANCF elements with the seabed, 4 hawsers, 4 fenders — at
// h = 0.02-0.05 s: ≥ 500× real time on the 2 cores) and what it is made of.
// Set-up (not timed): io::read_scenario of the example (its coarse database, bem_coarse.nc,
// read from the file), the simulator, study::relax_to_equilibrium — exactly what `abreast
// simulate` does before its first step — then the run from that rest state with the waves on.
// BM_Step/<radiation>/<h in ms>: mbd::Simulator::step(), 300 s of sea after the 30 s ramp
// (the first 600 steps of 0.05 s (1500 of 0.02 s) are taken untimed so the ramp is over and the
// convolution's window is full); radiation 0 = `convolution` (the example's setting), 1 =
// `state_space` (hydrodynamics.radiation overridden, the fit of timedomain/state_space.hpp at
// its default tolerance); a third argument 1: the lines concurrently (StepOptions::
// concurrent_elements, OpenMP: set OMP_NUM_THREADS=2). Counter x_real_time = simulated s per
// CPU second (Google Benchmark's rate counters divide by CPU time: with the machine shared,
// wall time is not the step's cost). Google Benchmark's CPU time is the main thread's: for the
// concurrent lines read the wall time (Time), not x_real_time.
// BM_Breakdown/<radiation>/<h in ms>: the same steps with every force element wrapped in a
// timer (Timed below: add_forces, row_step_terms, evaluate_row, set_row_multiplier, advance)
// and the simulator's phases timed (mbd::StepProfile: without one attached a step reads no
// clock). Counters, µs per step: excitation (wave_excitation), radiation, hydrostatic,
// viscous (viscous_damping), lines (mooring_line: the 8 lines' block-tridiagonal steps and
// their fairlead rows), hawsers_fenders, other_elements (the arms' and the rest); the
// simulator's own work: rows (g, G, M⁻¹Gᵀ, right-hand sides, less the elements' evaluate_row),
// spook_solve (first Schur fill + sparse LDLᵀ + solve), active_set (its checks and further
// passes; passes = solves per step), refine (the second defect prediction), the_rest
// (forces and finish less the elements': gravity, v*, integration); step = the whole step as
// timed by the profile (the timers' own cost, about 2 clock reads per element call, is in it:
// compare with BM_Step). Run alone on the machine: `build/bench_offloading`.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "io/scenario_yaml.hpp"
#include "mbd/simulator.hpp"
#include "study/equilibrium.hpp"

namespace mbd = abreast::mbd;
namespace io = abreast::io;

namespace {

using Clock = std::chrono::steady_clock;

// Seconds accumulated by the wrapped elements of one type.
using Totals = std::map<std::string, double>;

// A force element with a timer around every call a step makes; the rest is delegated.
class Timed final : public mbd::Force {
 public:
  Timed(std::unique_ptr<mbd::Force> inner, std::shared_ptr<Totals> totals)
      : Force(inner->name(), inner->bodies()), inner_(std::move(inner)), totals_(std::move(totals)), slot_(&(*totals_)[inner_->type()]) {}
  std::unique_ptr<Force> clone() const override { return std::make_unique<Timed>(inner_->clone(), totals_); }
  std::string type() const override { return inner_->type(); }
  void validate(int n) const override { inner_->validate(n); }
  void setup(const mbd::ForceState& s, double h) override { inner_->setup(s, h); }
  void add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) override {
    const auto t0 = Clock::now();
    inner_->add_forces(s, f);
    magnitude_ = inner_->magnitude();
    lap(t0);
  }
  double potential_energy(const mbd::ForceState& s) const override { return inner_->potential_energy(s); }
  double conservative_power(const mbd::ForceState& s) const override { return inner_->conservative_power(s); }
  double non_conservative_power(const mbd::ForceState& s) const override { return inner_->non_conservative_power(s); }
  void advance(const mbd::ForceState& s, double h) override {
    const auto t0 = Clock::now();
    inner_->advance(s, h);
    magnitude_ = inner_->magnitude();
    lap(t0);
  }
  bool body_forces(const mbd::ForceState& s, Eigen::Ref<Eigen::VectorXd> out) const override { return inner_->body_forces(s, out); }
  void save_state(std::vector<double>& out) const override { inner_->save_state(out); }
  void load_state(std::span<const double>& in) override { inner_->load_state(in); }
  int row_count() const override { return inner_->row_count(); }
  mbd::CompliantRow row(int i) const override { return inner_->row(i); }
  void evaluate_row(int i, const mbd::ForceState& s, mbd::RowKinematics& r) const override {
    const auto t0 = Clock::now();
    inner_->evaluate_row(i, s, r);
    lap(t0);
  }
  void set_row_multiplier(int i, double lambda) override {
    const auto t0 = Clock::now();
    inner_->set_row_multiplier(i, lambda);
    magnitude_ = inner_->magnitude();
    lap(t0);
  }
  void row_step_terms(int i, double& c, double& b) const override {
    const auto t0 = Clock::now();
    inner_->row_step_terms(i, c, b);
    lap(t0);
  }
  double kinetic_energy() const override { return inner_->kinetic_energy(); }

 private:
  void lap(Clock::time_point t0) const { *slot_ += std::chrono::duration<double>(Clock::now() - t0).count(); }
  std::unique_ptr<mbd::Force> inner_;
  std::shared_ptr<Totals> totals_;
  double* slot_;  // (*totals_)[type()]: std::map nodes do not move
};

// The example at rest (the equilibrium of `abreast simulate`), per radiation method and h.
struct Case {
  io::Scenario scenario;
  std::unique_ptr<mbd::Simulator> sim;
  mbd::SimulationData rest;
  long warm_steps = 0;
};

const Case& reference(int radiation, int h_ms) {
  static std::map<std::pair<int, int>, std::unique_ptr<Case>> cases;
  auto& c = cases[{radiation, h_ms}];
  if (c) return *c;
  c = std::make_unique<Case>();
  std::vector<io::YamlOverride> o;
  if (radiation == 1) o.push_back({"hydrodynamics.radiation", "state_space"});
  const double h = h_ms * 1e-3;
  o.push_back({"simulation.time_step", std::to_string(h)});
  c->scenario = io::read_scenario(ABREAST_OFFLOADING_CASE, o);
  c->sim = std::make_unique<mbd::Simulator>(c->scenario.model, c->scenario.options);
  const auto t0 = Clock::now();
  const auto eq = abreast::study::relax_to_equilibrium(c->scenario, *c->sim);
  std::fprintf(stderr, "bench_offloading: radiation %d, h %d ms: equilibrium %ld steps, %.1f s wall\n", radiation, h_ms,
               eq.steps, std::chrono::duration<double>(Clock::now() - t0).count());
  c->warm_steps = std::lround(30.0 / h);
  for (long i = 0; i < c->warm_steps; ++i) c->sim->step();
  c->rest = c->sim->data();
  return *c;
}

const char* label(int radiation) { return radiation == 1 ? "state_space" : "convolution"; }

void BM_Step(benchmark::State& state) {
  const int rad = static_cast<int>(state.range(0)), h_ms = static_cast<int>(state.range(1));
  const Case& c = reference(rad, h_ms);
  mbd::StepOptions so = c.scenario.options;
  so.concurrent_elements = state.range(2) != 0;
  mbd::Simulator sim(c.scenario.model, so);
  sim.set_data(c.rest);
  for (auto _ : state) sim.step();
  state.counters["x_real_time"] = benchmark::Counter(static_cast<double>(state.iterations()) * h_ms * 1e-3, benchmark::Counter::kIsRate);
  state.counters["bodies"] = static_cast<double>(sim.state().size());
  state.counters["rows"] = sim.row_count();
  state.counters["elements"] = sim.element_count();
  state.SetLabel(std::string(label(rad)) + (so.concurrent_elements ? ", lines concurrent" : ""));
}

void BM_Breakdown(benchmark::State& state) {
  const int rad = static_cast<int>(state.range(0)), h_ms = static_cast<int>(state.range(1));
  const Case& c = reference(rad, h_ms);
  mbd::Simulator sim(c.scenario.model, c.scenario.options);
  auto totals = std::make_shared<Totals>();
  mbd::SimulationData d = c.rest;
  mbd::ForceElements wrapped;
  for (std::size_t e = 0; e < d.elements.size(); ++e) wrapped.push_back(std::make_unique<Timed>(d.elements[e]->clone(), totals));
  d.elements = std::move(wrapped);
  sim.set_data(d);
  mbd::StepProfile p;
  sim.set_profile(&p);
  double passes = 0;
  for (auto _ : state) {
    sim.step();
    passes += sim.active_set_passes();
  }
  const double n = static_cast<double>(p.steps), us = 1e6 / n;
  const auto get = [&](const char* t) { return totals->count(t) ? totals->at(t) : 0.0; };
  double elements = 0;
  for (const auto& [t, s] : *totals) elements += s;
  const double hydro_keys = get("wave_excitation") + get("radiation") + get("hydrostatic") + get("viscous_damping");
  state.counters["excitation"] = get("wave_excitation") * us;
  state.counters["radiation"] = get("radiation") * us;
  state.counters["hydrostatic"] = get("hydrostatic") * us;
  state.counters["viscous"] = get("viscous_damping") * us;
  state.counters["lines"] = get("mooring_line") * us;
  state.counters["hawsers_fenders"] = (get("hawser") + get("fender")) * us;
  state.counters["other_elements"] = (elements - hydro_keys - get("mooring_line") - get("hawser") - get("fender")) * us;
  // The elements' calls fall in the forces and finish phases (add_forces, advance), in rows
  // (evaluate_row, row_step_terms) and refine (evaluate_row): the simulator's own share is the
  // phases less what the elements took; rows + refine share the elements' row calls, which are
  // counted once in the elements above.
  state.counters["spook_solve"] = p.solve * us;
  state.counters["active_set"] = p.active_set * us;
  state.counters["rows_refine_rest"] = (p.rows + p.refine + p.forces + p.finish - elements) * us;
  state.counters["step"] = (p.forces + p.rows + p.solve + p.active_set + p.refine + p.finish) * us;
  state.counters["passes"] = passes / n;
  for (const auto& [t, s] : *totals)
    if (t != "wave_excitation" && t != "radiation" && t != "hydrostatic" && t != "viscous_damping" && t != "mooring_line" &&
        t != "hawser" && t != "fender")
      state.counters["other:" + t] = s * us;
  state.SetLabel(label(rad));
}

constexpr long kSteps05 = 6000, kSteps02 = 15000;  // 300 s of sea

}  // namespace

BENCHMARK(BM_Step)->Args({0, 50, 0})->Iterations(kSteps05)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Step)->Args({1, 50, 0})->Iterations(kSteps05)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Step)->Args({0, 20, 0})->Iterations(kSteps02)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Step)->Args({1, 20, 0})->Iterations(kSteps02)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Step)->Args({0, 50, 1})->Iterations(kSteps05)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Breakdown)->Args({0, 50})->Iterations(kSteps05)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Breakdown)->Args({1, 50})->Iterations(kSteps05)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Breakdown)->Args({0, 20})->Iterations(kSteps02)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Breakdown)->Args({1, 20})->Iterations(kSteps02)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
