// `loading: {..., follow_transfer: true}` (issue 13): a floating body's mass, centre of gravity,
// inertia and free-surface moments follow a cargo-transfer schedule of an `abreast stability`
// case (timedomain/cargo_transfer.hpp, mbd/mass_schedule.hpp), on the barge of the fixture's
// databases (2.47 × 0.6 × 0.1 m draft, COG at the waterline, radii 0.2, 0.7, 0.7 m; ρ = 1000).
// The stability case: the same box (depth 0.3 m), lightship 148.2 kg (the database's mass) at
// the waterline with the database's radii; it receives 8 kg of water (5.4 % of its mass, a
// draft change of 5.4 %) in 20 s of simulated time (1.44 m³/h) into an empty tank off the
// centreline (y = 0.05-0.25 m), then holds.
//  1. Quasi-static: the transfer (20 s) is slow against the heave and roll periods (≈ 1 s):
//     heave follows −Δm g / C33 and heel the linear moment balance
//       φ = −m g c_y / (C44 − m g c_z − g ΔF_t)      (c = G − G₀ body axes, ΔF_t = ρ i_t)
//     within the lag bound |ẋ_static| T_n during the transfer (a damped oscillator driven by a
//     ramp lags by 2ζ/ω_n ≤ T_n/π, its start transient ≤ ẋ/ω_n); after 10 s of hold within
//     1e-3 of the static heave and φ²/2 + 2e-4 of the static heel (the engine turns the
//     weight's arm exactly; the decay's remainder). Measured: the heave's lag is 3e-5 of its
//     bound (a 3-D hull has B(0) = 0 and the heave no viscous damping: no steady lag), the
//     roll's 0.034 (the roll damper's B/C = 0.03 s). And against the stability module's
//     nonlinear equilibrium (stability::equilibrium on the exact box): the box is wall-sided,
//     so the heave is exact up to ΔT (1 − cos φ) and the heel up to the linearisation:
//     ½ (BM/GM) tan²φ (wall-sided GZ) plus the buoyancy layer's moment about the reference
//     point ρ g Δ∇ ΔT / 2 over C44, and the engine's exact turn of the weight's arm (φ²/2):
//     twice their sum (0.36 % of φ here; measured 0.10 %).
//  2. Two barges of the coupled database, one the donor and one the receiver, from time_h =
//     half the schedule: their total mass is constant to round-off at every step, each one's
//     mass is m(τ₀) ∓ ρ rate (τ − τ₀), and the output file has body_mass and body_cog.
//  3. follow_transfer: false is bit-identical to no key; a run resumed from its data halfway
//     (mbd::save_data / load_data) is bit-identical to the unbroken run.
//  4. Bad input: follow_transfer with a case without a transfer, with a ship not in the
//     transfer, on a body without hydrodynamic_body: one line, file:line of the key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"
#include "floating_support.hpp"
#include "io/checkpoint.hpp"
#include "io/dataset.hpp"
#include "io/netcdf_file.hpp"
#include "io/simulation_output.hpp"
#include "io/stability_case.hpp"
#include "stability/loading.hpp"
#include "stability/transfer.hpp"

namespace {

using abreast::test::floating_scenario;
namespace fs = std::filesystem;

constexpr double kRho = 1000.0, kG = 9.81, kL = 2.47, kB = 0.6, kT = 0.1;
constexpr double kM0 = kRho * kL * kB * kT;  // 148.2 kg
constexpr double kRate = 1.44;                // m³/h: 8 kg of water in 20 s
constexpr double kTransferSeconds = 20.0;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("abreast_transfer_" + name);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// The receiver `a` (the simulated barge) and a donor `b`; `extra_ship` adds a third ship.
std::string stability_case(double rate, double duration_h, bool transfer = true, bool extra_ship = false,
                           double lightship_a = kM0, double lightship_b = 140.2) {
  std::string s = fmt::format(R"(environment: {{rho: 1000.0, g: 9.81}}
ships:
  - name: a
    hull: {{box: {{length: 2.47, beam: 0.6, depth: 0.3}}}}
    lightship: {{mass: {}, center_of_gravity: [0.0, 0.0, 0.1], radii_of_gyration: [0.2, 0.7, 0.7]}}
    tanks:
      - {{name: T1, box: {{min: [-0.3, 0.05, 0.02], max: [0.3, 0.25, 0.12]}}, density: 1000.0, fill: 0.0}}
  - name: b
    hull: {{box: {{length: 2.47, beam: 0.6, depth: 0.3}}}}
    lightship: {{mass: {}, center_of_gravity: [0.0, 0.0, 0.1], radii_of_gyration: [0.2, 0.7, 0.7]}}
    tanks:
      - {{name: D1, box: {{min: [-0.3, -0.1, 0.02], max: [0.3, 0.1, 0.12]}}, density: 1000.0, fill: 0.9}}
)",
                              lightship_a, lightship_b);
  if (extra_ship)
    s += R"(  - name: c
    hull: {box: {length: 2.47, beam: 0.6, depth: 0.3}}
    lightship: {mass: 148.2, center_of_gravity: [0.0, 0.0, 0.1], radii_of_gyration: [0.2, 0.7, 0.7]}
)";
  if (transfer)
    s += fmt::format("transfer: {{from: b, to: a, rate_m3_per_h: {}, density: 1000.0, duration_h: {}, step_h: {},\n"
                     "           from_tanks: [D1], to_tanks: [T1]}}\n",
                     rate, duration_h, duration_h);
  return s;
}

