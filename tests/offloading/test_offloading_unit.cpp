// Reference-job pieces as units (issue 14). What each test asserts and why its tolerance:
// - Curve::inverse: the piecewise-linear curve's exact inverse (1e-12: round-off of one
//   division), from x = 0 on, through breakpoints and on the extrapolated last segment.
// - Hawser pretension: the hawser, given `pretension: T0`, pulls T0 at the initial geometry
//   (its first step's force is evaluated at the t = 0 state): 1e-12 relative (round-off of
//   l − curve⁻¹(T0) and curve(e)). Fender preload likewise: pushes R0 at t = 0.
// - `mesh: {ship: ...}`: the wetted form (volume CB L B T within the generator's 1e-3).
// - Refusals, by message (file:line, expected): a fender whose point starts beyond its
//   curve's range inside the hull, a line whose catenary passes through a hull_box, pretension
//   with rest_length; and the same line on a bearing clear of the hull is accepted.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/frequency_case.hpp"
#include "io/scenario_rated.hpp"
#include "io/scenario_yaml.hpp"
#include "io/yaml_util.hpp"
#include "study/run_answers.hpp"
#include "mbd/curve.hpp"
#include "io/netcdf_file.hpp"
#include "io/simulation_output.hpp"
#include "mbd/simulator.hpp"
#include "study/simulation_study.hpp"
#include "cli/run_command.hpp"

namespace {

using abreast::mbd::Curve;

std::string refusal(const std::string& text) {
  try {
    abreast::io::parse_scenario(text, "s.yaml");
  } catch (const abreast::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(CurveInverse, ExactOnEverySegmentAndBeyond) {
  const Curve c({{0.0, 0.0}, {0.2, 1.0e5}, {0.4, 2.5e5}, {1.0, 1.0e6}});
  for (double x : {0.0, 0.05, 0.2, 0.31, 0.4, 0.77, 1.0, 1.6}) {
    const double y = c.value(x);
    EXPECT_NEAR(c.inverse(y), x, 1e-12 * std::max(1.0, x)) << "x = " << x;
  }
  // A curve that starts below zero (slack): the first x >= 0 that reaches the target.
  const Curve s({{-1.0, 0.0}, {0.0, 0.0}, {1.0, 10.0}});
  EXPECT_NEAR(s.inverse(5.0), 0.5, 1e-15);
  EXPECT_THROW((void)Curve({{0.0, 0.0}, {1.0, -1.0}}).inverse(1.0), std::invalid_argument);
}

// Two free bodies (no gravity) with a hawser of `pretension` and a fender of `preload`
// between them; the element forces of the first step are those of the t = 0 state.
TEST(Pretension, HawserAndFenderCarryTheirSetLoadsAtTheInitialGeometry) {
  const std::string text = R"(simulation: {duration: 0.0, time_step: 0.001, gravity: [0, 0, 0]}
bodies:
  - {name: a, mass: 1.0e6, inertia: [1e8, 1e8, 1e8], position: [0, 0, 0]}
  - {name: b, mass: 1.0e6, inertia: [1e8, 1e8, 1e8], position: [0, 20, 0]}
forces:
  - {type: hawser, name: h, body1: a, point1: [3, 4, 5], body2: b, point2: [-7, 16, 2],
     curve: [[0.0, 0.0], [0.2, 1.0e5], [0.4, 2.5e5], [1.0, 1.0e6]], pretension: 3.3e5}
  - {type: fender, name: f, body1: a, point1: [0, 5, 0], body2: b, point2: [0, 10, 0], normal: [0, 1, 0],
     curve: [[0.0, 0.0], [0.45, 5.4e5], [0.9, 1.26e6], [2.7, 6.0e6]], preload: 8.0e5}
)";
  const abreast::io::Scenario s = abreast::io::parse_scenario(text, "s.yaml");
  abreast::mbd::Simulator sim(s.model, s.options);
  sim.step();
  EXPECT_NEAR(sim.element_force(0), 3.3e5, 1e-12 * 3.3e5);
  EXPECT_NEAR(sim.element_force(1), 8.0e5, 1e-12 * 8.0e5);
}

const char* const kTwoShips = R"(simulation: {duration: 0.0, time_step: 0.01, gravity: [0, 0, 0]}
bodies:
  - {name: a, mass: 1.0e6, inertia: [1e8, 1e8, 1e8], position: [0, 0, 0]}
  - {name: b, mass: 1.0e6, inertia: [1e8, 1e8, 1e8], position: [0, 20, 0]}
forces:
  - {type: fender, name: f, body1: a, point1: [0, 12, 0], body2: b, point2: [0, 9, 0], normal: [0, 1, 0],
     curve: [[0.0, 0.0], [0.9, 1.26e6], [2.7, 6.0e6]]}
)";

TEST(Refusal, FenderPointInsideTheHullBeyondItsCurve) {
  EXPECT_EQ(refusal(kTwoShips),
            "s.yaml:6: fender 'f' starts 3 m deep (its point2 inside the hull of body1's plane), beyond its curve's "
            "range 2.7 m (expected point2 outside the hull or within the curve's deflections at t = 0)");
  // Within the range: accepted.
  std::string ok = kTwoShips;
  ok.replace(ok.find("point2: [0, 9, 0]"), 17, "point2: [0, 10, 0]");
  EXPECT_EQ(refusal(ok), "(accepted)");
}

TEST(Refusal, PretensionWithRestLength) {
  const std::string text = R"(simulation: {duration: 0.0, time_step: 0.01, gravity: [0, 0, 0]}
bodies:
  - {name: a, mass: 1.0, inertia: [1, 1, 1], position: [0, 0, 0]}
forces:
  - {type: hawser, body1: ground, point1: [0, 0, 1], body2: a, point2: [0, 0, 0],
     curve: [[0, 0], [1, 1]], rest_length: 0.5, pretension: 0.2}
)";
  EXPECT_EQ(refusal(text), "s.yaml:6: forces[0] has both pretension and rest_length (expected one of them (the "
                           "pretension sets the rest length))");
}