struct Series {
  std::vector<double> t, z, roll, mass;
};

Series run_case(const abreast::io::Scenario& sc) {
  Series r;
  abreast::test::run(sc, 0.0, 10, [&](const abreast::mbd::Simulator& sim) {
    const auto& s = sim.state()[0];
    r.t.push_back(sim.time());
    r.z.push_back(s.position.z() - sc.model.bodies[0].position.z());
    r.roll.push_back(abreast::test::rotation_vector(s.orientation.toRotationMatrix()).x());
    r.mass.push_back(sim.mass_properties(0).mass);
  });
  return r;
}

TEST(FloatingTransfer, QuasiStaticHeaveAndHeelFollowLinearHydrostaticsAndTheStabilityEquilibrium) {
  const fs::path d = scratch("quasi_static");
  const double duration_h = kTransferSeconds / 3600.0;
  write(d / "stab.yaml", stability_case(kRate, duration_h));
  const std::string loading = "loading: {file: '" + (d / "stab.yaml").string() + "', ship: a, time_h: 0.0, follow_transfer: true}";
  const auto sc = abreast::io::parse_scenario(floating_scenario("td_barge.nc", {"barge"}, "convolution", 0.005, 30.0, "", {loading}),
                                              (d / "scenario.yaml").string());
  ASSERT_EQ(sc.model.mass_schedules.size(), 1u);
  const Series r = run_case(sc);

  // The references: the loading condition along the schedule (stability module) and the
  // database's C (the barge's own linear hydrostatics).
  const auto db = abreast::io::read_netcdf(abreast::test::database_dir() / "td_barge.nc");
  const double C33 = db.hydrostatic_stiffness(2, 2), C44 = db.hydrostatic_stiffness(3, 3);
  EXPECT_NEAR(C33, kRho * kG * kL * kB, 1e-9 * C33);  // the box's waterplane, exact
  const auto stab = abreast::io::read_stability_case((d / "stab.yaml").string());
  const auto& ship = stab.ships[0];
  const auto& sched = stab.transfer->schedule;
  const abreast::stability::Attitude a0{kT, 0.0, 0.0};
  const auto props0 = abreast::stability::mass_properties(ship.condition, a0);
  struct Static {
    double dm, z, roll, z_rate, roll_rate;
  };
  const auto static_at = [&](double t) {
    const auto at = [&](double tt) {
      abreast::stability::LoadingCondition lc;
      abreast::stability::move_cargo(ship.condition, sched.receiver_tanks, kRate * std::min(tt / 3600.0, duration_h), true,
                                     sched.max_fill, lc);
      const auto p = abreast::stability::mass_properties(lc, a0);
      const Eigen::Vector3d c = p.center_of_gravity - props0.center_of_gravity;
      const double dm = p.mass - kM0;
      const double roll = -p.mass * kG * c.y() / (C44 - p.mass * kG * c.z() - kG * (p.free_surface_transverse - props0.free_surface_transverse));
      return std::pair<double, std::pair<double, double>>{dm, {-dm * kG / C33, roll}};
    };
    const auto [dm, x] = at(t);
    const auto x1 = at(t + 0.01).second, x0 = at(std::max(0.0, t - 0.01)).second;
    const double span = t + 0.01 - std::max(0.0, t - 0.01);
    return Static{dm, x.first, x.second, (x1.first - x0.first) / span, (x1.second - x0.second) / span};
  };
  // Natural periods (upper bounds): the largest A33, A44 over the band.
  double a33 = 0, a44 = 0;
  for (const auto& A : db.added_mass) a33 = std::max(a33, A(2, 2)), a44 = std::max(a44, A(3, 3));
  const double m_end = kM0 + kRho * kRate * duration_h;
  abreast::stability::LoadingCondition lc_end;
  abreast::stability::move_cargo(ship.condition, sched.receiver_tanks, kRate * duration_h, true, sched.max_fill, lc_end);
  const auto props_end = abreast::stability::mass_properties(lc_end, a0);
  const double C44_end = C44 - m_end * kG * (props_end.center_of_gravity.z() - props0.center_of_gravity.z()) -
                         kG * (props_end.free_surface_transverse - props0.free_surface_transverse);
  const double T_heave = 2 * M_PI * std::sqrt((m_end + a33) / C33);
  const double T_roll = 2 * M_PI * std::sqrt((props_end.inertia(0, 0) + a44) / std::min(C44, C44_end));
  RecordProperty("T_heave", std::to_string(T_heave));
  RecordProperty("T_roll", std::to_string(T_roll));
  double worst_z = 0, worst_roll = 0;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    const double t = r.t[i];
    const Static s = static_at(t);
    EXPECT_NEAR(r.mass[i], kM0 + s.dm, 1e-12 * kM0) << t;
    if (t < 8.0 || t > kTransferSeconds) continue;  // past the start transient, during the ramp
    EXPECT_NEAR(r.z[i], s.z, std::abs(s.z_rate) * T_heave) << "t = " << t;
    EXPECT_NEAR(r.roll[i], s.roll, std::abs(s.roll_rate) * T_roll) << "t = " << t;
    worst_z = std::max(worst_z, std::abs(r.z[i] - s.z) / (std::abs(s.z_rate) * T_heave));
    worst_roll = std::max(worst_roll, std::abs(r.roll[i] - s.roll) / (std::abs(s.roll_rate) * T_roll));
  }
  RecordProperty("lag_heave_share_of_bound", std::to_string(worst_z));
  RecordProperty("lag_roll_share_of_bound", std::to_string(worst_roll));
  // After 10 s of hold: the static values.
  const Static end = static_at(r.t.back());
  EXPECT_NEAR(end.dm, 8.0, 1e-9);
  EXPECT_NEAR(r.z.back(), end.z, 1e-3 * std::abs(end.z)) << r.z.back() << " vs " << end.z;
  // Roll: the engine turns the weight's arm exactly (c_y cos φ − c_z sin φ), the formula is
  // linear: φ²/2 relative (5.2e-4 here), plus the decay's remainder (2e-4).
  EXPECT_NEAR(r.roll.back(), end.roll, (0.5 * end.roll * end.roll + 2e-4) * std::abs(end.roll))
      << r.roll.back() << " vs " << end.roll;
  RecordProperty("heave_end_vs_linear", fmt::format("{:.3g}", r.z.back() / end.z - 1));
  RecordProperty("roll_end_vs_linear", std::to_string(r.roll.back() / end.roll - 1));
  // The stability module's nonlinear equilibrium of the final condition.
  const auto eq = abreast::stability::equilibrium(*ship.hull, lc_end, kRho);
  const double phi = eq.attitude.heel;
  // The reference point (0, 0, T₀) of ship axes (the database COG) at the equilibrium (heel φ).
  const double z_ref_nl = -eq.attitude.draft + kT * std::cos(phi);
  const double dT = (m_end - kM0) / (kRho * kL * kB);
  EXPECT_NEAR(r.z.back(), z_ref_nl, 2 * dT * (1 - std::cos(phi)) + 1e-3 * dT) << r.z.back() << " vs " << z_ref_nl;
  // The linearisation: the wall-sided GZ = sin φ (GM + ½ BM tan²φ), the exact arm (φ²/2), the
  // buoyancy layer ρ g Δ∇ about the reference point (ΔT/2 above it), twice their sum.
  const double BM = kB * kB / (12 * kT), GM = kT / 2 + BM - kT;
  const double lin = 0.5 * BM / GM * std::tan(phi) * std::tan(phi) + 0.5 * phi * phi +
                     kRho * kG * (m_end - kM0) / kRho * dT / 2 / C44;
  EXPECT_NEAR(r.roll.back(), phi, 2 * lin * std::abs(phi)) << r.roll.back() << " vs " << phi;
  RecordProperty("roll_linearisation_bound", std::to_string(2 * lin));
  RecordProperty("heave_vs_nonlinear", std::to_string(r.z.back() / z_ref_nl - 1));
  RecordProperty("roll_vs_nonlinear", std::to_string(r.roll.back() / phi - 1));
  RecordProperty("roll_deg", std::to_string(phi * 180 / M_PI));
}