// A ship (hull_box 100 x 20 x 45 m, COG at the origin, keel 40 m down) and a chain from a
// ground fairlead just beyond its bow to an anchor 300 m astern: the catenary runs under the
// waterline through the hull. The same line with the ship moved 100 m to port is clear.
std::string line_case(double ship_y) {
  return R"(simulation: {duration: 0.0, time_step: 0.05, gravity: [0, 0, -9.81]}
environment: {rho: 1025.0, depth: 50.0}
bodies:
  - {name: ship, mass: 1.0e7, inertia: [1e9, 1e9, 1e9], position: [0, )" +
         std::to_string(ship_y) + R"(, 0], hull_box: {min: [-50, -10, -40], max: [50, 10, 5]}}
line_types:
  - {name: chain, diameter: 0.1, mass_per_length: 150.0, EA: 8.0e8}
line_settle: false
lines:
  - name: c1
    segments: [{type: chain, length: 380.0, elements: 10}]
    anchor: [-300.0, 0.0, -50.0]
    fairlead: {body: ground, point: [60.0, 0.0, -5.0]}
)";
}

TEST(Refusal, MooringLineThroughAHull) {
  const std::string why = refusal(line_case(0.0));
  EXPECT_EQ(why.rfind("s.yaml:9: line 'c1' passes through the hull of 'ship' (its catenary from the anchor to the "
                      "fairlead is inside the hull_box at [", 0),
            0u)
      << why;
  EXPECT_NE(why.find("(expected an anchor on a bearing clear of the hulls)"), std::string::npos) << why;
  EXPECT_EQ(refusal(line_case(100.0)), "(accepted)");
}

TEST(RelativeMotion, KeysAreChecked) {
  std::string text = std::string(kTwoShips);
  text.replace(text.find("point2: [0, 9, 0]"), 17, "point2: [0, 10, 0]");
  EXPECT_EQ(refusal(text + "relative_motion: {bodies: [a, a]}\n"),
            "s.yaml:8: relative_motion.bodies names one body twice (expected two different bodies)");
  EXPECT_EQ(refusal(text + "relative_motion: {bodies: [a, b], gaps: [{name: g, point1: [0, 5, 0], point2: [0, 15, 0], "
                           "direction: [0, 2, 0]}]}\n"),
            "s.yaml:8: relative_motion.gaps[0].direction has length 2.000000 (expected a unit vector)");
  const abreast::io::Scenario s = abreast::io::parse_scenario(
      text + "relative_motion: {bodies: [a, b], gaps: [{name: g, point1: [0, 5, 0], point2_body: [1, -5, 0], "
             "direction: [0, 1, 0]}]}\n",
      "s.yaml");
  ASSERT_TRUE(s.relative_motion.has_value());
  ASSERT_EQ(s.relative_motion->gaps.size(), 1u);
  // point1 global (0, 5, 0) in a's axes about its COG (0, 0, 0); point2 as given.
  EXPECT_EQ(s.relative_motion->gaps[0].point1, abreast::mbd::Vec3(0, 5, 0));
  EXPECT_EQ(s.relative_motion->gaps[0].point2, abreast::mbd::Vec3(1, -5, 0));
}