TEST(FloatingTransfer, TwoShipsConserveTheirTotalMassAndTheFileHasTheMassSeries) {
  const fs::path d = scratch("conservation");
  const double duration_h = kTransferSeconds / 3600.0, start_h = 10.0 / 3600.0;
  // At τ₀ = 10 s both weigh the database's 148.2 kg: a = 144.2 + 4, b = 141.4 + 10.8 − 4.
  write(d / "stab.yaml", stability_case(kRate, duration_h, true, false, 144.2, 141.4));
  const auto key = [&](const char* ship) {
    return fmt::format("loading: {{file: '{}', ship: {}, time_h: {}, follow_transfer: true}}", (d / "stab.yaml").string(), ship,
                       start_h);
  };
  const auto sc = abreast::io::parse_scenario(
      floating_scenario("td_two_barges.nc", {"barge1", "barge2"}, "convolution", 0.01, 12.0, "", {key("b"), key("a")}),
      (d / "scenario.yaml").string());
  ASSERT_EQ(sc.model.mass_schedules.size(), 2u);
  abreast::mbd::Simulator sim(sc.model, sc.options);
  abreast::io::SimulationRecord record(sc.model);
  const double total = 2 * kM0;
  double worst = 0;
  const long n = std::lround(sc.duration / sc.options.time_step);
  for (long k = 0; k <= n; ++k) {
    if (k > 0) sim.step();
    if (k % 50 == 0) record.append(sim);
    const double mb = sim.mass_properties(0).mass, ma = sim.mass_properties(1).mass;
    const double tau = std::min(start_h + sim.time() / 3600.0, duration_h);
    const double moved = kRho * kRate * (tau - start_h);
    EXPECT_NEAR(ma, kM0 + moved, 1e-12 * kM0) << sim.time();
    EXPECT_NEAR(mb, kM0 - moved, 1e-12 * kM0) << sim.time();
    worst = std::max(worst, std::abs(ma + mb - total));
  }
  EXPECT_LE(worst, 8 * std::numeric_limits<double>::epsilon() * total);
  RecordProperty("total_mass_deviation_kg", fmt::format("{:.3g}", worst));
  // Past the end of the schedule (t > 10 s) the masses hold: the receiver has 4 kg more.
  EXPECT_NEAR(sim.mass_properties(1).mass, kM0 + 4.0, 1e-9);
  // The file: body_mass (time, body) and body_cog (time, body, xyz).
  abreast::io::write_simulation(d / "out.nc", record, {});
  abreast::io::NetcdfReader nc(d / "out.nc");
  ASSERT_TRUE(nc.has_variable("body_mass"));
  ASSERT_TRUE(nc.has_variable("body_cog"));
  const auto m = nc.doubles("body_mass");
  ASSERT_EQ(m.size(), 2 * record.time.size());
  EXPECT_NEAR(m[0] + m[1], total, 8 * std::numeric_limits<double>::epsilon() * total);
  EXPECT_NEAR(m[m.size() - 1] - m[m.size() - 2], 8.0, 1e-9);  // a − b at the end
  const auto c = nc.doubles("body_cog");
  // The receiver's tank is at y > 0: its centre of gravity moves to port as it fills.
  EXPECT_GT(c[c.size() - 2], 0.0);
}

TEST(FloatingTransfer, FollowTransferOffIsBitIdenticalAndAResumedRunIsBitIdentical) {
  const fs::path d = scratch("bits");
  write(d / "stab.yaml", stability_case(kRate, kTransferSeconds / 3600.0));
  const std::string base = "loading: {file: '" + (d / "stab.yaml").string() + "', ship: a, time_h: 0.0";
  const auto scenario = [&](const std::string& more) {
    return abreast::io::parse_scenario(floating_scenario("td_barge.nc", {"barge"}, "convolution", 0.01, 2.0, "", {base + more + "}"}),
                                       (d / "scenario.yaml").string());
  };
  const auto none = scenario(""), off = scenario(", follow_transfer: false"), on = scenario(", follow_transfer: true");
  EXPECT_TRUE(off.model.mass_schedules.empty());
  const auto states = [](const abreast::io::Scenario& sc, long steps) {
    abreast::mbd::Simulator sim(sc.model, sc.options);
    for (long k = 0; k < steps; ++k) sim.step();
    return abreast::mbd::save_data(sim.data());
  };
  EXPECT_EQ(states(none, 200), states(off, 200));
  // With the schedule the run differs (the weight grows) ...
  const auto full = states(on, 200);
  EXPECT_NE(full, states(none, 200));
  // ... and continues bit for bit from its saved data.
  abreast::mbd::Simulator first(on.model, on.options);
  for (int k = 0; k < 120; ++k) first.step();
  const std::vector<double> saved = abreast::mbd::save_data(first.data());
  abreast::mbd::Simulator resumed(on.model, on.options);
  abreast::mbd::SimulationData data = resumed.data();
  abreast::mbd::load_data(saved, data);
  resumed.set_data(data);
  for (int k = 120; k < 200; ++k) resumed.step();
  EXPECT_EQ(abreast::mbd::save_data(resumed.data()), full);
}