// Two bodies without water (no floating bodies, so no `motion` variable): the fender pushes
// them apart from 2 m deflection, and relative_motion and gap_width are still recorded and
// written. The gap station's width grows by exactly the relative sway (no rotation: the
// fender acts along y through both COGs' line, inertia isotropic), the two taken from the
// same states; both equal at t = 0 to their rest values (0 and 2 m).
TEST(RelativeMotion, RigidBodiesWithoutWaterAreRecordedAndWritten) {
  std::string text = std::string(kTwoShips);
  text.replace(text.find("point2: [0, 9, 0]"), 17, "point2: [0, 10, 0]");
  text.replace(text.find("duration: 0.0"), 13, "duration: 1.0");
  text += "relative_motion: {bodies: [a, b], gaps: [{name: g, point1: [0, 10, 0], point2: [0, 12, 0], direction: [0, 1, 0]}]}\n";
  const abreast::io::Scenario sc = abreast::io::parse_scenario(text, "s.yaml");
  const abreast::study::SimulationResult res = abreast::study::run_simulation(sc);
  const abreast::io::SimulationRecord& r = res.record;
  const std::size_t nt = r.time.size();
  ASSERT_EQ(nt, 101u);
  ASSERT_EQ(r.relative_motion.size(), 6 * nt);
  ASSERT_EQ(r.gap_width.size(), nt);
  EXPECT_EQ(r.relative_motion[1], 0.0);
  EXPECT_NEAR(r.gap_width[0], 2.0, 1e-12);
  for (std::size_t k = 0; k < nt; ++k) EXPECT_NEAR(r.gap_width[k] - 2.0, r.relative_motion[6 * k + 1], 1e-9) << k;
  EXPECT_GT(r.relative_motion[6 * (nt - 1) + 1], 0.1);  // pushed apart (about 0.3 m in 1 s)
  const abreast::test::ScratchDir dir("relative_rigid");
  abreast::io::write_simulation(dir.path / "out.nc", r, {});
  abreast::io::NetcdfReader nc(dir.path / "out.nc");
  ASSERT_TRUE(nc.has_variable("relative_motion"));
  ASSERT_TRUE(nc.has_variable("gap_width"));
  EXPECT_FALSE(nc.has_variable("motion"));
  EXPECT_EQ(nc.doubles("gap_width"), r.gap_width);
}

// The static equilibrium before a run is that of the run's start: a load given as a time
// table acts with its t = 0 value (100 N), not with where the relaxation's own clock (up to
// max_time = 200 s) would take the table (1000 N from t = 1 s). A body on a 1000 N/m spring,
// no gravity: rest at z = 0.1 m (1.0 m if the table ran on), to the relaxation's tolerance
// (speed below 1e-8 m/s for 5 s with τ = 1 s damping: |z − 0.1| ≲ τ·1e-8, asserted 1e-6).
TEST(Equilibrium, TabulatedLoadIsHeldAtItsStartValue) {
  const std::string text = R"(simulation: {duration: 0.0, time_step: 0.01, gravity: [0, 0, 0],
             equilibrium: {tolerance: 1.0e-8, hold_time: 5.0, max_time: 200.0, damping_time: 1.0}}
bodies:
  - {name: a, mass: 1.0, inertia: [1, 1, 1], position: [0, 0, 0]}
forces:
  - {type: spring, name: k, body1: ground, point1: [0, 0, -10], body2: a, point2: [0, 0, 0], stiffness: 1000.0}
  - {type: tabulated, name: push, body: a, point: [0, 0, 0], time: [0.0, 1.0], force: [[0, 0, 100.0], [0, 0, 1000.0]]}
)";
  const abreast::io::Scenario sc = abreast::io::parse_scenario(text, "s.yaml");
  const abreast::study::SimulationResult res = abreast::study::run_simulation(sc);
  ASSERT_TRUE(res.summary.simulation.equilibrium);
  for (const auto& w : res.summary.warnings) ADD_FAILURE() << w;
  ASSERT_EQ(res.record.position.size(), 3u);
  EXPECT_NEAR(res.record.position[2], 0.1, 1e-6);
}

// Rated loads (io/scenario_rated.hpp, study::rated_loads): what each line, hawser and fender
// is checked against. A two-segment line (anchor chain of MBL 8 MN, fairlead wire of 5 MN),
// the safety factor 2.0 and the hawser WLL 0.5 set: every allowed load is the closed form
// MBL / SF, WLL × MBL, or the fender's rated reaction (given, or its curve's last point).
const char* const kRated = R"(line_types:
  - {name: chain, diameter: 0.1, mass_per_length: 150.0, EA: 8.0e8, mbl: 8.0e6}
  - {name: wire, diameter: 0.08, mass_per_length: 30.0, EA: 5.0e8, mbl: 5.0e6}
  - {name: rope, diameter: 0.1, mass_per_length: 10.0, EA: 1.0e8}
lines:
  - {name: c1, segments: [{type: chain, length: 300.0, elements: 5}, {type: wire, length: 100.0, elements: 2}]}
  - {name: c2, segments: [{type: rope, length: 300.0, elements: 5}]}
forces:
  - {type: hawser, name: h1, mbl: 2.0e6}
  - {type: hawser, name: h2}
  - {type: fender, name: f1, curve: [[0.0, 0.0], [1.0, 1.0e6], [2.7, 6.0e6]]}
  - {type: fender, name: f2, curve: [[0.0, 0.0], [2.7, 6.0e6]], rated_reaction: 5.0e6}
rated_loads: {line_safety_factor: 2.0, hawser_wll: 0.5}
)";

TEST(RatedLoads, EachItemIsCheckedAgainstItsClosedFormAllowance) {
  const abreast::io::YamlReader y(kRated, "r.yaml");
  const std::vector<abreast::io::RatedSpec> specs = abreast::io::parse_rated_loads(y);
  ASSERT_EQ(specs.size(), 5u);  // c1 fairlead and anchor; c2 (no mbl) and h2 (no mbl) none
  const auto at = [&](std::size_t i, const char* q, const char* item, double rated, double allowed) {
    EXPECT_EQ(specs[i].quantity, q);
    EXPECT_EQ(specs[i].item, item);
    EXPECT_EQ(specs[i].rated, rated) << item;
    EXPECT_EQ(specs[i].allowed, allowed) << item;
  };
  at(0, "fairlead_tension", "c1", 5.0e6, 2.5e6);  // the fairlead segment: wire
  at(1, "anchor_tension", "c1", 8.0e6, 4.0e6);    // the anchor segment: chain
  at(2, "element_force", "h1", 2.0e6, 1.0e6);
  at(3, "element_force", "f1", 6.0e6, 6.0e6);     // the curve's last reaction
  at(4, "element_force", "f2", 5.0e6, 5.0e6);
  // Defaults: API RP 2SK's 1.67 and MEG4's 0.55.
  std::string text = kRated;
  text.erase(text.find("rated_loads:"));
  const auto d = abreast::io::parse_rated_loads(abreast::io::YamlReader(text, "r.yaml"));
  EXPECT_DOUBLE_EQ(d[0].allowed, 5.0e6 / 1.67);
  EXPECT_DOUBLE_EQ(d[2].allowed, 0.55 * 2.0e6);

  // Design load = max(maximum, MPM); utilisation = design / allowed; SF = rated / design.
  std::vector<abreast::io::AnswerRow> stats = {
      {"fairlead_tension", "c1", "", "N", {1.0e6, 1.0e5, 8.0e5, 2.4e6, 2.6e6}, 10, 0.1},  // MPM above the max
      {"anchor_tension", "c1", "", "N", {1.0e6, 1.0e5, 8.0e5, 4.2e6, 1.5e6}, 10, 0.1},    // max above the MPM: fails
      {"element_force", "h1", "", "N", {3.0e5, 1.0e5, 0.0, 9.0e5, std::nan("")}, 0, 0.0},  // no MPM: the max
      {"element_force", "f1", "x", "N", {0, 0, 0, 0, 0}, 0, 0.0}};                         // a component: not matched
  const auto rows = abreast::study::rated_loads(specs, stats);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].design, 2.6e6);
  EXPECT_DOUBLE_EQ(rows[0].utilisation, 2.6e6 / 2.5e6);
  EXPECT_FALSE(rows[0].pass);
  EXPECT_DOUBLE_EQ(rows[0].safety_factor, 5.0e6 / 2.6e6);
  EXPECT_EQ(rows[1].design, 4.2e6);
  EXPECT_FALSE(rows[1].pass);
  EXPECT_EQ(rows[2].design, 9.0e5);
  EXPECT_DOUBLE_EQ(rows[2].utilisation, 0.9);
  EXPECT_TRUE(rows[2].pass);
}