// A checkpoint's inputs digest (io::scenario_inputs_digest, checked on --resume) covers the
// stability case a body's `loading:` reads: another transfer rate there changes the masses a
// resumed run would see, so the digest must change with it (and not without a change).
TEST(FloatingTransfer, CheckpointDigestCoversTheLoadingCase) {
  const fs::path d = scratch("digest");
  const std::string loading = "loading: {file: '" + (d / "stab.yaml").string() + "', ship: a, time_h: 0.0, follow_transfer: true}";
  const auto digest = [&] {
    return abreast::io::scenario_inputs_digest(abreast::io::parse_scenario(
        floating_scenario("td_barge.nc", {"barge"}, "convolution", 0.01, 2.0, "", {loading}), (d / "scenario.yaml").string()));
  };
  write(d / "stab.yaml", stability_case(kRate, kTransferSeconds / 3600.0));
  const std::string first = digest();
  EXPECT_EQ(digest(), first);
  write(d / "stab.yaml", stability_case(0.5 * kRate, kTransferSeconds / 3600.0));
  EXPECT_NE(digest(), first);
}

TEST(FloatingTransfer, BadFollowTransferIsOneLocatedLine) {
  const fs::path d = scratch("bad");
  write(d / "no_transfer.yaml", stability_case(kRate, 0.01, false));
  write(d / "three.yaml", stability_case(kRate, 0.01, true, true));
  const auto error_of = [&](const std::string& file, const std::string& ship, bool floating) {
    std::string text = floating_scenario("td_barge.nc", {"barge"}, "convolution", 0.01, 1.0, "",
                                         {"loading: {file: '" + (d / file).string() + "', ship: " + ship +
                                          ", follow_transfer: true}"});
    if (!floating) {  // the same body without hydrodynamic_body (nor its viscous damping)
      text = "simulation: {duration: 1.0, time_step: 0.01}\nbodies:\n  - {name: barge, position: [0, 0, 0], loading: {file: '" +
             (d / file).string() + "', ship: " + ship + ", follow_transfer: true}}\n";
    }
    try {
      abreast::io::parse_scenario(text, "bad.yaml");
    } catch (const abreast::InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      return what;
    }
    ADD_FAILURE() << "no error for " << file << " " << ship;
    return std::string();
  };
  EXPECT_NE(error_of("no_transfer.yaml", "a", true).find("bad.yaml:4: key 'follow_transfer' in bodies[0].loading: "), std::string::npos)
      << error_of("no_transfer.yaml", "a", true);
  EXPECT_NE(error_of("no_transfer.yaml", "a", true).find("has no transfer"), std::string::npos);
  EXPECT_NE(error_of("three.yaml", "c", true).find("bad.yaml:4: key 'follow_transfer' in bodies[0].loading: ship 'c' is not in "
                                                  "the transfer"),
            std::string::npos)
      << error_of("three.yaml", "c", true);
  EXPECT_NE(error_of("three.yaml", "a", false).find("bad.yaml:3: key 'follow_transfer' in bodies[0].loading on a body without "
                                                   "hydrodynamic_body"),
            std::string::npos)
      << error_of("three.yaml", "a", false);
}

}  // namespace