TEST(RatedLoads, BadValuesAreRefusedAtTheirLine) {
  const auto refused = [](const std::string& text) {
    try {
      abreast::io::parse_rated_loads(abreast::io::YamlReader(text, "r.yaml"));
      return std::string("(accepted)");
    } catch (const abreast::InputError& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(refused("rated_loads: {line_safety_factor: 0.9}\n"),
            "r.yaml:1: key 'line_safety_factor' in rated_loads is below 1 (expected a safety factor >= 1 on the breaking load)");
  EXPECT_EQ(refused("rated_loads: {hawser_wll: 1.5}\n"),
            "r.yaml:1: key 'hawser_wll' in rated_loads is outside (0, 1] (expected the working load limit as a fraction of the "
            "MBL, e.g. 0.55)");
  EXPECT_EQ(refused("forces:\n  - {type: fender, name: f, curve: [[0, 0], [1, 1]], rated_reaction: -1.0}\n"),
            "r.yaml:2: key 'rated_reaction' in forces[0] is not positive (expected the fender's rated reaction > 0 N)");
  EXPECT_EQ(refused("rated_loads: {line_safety: 2}\n").rfind("r.yaml:1: unknown key 'line_safety' in rated_loads", 0), 0u);
}

}  // namespace

namespace {

// `mesh: {ship: {...}}` in the frequency case: the form of `abreast mesh ship` clipped at the
// waterline. Asserted: no panel above z = 0 or of zero area (the collapsed stem/keel panels
// are dropped), the draft and breadth of the form, and the displaced volume ∮ z n_z dA (exact
// on flat panels) equal to CB L B T within the generator's own 1e-3 of CB (src/mesh/ship_hull.hpp,
// docs/stability.md) at the default 120 stations x 40 girth panels.
TEST(ShipMesh, WettedHullOfTheFormAtItsDraft) {
  const std::string text = R"(environment: {rho: 1025.0, g: 9.81, depth: 150.0}
bodies:
  - name: lngc
    mesh: {ship: {length: 295.0, beam: 46.4, depth: 26.2, draft: 11.5, block_coefficient: 0.76, bilge_radius: 2.5}}
frequencies: [0.5]
headings_deg: [0]
)";
  const abreast::io::FrequencyCase c = abreast::io::parse_frequency_case(text, "c.yaml");
  ASSERT_EQ(c.bodies.size(), 1u);
  const abreast::mesh::Mesh& m = c.bodies[0].mesh.mesh;
  ASSERT_GT(m.n_panels(), 0);
  double volume = 0.0;
  for (int i = 0; i < m.n_panels(); ++i) {
    const auto& p = m.panel(i);
    EXPECT_GT(p.area, 0.0) << "panel " << i;
    volume += p.centroid.z() * p.normal.z() * p.area;
  }
  const auto [lo, hi] = m.bounds();
  EXPECT_NEAR(hi.z(), 0.0, 1e-9);
  EXPECT_NEAR(lo.z(), -11.5, 1e-9);
  EXPECT_NEAR(hi.y() - lo.y(), 46.4, 1e-9);
  EXPECT_NEAR(volume / (295.0 * 46.4 * 11.5), 0.76, 1e-3);
}

TEST(ShipMesh, BadPanelCountsAreRefused) {
  const std::string text = R"(environment: {rho: 1025.0, g: 9.81, depth: inf}
bodies:
  - name: s
    mesh: {ship: {length: 100.0, beam: 20.0, depth: 10.0, draft: 5.0, block_coefficient: 0.7, stations: 2.5}}
frequencies: [0.5]
headings_deg: [0]
)";
  try {
    (void)abreast::io::parse_frequency_case(text, "c.yaml");
    FAIL() << "accepted";
  } catch (const abreast::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "c.yaml:4: stations = 2.5 in bodies[0].mesh.ship (expected a whole number of panels)");
  }
}

}  // namespace
