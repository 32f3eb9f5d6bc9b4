// Force elements behind the mbd::Force interface (mbd/force.hpp): an element type defined
// outside the engine (here, in this test) runs through Model::elements with its own state;
// the registry of scenario types; the energy/power budget (conservation with conservative
// elements only, ∫ P_nc dt = ΔE with damping, P_c = −dV/dt) and its NetCDF output; the
// body-frame anchor keys.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>
#include <netcdf.h>

#include "core/error.hpp"
#include "io/force_yaml.hpp"
#include "io/scenario_yaml.hpp"
#include "io/simulation_output.hpp"
#include "mbd/linear_force.hpp"
#include "mbd/simulator.hpp"

namespace mbd = abreast::mbd;
using mbd::Vec3;

namespace {

// A viscous drag F = −c v on the COG of one body, defined here and nowhere in the engine; its
// own state is the work it has done, advanced after every step (W += P h).
class TestDrag : public mbd::Force {
 public:
  TestDrag(int body, double c) : Force("drag", {body}), body_(body), c_(c) {}
  std::unique_ptr<Force> clone() const override { return std::make_unique<TestDrag>(*this); }
  std::string type() const override { return "test_drag"; }
  void add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& f) override {
    const Vec3 F = -c_ * s.velocity(body_);
    magnitude_ = F.norm();
    f.add_force_at(body_, F, s.pose(body_).c);
  }
  double non_conservative_power(const mbd::ForceState& s) const override {
    return -c_ * s.velocity(body_).squaredNorm();
  }
  void advance(const mbd::ForceState& s, double h) override {
    work += non_conservative_power(s) * h;
    ++steps;
  }
  double work = 0.0;
  int steps = 0;

 private:
  int body_;
  double c_;
};

mbd::Model free_body(double mass) {
  mbd::Model m;
  m.gravity = Vec3::Zero();
  mbd::Body b;
  b.name = "b";
  b.mass = mass;
  b.velocity = Vec3(1.0, -2.0, 0.5);
  m.bodies.push_back(b);
  return m;
}

}  // namespace

TEST(ForceInterface, ElementDefinedOutsideTheEngineRunsWithItsState) {
  // Semi-implicit Euler on m v̇ = −c v is v_{n+1} = (1 − h c/m) v_n exactly, so the velocity
  // after n steps is (1 − h c/m)^n v_0 to rounding (1e-12 relative over 200 steps).
  const double m = 2.0, c = 3.0, h = 1e-3;
  mbd::Model model = free_body(m);
  model.elements.push_back(std::make_shared<TestDrag>(0, c));
  mbd::StepOptions opt;
  opt.time_step = h;
  mbd::Simulator sim(model, opt);
  ASSERT_EQ(sim.element_count(), 1);
  const Vec3 v0 = sim.state()[0].velocity;
  const int n = 200;
  for (int k = 0; k < n; ++k) sim.step();
  const Vec3 expected = std::pow(1.0 - h * c / m, n) * v0;
  EXPECT_LT((sim.state()[0].velocity - expected).norm(), 1e-12 * v0.norm());
  // The element's own state was advanced once per step. The work it counted uses the
  // velocity after each step, W_n = −c h v_{n+1}², while the kinetic energy changes by
  // ½m(v_{n+1}² − v_n²); with a = h c/m, v_{n+1} = (1 − a) v_n gives, exactly,
  // W = ΔT (1 − a)² / (1 − a/2) (to rounding: 1e-12 relative).
  const auto& drag = dynamic_cast<const TestDrag&>(sim.element(0));
  EXPECT_EQ(drag.steps, n);
  const double a = h * c / m;
  const double dT = 0.5 * m * (sim.state()[0].velocity.squaredNorm() - v0.squaredNorm());
  EXPECT_NEAR(drag.work, dT * (1.0 - a) * (1.0 - a) / (1.0 - 0.5 * a), 1e-12 * std::abs(dT));
  // clone() copies the state; the model's prototype was not touched.
  const auto copy = drag.clone();
  EXPECT_EQ(dynamic_cast<const TestDrag&>(*copy).work, drag.work);
  EXPECT_EQ(dynamic_cast<const TestDrag&>(*model.elements[0]).steps, 0);
}

TEST(ForceInterface, ElementsAreValidatedWithTheModel) {
  mbd::Model model = free_body(1.0);
  model.elements.push_back(std::make_shared<TestDrag>(3, 1.0));  // no body 3
  EXPECT_THROW(mbd::Simulator sim(model), std::invalid_argument);
}

TEST(ForceRegistry, UnknownTypeListsEveryRegisteredType) {
  const std::string text = R"(simulation: {duration: 0.1, time_step: 0.001}
bodies:
  - {name: b, mass: 1.0, inertia: [1, 1, 1], position: [0, 0, 0]}
forces:
  - {type: sprung, body1: ground, point1: [0, 0, 1], body2: b, point2: [0, 0, 0], stiffness: 1}
)";
  std::string expected;
  const auto& types = abreast::io::force_types();
  for (std::size_t k = 0; k < types.size(); ++k)
    expected += (k == 0 ? "" : (k + 1 == types.size() ? " or " : ", ")) + types[k].name;
  try {
    abreast::io::parse_scenario(text, "s.yaml");
    FAIL() << "no error";
  } catch (const abreast::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "s.yaml:5: unknown force type 'sprung' in forces[0] (expected " + expected + ")");
  }
  EXPECT_GE(types.size(), 5u);
}

// Two force elements of one name would be one column in the outputs and one entry of a
// checkpoint's element list: refused at the second, naming it.
TEST(ForceRegistry, DuplicateForceNameIsRefusedAtItsLine) {
  const std::string text = R"(simulation: {duration: 0.1, time_step: 0.001}
bodies:
  - {name: b, mass: 1.0, inertia: [1, 1, 1], position: [0, 0, 0]}
forces:
  - {type: spring, name: s, body1: ground, point1: [0, 0, 1], body2: b, point2: [0, 0, 0], stiffness: 1}
  - {type: spring, name: s, body1: ground, point1: [0, 0, 2], body2: b, point2: [0, 0, 0], stiffness: 1}
)";
  try {
    abreast::io::parse_scenario(text, "s.yaml");
    FAIL() << "no error";
  } catch (const abreast::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "s.yaml:6: force name 's' in forces[1] is taken (expected unique force names)");
  }
}

// --- energy and power ------------------------------------------------------------------

namespace {

abreast::io::Scenario scenario(const std::string& text) { return abreast::io::parse_scenario(text, "budget.yaml"); }

// Two tumbling bodies under gravity on springs, a hawser that goes slack and taut, and a
// fender under body b: only conservative elements, no damping.
const std::string kConservative = R"(simulation: {duration: 4.0, time_step: 0.0005, output_step: 0.01}
bodies:
  - {name: a, mass: 5.0, inertia: [0.4, 0.6, 0.8], position: [0, 0, 2], euler_deg: [10, 20, 30],
     angular_velocity: [0.5, -0.3, 0.8]}
  - {name: b, mass: 3.0, inertia: [0.3, 0.3, 0.5], position: [1.5, 0, 1.8], velocity: [0, 0.5, 0]}
forces:
  - {type: spring, body1: ground, point1: [0, 0, 3.5], body2: a, point2_body: [0.1, 0.05, 0.2], stiffness: 800.0,
     rest_length: 1.2}
  - {type: spring, body1: a, point1: [0.2, 0, 2], body2: b, point2: [1.4, 0, 1.8], stiffness: 500.0}
  - {type: hawser, body1: ground, point1: [3, 0, 2], body2: b, point2: [1.6, 0, 1.8],
     curve: [[0, 0], [0.05, 100], [0.2, 1500]], rest_length: 1.35}
  - {type: fender, body1: ground, point1: [0, 0, 1.1], body2: b, point2: [1.5, 0, 1.6],
     curve: [[0, 0], [0.1, 2000], [0.3, 12000]], normal: [0, 0, 1]}
)";

}  // namespace

TEST(EnergyBudget, ConservativeElementsConserveTotalEnergy) {
  // The stepper (no rows here) is semi-implicit Euler, symplectic: the energy does not
  // drift but oscillates about a conserved modified energy by O(h ω) relative, ω the fastest
  // frequency (harmonic oscillator: H̃ = E − ½ h ω² x v, so |E − E0| ≤ h ω E). The fastest
  // modes here are ≈ 30 rad/s (the fender on b: slope up to 5e4 N/m over 3 kg ≈ 130 rad/s
  // while in contact); bound: |E − E0| ≤ h ω_max · E_vib with ω_max = 130 rad/s and E_vib
  // the largest kinetic energy of the run.
  const auto sc = scenario(kConservative);
  mbd::Simulator sim(sc.model, sc.options);
  const double h = sc.options.time_step;
  const double E0 = sim.kinetic_energy() + sim.potential_energy();
  double worst = 0.0, T_max = 0.0, hawser_max = 0.0, fender_max = 0.0;
  const long n = std::lround(sc.duration / h);
  for (long k = 0; k < n; ++k) {
    sim.step();
    worst = std::max(worst, std::abs(sim.kinetic_energy() + sim.potential_energy() - E0));
    T_max = std::max(T_max, sim.kinetic_energy());
    hawser_max = std::max(hawser_max, sim.element_force(2));
    fender_max = std::max(fender_max, sim.element_force(3));
  }
  // The run exercises what it claims: the hawser pulled and the fender pushed.
  EXPECT_GT(hawser_max, 0.0);
  EXPECT_GT(fender_max, 0.0);
  const double bound = h * 130.0 * T_max;
  EXPECT_LT(worst, bound) << "max |E - E0| = " << worst << " J, T_max = " << T_max << " J";
  std::cout << "[ measured ] max |E - E0| = " << worst << " J over " << n << " steps (bound " << bound
            << " J, T_max " << T_max << " J)\n";
}

TEST(EnergyBudget, ConservativePowerIsMinusTheRateOfStoredEnergy) {
  // Each step moves the bodies by h v_{k+1}, so −(V_{k+1} − V_k)/h = −∇V(x_mid)·v_{k+1}
  // (midpoint rule along the step) = P_c(t_{k+1}) − ½ h v·(∇²V) v + O(h²): relative to the
  // element's largest |P_c| the gap is ≈ ½ h ω, ω the element's frequency (the hawser's
  // stiffest segment, 9.3e3 N/m on 3 kg: 56 rad/s, ½ h ω = 1.4 %), plus the few steps that
  // straddle a kink of a curve or a contact switch (left out: the 99th percentile is tested).
  // Tolerance 2 % of max |P_c| per element.
  const auto sc = scenario(kConservative);
  mbd::Simulator sim(sc.model, sc.options);
  const double h = sc.options.time_step;
  const int ne = sim.element_count();
  std::vector<double> V_prev(ne), V_now(ne), P_max(ne, 0.0);
  std::vector<std::vector<double>> err(ne);
  for (int e = 0; e < ne; ++e) V_now[e] = sim.element_potential_energy(e);
  for (long k = 0; k < 8000; ++k) {
    V_prev = V_now;
    sim.step();
    for (int e = 0; e < ne; ++e) {
      V_now[e] = sim.element_potential_energy(e);
      const double P = sim.element_conservative_power(e);
      P_max[e] = std::max(P_max[e], std::abs(P));
      err[e].push_back(std::abs(-(V_now[e] - V_prev[e]) / h - P));
    }
  }
  for (int e = 0; e < ne; ++e) {
    std::sort(err[e].begin(), err[e].end());
    const double p99 = err[e][err[e].size() * 99 / 100];
    EXPECT_GT(P_max[e], 0.0) << e;
    EXPECT_LT(p99, 0.02 * P_max[e]) << "element " << e << ": 99th percentile " << p99 << " W of " << P_max[e];
    std::cout << "[ measured ] element " << e << ": 99th percentile |−ΔV/h − P_c| = " << p99 / P_max[e]
              << " of max |P_c|\n";
  }
}

TEST(EnergyBudget, DampedSpringLosesTheIntegratedPower) {
  // m = 2 kg on a spring-damper to the ground, k = 200 N/m (ω = 10 rad/s), c = 2 N·s/m
  // (ζ = 0.05), started 0.5 m stretched and with a sideways velocity, no gravity: after 3 s
  // ≈ 95 % of E0 is gone. ∫ P_nc dt (trapezoid over every step) must equal E(t) − E0 to
  // the stepper's energy error h ω E0 = 1 % of E0 (EnergyBudget.Conservative...), here
  // stated as 1 % of E0; the loss itself is ~ 95 % of E0.
  const std::string text = R"(simulation: {duration: 3.0, time_step: 0.001, gravity: [0, 0, 0]}
bodies:
  - {name: m, mass: 2.0, inertia: [0.1, 0.1, 0.1], position: [1.0, 0, 0], velocity: [0, 0.5, 0]}
forces:
  - {type: spring, name: sd, body1: ground, point1: [0, 0, 0], body2: m, point2: [1.0, 0, 0], stiffness: 200.0,
     damping: 2.0, rest_length: 0.5}
)";
  const auto sc = scenario(text);
  mbd::Simulator sim(sc.model, sc.options);
  const double h = sc.options.time_step;
  const double E0 = sim.kinetic_energy() + sim.potential_energy();
  double P_prev = sim.element_non_conservative_power(0), W = 0.0, worst = 0.0;
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    const double P = sim.element_non_conservative_power(0);
    EXPECT_LE(P, 0.0);  // −c l̇² never gives energy
    W += 0.5 * (P + P_prev) * h;
    P_prev = P;
    worst = std::max(worst, std::abs(sim.kinetic_energy() + sim.potential_energy() - E0 - W));
  }
  const double lost = E0 - (sim.kinetic_energy() + sim.potential_energy());
  EXPECT_GT(lost, 0.9 * E0);
  EXPECT_LT(worst, 0.01 * E0) << "E0 = " << E0 << " J, lost " << lost << " J";
  std::cout << "[ measured ] E0 = " << E0 << " J, lost " << lost << " J, max |ΔE − ∫P dt| = " << worst << " J\n";
}

TEST(EnergyBudget, WrittenToTheSimulationFile) {
  const auto sc = scenario(kConservative);
  mbd::Simulator sim(sc.model, sc.options);
  abreast::io::SimulationRecord rec(sc.model);
  rec.append(sim);
  for (int k = 0; k < 10; ++k) sim.step();
  rec.append(sim);
  ASSERT_EQ(rec.force_elements.size(), 4u);
  EXPECT_EQ(rec.force_elements[2], "hawser2");
  ASSERT_EQ(rec.element_power_conservative.size(), 8u);
  double sum = 0.0;
  for (int e = 0; e < 4; ++e) sum += rec.element_power_conservative[4 + e];
  EXPECT_EQ(rec.power_conservative[1], sum);
  EXPECT_EQ(rec.element_energy[4 + 1], sim.element_potential_energy(1));
  const auto path = std::filesystem::temp_directory_path() / "abreast_test_budget.nc";
  abreast::io::write_simulation(path, rec, {});
  int id = 0, var = 0, ndims = 0, dims[3];
  ASSERT_EQ(nc_open(path.c_str(), NC_NOWRITE, &id), NC_NOERR);
  for (const char* v : {"element_force", "element_energy", "element_power_conservative", "element_power_non_conservative"}) {
    ASSERT_EQ(nc_inq_varid(id, v, &var), NC_NOERR) << v;
    nc_inq_varndims(id, var, &ndims);
    EXPECT_EQ(ndims, 2) << v;
    nc_inq_vardimid(id, var, dims);
    char name[NC_MAX_NAME + 1];
    nc_inq_dimname(id, dims[1], name);
    EXPECT_STREQ(name, "force_element");
  }
  for (const char* v : {"power_conservative", "power_non_conservative", "force_element"})
    EXPECT_EQ(nc_inq_varid(id, v, &var), NC_NOERR) << v;
  nc_close(id);
  // A record filled by hand with the body histories only (no element budget) is still
  // written, without the budget variables.
  abreast::io::SimulationRecord bare(sc.model);
  bare.time = {0.0};
  bare.position = bare.velocity = bare.angular_velocity = std::vector<double>(6, 0.0);
  bare.orientation = {1, 0, 0, 0, 1, 0, 0, 0};
  bare.kinetic_energy = bare.potential_energy = bare.constraint_violation = {0.0};
  abreast::io::write_simulation(path, bare, {});
  ASSERT_EQ(nc_open(path.c_str(), NC_NOWRITE, &id), NC_NOERR);
  EXPECT_EQ(nc_inq_varid(id, "position", &var), NC_NOERR);
  EXPECT_NE(nc_inq_varid(id, "power_conservative", &var), NC_NOERR);
  nc_close(id);
  std::filesystem::remove(path);
}

// --- the generalized linear element ----------------------------------------------------

namespace {

// One free body (m = 4 kg, I = diag(2, 3, 5) kg·m², no gravity) on a diagonal linear element:
// ω = √(k/m) = 5, 3, 10 rad/s in surge, sway, heave and √(k/I) = 5, 3, 4 rad/s in roll,
// pitch, yaw; started at rest position with small velocities in every DOF.
std::string single_body_linear(const std::string& damping) {
  return R"(simulation: {duration: 20.0, time_step: 0.001, gravity: [0, 0, 0]}
bodies:
  - {name: b, mass: 4.0, inertia: [2.0, 3.0, 5.0], position: [1, 2, -3], velocity: [0.01, 0.01, 0.01],
     angular_velocity: [0.001, 0.001, 0.001]}
forces:
  - type: linear
    name: restoring
    bodies: [b]
    stiffness: [[100, 0, 0, 0, 0, 0], [0, 36, 0, 0, 0, 0], [0, 0, 400, 0, 0, 0],
                [0, 0, 0, 50, 0, 0], [0, 0, 0, 0, 27, 0], [0, 0, 0, 0, 0, 80]]
)" + damping;
}

}  // namespace

TEST(LinearElement, SingleBodyOscillatesAtSqrtKOverM) {
  // Periods from the upward zero crossings of each DOF (linear interpolation) over 20 s.
  // Errors: the stepper's frequency error ω²h²/24 ≤ 4e-6, the crossing interpolation O(h²),
  // the gyroscopic coupling of the rotations O(φ) ≤ 3e-4 rad: tolerance 1e-3 relative.
  const auto sc = scenario(single_body_linear(""));
  ASSERT_EQ(sc.model.elements.size(), 1u);
  EXPECT_EQ(sc.model.elements[0]->type(), "linear");
  mbd::Simulator sim(sc.model, sc.options);
  const double h = sc.options.time_step;
  const Vec3 c0 = sim.state()[0].position;
  const mbd::Mat3 R0 = sim.state()[0].orientation.toRotationMatrix();
  const double omega[6] = {5, 3, 10, 5, 3, 4};
  std::vector<double> first(6, -1.0), last(6, -1.0), prev(6, 0.0);
  std::vector<int> count(6, 0);
  const double E0 = sim.kinetic_energy() + sim.potential_energy();
  double drift = 0.0, worst = 0.0;
  for (int k = 1; k <= 20000; ++k) {
    sim.step();
    const auto& s = sim.state()[0];
    const Vec3 d = s.position - c0, phi = mbd::rotation_vector(s.orientation.toRotationMatrix() * R0.transpose());
    for (int i = 0; i < 6; ++i) {
      const double x = i < 3 ? d[i] : phi[i - 3];
      if (prev[i] < 0.0 && x >= 0.0) {
        const double t = sim.time() - h * x / (x - prev[i]);
        if (count[i]++ == 0) first[i] = t;
        last[i] = t;
      }
      prev[i] = x;
    }
    drift = std::max(drift, std::abs(sim.kinetic_energy() + sim.potential_energy() - E0));
  }
  for (int i = 0; i < 6; ++i) {
    ASSERT_GE(count[i], 5) << i;
    const double period = (last[i] - first[i]) / (count[i] - 1);
    EXPECT_NEAR(period, 2.0 * M_PI / omega[i], 1e-3 * 2.0 * M_PI / omega[i]) << "DOF " << i;
    worst = std::max(worst, std::abs(period * omega[i] / (2.0 * M_PI) - 1.0));
  }
  std::cout << "[ measured ] worst relative period error " << worst << ", energy drift " << drift / E0 << " of E0\n";
  // No damping: V = ½ΔxᵀKΔx plus T is conserved to the stepper's h ω_max = 1 %.
  EXPECT_LT(drift, 0.01 * E0);
}

TEST(LinearElement, DampingLosesTheIntegratedPower) {
  // Diagonal D (ζ ≈ 0.05 in every DOF): ∫ P_nc dt (trapezoid) = E(t) − E0 within the
  // stepper's energy error h ω_max E0 = 1 % of E0, while most of E0 is lost.
  const auto sc = scenario(single_body_linear(
      "    damping: [[2, 0, 0, 0, 0, 0], [0, 1.2, 0, 0, 0, 0], [0, 0, 4, 0, 0, 0],\n"
      "              [0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 0.9, 0], [0, 0, 0, 0, 0, 2]]\n"));
  mbd::Simulator sim(sc.model, sc.options);
  const double h = sc.options.time_step;
  const double E0 = sim.kinetic_energy() + sim.potential_energy();
  double P_prev = sim.element_non_conservative_power(0), W = 0.0, worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    sim.step();
    const double P = sim.element_non_conservative_power(0);
    W += 0.5 * (P + P_prev) * h;
    P_prev = P;
    worst = std::max(worst, std::abs(sim.kinetic_energy() + sim.potential_energy() - E0 - W));
  }
  EXPECT_LT(sim.kinetic_energy() + sim.potential_energy(), 0.2 * E0);
  EXPECT_LT(worst, 0.01 * E0);
  std::cout << "[ measured ] linear, damped: E/E0 = " << (sim.kinetic_energy() + sim.potential_energy()) / E0
            << ", max |ΔE − ∫P dt| = " << worst / E0 << " E0\n";
}

TEST(LinearElement, CouplingMatrixMatchesASpringForSmallMotions) {
  // Two bodies 1 m apart along x on a spring-damper between their COGs (k = 50 N/m,
  // c = 0.4 N·s/m, at rest length), against a linear element with K = k [P −P; −P P],
  // D = c [P −P; −P P], P = e_x e_xᵀ on the translations. Motions ≈ 1e-4 m: the spring's
  // nonlinearity (stretch error dy²/2L, direction error dy/L) is second order, ~1e-4 of the
  // motion; tolerance 1 % of the largest displacement.
  auto make = [](bool linear) {
    mbd::Model m;
    m.gravity = Vec3::Zero();
    mbd::Body a, b;
    a.name = "a";
    a.mass = 2.0;
    a.velocity = Vec3(1e-3, 2e-4, 0.0);
    b.name = "b";
    b.mass = 3.0;
    b.position = Vec3(1.0, 0.0, 0.0);
    b.velocity = Vec3(-5e-4, 0.0, 1e-4);
    b.angular_velocity = Vec3(0.0, 1e-3, 0.0);
    m.bodies = {a, b};
    if (linear) {
      Eigen::MatrixXd P = Eigen::MatrixXd::Zero(12, 12);
      P(0, 0) = P(6, 6) = 1.0;
      P(0, 6) = P(6, 0) = -1.0;
      m.elements.push_back(std::make_shared<mbd::LinearForce>("link", std::vector<int>{0, 1}, 50.0 * P, 0.4 * P));
    } else {
      mbd::ForceElement s;
      s.name = "link";
      s.type = mbd::ForceType::spring;
      s.body1 = 0;
      s.body2 = 1;
      s.point2 = Vec3(1.0, 0.0, 0.0);
      s.stiffness = 50.0;
      s.damping = 0.4;
      m.forces.push_back(s);
    }
    return m;
  };
  mbd::Simulator lin(make(true)), spr(make(false));
  double diff = 0.0, amp = 0.0;
  for (int k = 0; k < 3000; ++k) {
    lin.step();
    spr.step();
    for (int b = 0; b < 2; ++b) {
      diff = std::max(diff, (lin.state()[b].position - spr.state()[b].position).norm());
      amp = std::max(amp, (spr.state()[b].position - make(false).bodies[b].position).norm());
    }
  }
  EXPECT_GT(amp, 1e-4);
  EXPECT_LT(diff, 0.01 * amp) << "max difference " << diff << " m of motions up to " << amp << " m";
  std::cout << "[ measured ] linear vs spring: max difference " << diff << " m, motion " << amp << " m\n";
}

TEST(LinearElement, BadInputNamesKeyAndLine) {
  auto error_of = [](const std::string& text) {
    try {
      abreast::io::parse_scenario(text, "lin.yaml");
    } catch (const abreast::InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string head = R"(simulation: {duration: 1.0, time_step: 0.001}
bodies:
  - {name: b, mass: 4.0, inertia: [2.0, 3.0, 5.0], position: [0, 0, 0]}
forces:
)";
  EXPECT_EQ(error_of(head + "  - {type: linear, bodies: [b], stiffness: [[1, 0, 0, 0, 0, 0]]}\n"),
            "lin.yaml:5: key 'stiffness' in forces[0] has 1 rows (expected 6 rows of 6 (6 per body))");
  EXPECT_EQ(error_of(head + "  - {type: linear, bodies: [ground], stiffness: []}\n"),
            "lin.yaml:5: unknown body 'ground' in key 'bodies' in forces[0] (expected a moving body (the ground has no "
            "DOFs))");
  EXPECT_EQ(error_of(head + "  - {type: linear, bodies: [b], stifness: []}\n").rfind(
                "lin.yaml:5: unknown key 'stifness' in forces[0] (expected one of: name, type, bodies, stiffness, damping)",
                0),
            0u);
}

extern std::atomic<long> g_allocations;
extern std::atomic<bool> g_counting;

TEST(ForceInterface, StepWithLinearAndUserElementsDoesNotAllocate) {
  auto sc = scenario(single_body_linear(""));
  sc.model.elements.push_back(std::make_shared<TestDrag>(0, 0.5));
  mbd::Simulator sim(sc.model, sc.options);
  sim.step();
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 100; ++k) sim.step();
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

// --- body-frame anchors -----------------------------------------------------------------

namespace {

std::string vec(const Vec3& v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "[%.17g, %.17g, %.17g]", v.x(), v.y(), v.z());
  return buf;
}

// A rotated body `a` on a hinge to the ground, a body `b` on a distance joint to it, a
// spring from the ground to b, a constant load on a and a fender on a pushing b; `hinge`,
// `distance`, `spring`, `load` and `fender` are the point keys and values of each (a fender's
// normal is in body1's axes when its point1 is).
std::string anchored(const std::string& hinge, const std::string& distance, const std::string& spring,
                     const std::string& load,
                     const std::string& fender = "point1: [0, 0, -1.3], normal: [0, 0, 1]") {
  return R"(simulation: {duration: 1.0, time_step: 0.001}
bodies:
  - {name: a, mass: 3.0, inertia: [0.3, 0.4, 0.5], position: [0, 0, -1], euler_deg: [20, 30, 40]}
  - {name: b, mass: 2.0, inertia: [0.2, 0.2, 0.2], position: [1, 0, -1.5], euler_deg: [0, 0, 60]}
joints:
  - {type: hinge, )" + hinge + R"(, axis: [0, 1, 0]}
  - {type: distance, body1: a, body2: b, )" + distance + R"(}
forces:
  - {type: spring, body1: ground, point1: [2, 0, 0], body2: b, )" + spring + R"(, stiffness: 50}
  - {type: constant, body: a, )" + load + R"(, force: [0, 5, 0]}
  - {type: fender, body1: a, body2: b, )" + fender + R"(, point2: [1, 0, -1.6], curve: [[0, 0], [1, 100]]}
)";
}

}  // namespace

TEST(BodyFrameAnchors, SameMotionAsTheGlobalPointsTheyStandFor) {
  // Body-axes coordinates p_B = R0ᵀ(x − c0) of the global points x: the same model up to
  // the rounding of that transform (1e-16 m), which 1000 steps of this smooth motion keep
  // below 1e-9 m.
  const Vec3 hinge(0, 0, 0), d1(0.3, 0, -1.2), d2(0.9, 0.1, -1.4), s2(1.1, 0, -1.5), f1(0.1, 0.2, -1);
  const auto global = scenario(anchored("body1: a, body2: ground, point: " + vec(hinge),
                                        "point1: " + vec(d1) + ", point2: " + vec(d2), "point2: " + vec(s2),
                                        "point: " + vec(f1)));
  const auto& A = global.model.bodies[0];
  const auto& B = global.model.bodies[1];
  auto in_a = [&](const Vec3& x) { return vec(A.orientation.conjugate() * (x - A.position)); };
  auto in_b = [&](const Vec3& x) { return vec(B.orientation.conjugate() * (x - B.position)); };
  const auto body1 = scenario(anchored("body1: a, body2: ground, point1_body: " + in_a(hinge),
                                       "point1_body: " + in_a(d1) + ", point2_body: " + in_b(d2),
                                       "point2_body: " + in_b(s2), "point_body: " + in_a(f1),
                                       "point1_body: " + in_a(Vec3(0, 0, -1.3)) + ", normal: " +
                                           vec(A.orientation.conjugate() * Vec3::UnitZ())));
  const auto body2 = scenario(anchored("body1: ground, body2: a, point2_body: " + in_a(hinge),
                                       "point1: " + vec(d1) + ", point2_body: " + in_b(d2), "point2: " + vec(s2),
                                       "point_body: " + in_a(f1)));
  EXPECT_TRUE(body1.model.joints[0].point1_body);
  EXPECT_TRUE(body2.model.joints[0].point2_body);
  EXPECT_TRUE(body1.model.forces[0].point2_body);
  EXPECT_TRUE(body1.model.forces[1].point1_body);
  EXPECT_TRUE(body1.model.forces[2].point1_body);
  mbd::Simulator g(global.model, global.options), s1(body1.model, body1.options), s2s(body2.model, body2.options);
  double moved = 0.0, pushed = 0.0, fender_diff = 0.0;
  for (int k = 0; k < 1000; ++k) {
    g.step();
    s1.step();
    s2s.step();
    pushed = std::max(pushed, g.element_force(2));
    fender_diff = std::max(fender_diff, std::abs(s1.element_force(2) - g.element_force(2)));
  }
  for (int b = 0; b < 2; ++b) {
    moved = std::max(moved, (g.state()[b].position - global.model.bodies[b].position).norm());
    EXPECT_LT((s1.state()[b].position - g.state()[b].position).norm(), 1e-9) << b;
    EXPECT_LT((s2s.state()[b].position - g.state()[b].position).norm(), 1e-9) << b;
    EXPECT_LT((s1.state()[b].orientation.coeffs() - g.state()[b].orientation.coeffs()).norm(), 1e-9) << b;
  }
  EXPECT_GT(moved, 0.05);  // the bodies did move (the comparison is not of two resting states)
  EXPECT_GT(pushed, 1.0);  // and the fender pushed (N)
  EXPECT_LT(fender_diff, 1e-9 * pushed);
}

TEST(BodyFrameAnchors, BothKeysAreAnError) {
  auto error_of = [](const std::string& text) {
    try {
      abreast::io::parse_scenario(text, "anc.yaml");
    } catch (const abreast::InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error_of(anchored("body1: a, body2: ground, point: [0, 0, 0], point2_body: [0, 0, 1]",
                              "point1: [0, 0, -1], point2: [1, 0, -1.5]", "point2: [1, 0, -1.5]", "point: [0, 0, -1]")),
            "anc.yaml:6: joints[0] has both point and point2_body (expected one joint point (global at t = 0, or in one "
            "body's axes))");
  EXPECT_EQ(error_of(anchored("body1: a, body2: ground, point: [0, 0, 0]", "point1: [0, 0, -1], point2: [1, 0, -1.5]",
                              "point2: [1, 0, -1.5], point2_body: [0, 0, 0]", "point: [0, 0, -1]")),
            "anc.yaml:9: forces[0] has both point2 and point2_body (expected one of them (global at t = 0, or in the "
            "body's axes))");
}

// --- model and data apart -----------------------------------------------------------------

TEST(ModelAndData, RestoredDataContinuesBitForBit) {
  // The tumbling bodies of kConservative (springs, hawser, fender) hung from the ground on a
  // distance joint (a row with stabilisation memory), plus a compliant spring row, a linear
  // element and the test's drag with its own state. Run 100 steps, copy the data, run 100
  // more; put the copy back (into the same simulator, and into a fresh one of the same
  // model) and run 100 more: every state, joint load, element force and element state equal
  // bit for bit.
  auto sc = scenario(kConservative);
  mbd::Joint rope;
  rope.name = "rope";
  rope.type = mbd::JointType::distance;
  rope.body1 = mbd::kGround;
  rope.body2 = 0;
  rope.point1 = Vec3(0.0, 0.0, 3.5);
  rope.point2 = Vec3(0.1, 0.0, 2.1);
  sc.model.joints.push_back(rope);
  mbd::ForceElement row;
  row.name = "stiff";
  row.type = mbd::ForceType::spring;
  row.body1 = 0;
  row.body2 = 1;
  row.point1 = Vec3(0.0, 0.1, 2.0);
  row.point2 = Vec3(1.5, 0.1, 1.8);
  row.stiffness = 1e6;
  row.damping = 1e3;
  row.compliant = true;
  sc.model.forces.push_back(row);
  Eigen::MatrixXd K = Eigen::MatrixXd::Identity(6, 6) * 100.0, D = Eigen::MatrixXd::Identity(6, 6) * 10.0;
  sc.model.elements.push_back(std::make_shared<mbd::LinearForce>("lin", std::vector<int>{1}, K, D));
  sc.model.elements.push_back(std::make_shared<TestDrag>(0, 5.0));
  mbd::Simulator sim(sc.model, sc.options);
  for (int k = 0; k < 100; ++k) sim.step();
  const mbd::SimulationData saved = sim.data();
  auto run = [](mbd::Simulator& s) {
    std::vector<double> out;
    for (int k = 0; k < 100; ++k) {
      s.step();
      for (const auto& b : s.state())
        for (const auto* v : {&b.position, &b.velocity, &b.angular_velocity}) out.insert(out.end(), v->data(), v->data() + 3);
      for (int j = 0; j < static_cast<int>(s.model().joints.size()); ++j) {
        const auto load = s.joint_load(j);
        out.insert(out.end(), load.force.data(), load.force.data() + 3);
        out.insert(out.end(), load.moment.data(), load.moment.data() + 3);
      }
      for (int e = 0; e < s.element_count(); ++e) out.push_back(s.element_force(e));
      out.push_back(dynamic_cast<const TestDrag&>(s.element(s.element_count() - 1)).work);
      out.push_back(s.kinetic_energy() + s.potential_energy());
      out.push_back(s.time());
    }
    return out;
  };
  const std::vector<double> first = run(sim);
  sim.set_data(saved);
  EXPECT_EQ(sim.time(), saved.time);
  const std::vector<double> again = run(sim);
  mbd::Simulator fresh(sc.model, sc.options);
  fresh.set_data(saved);
  const std::vector<double> other = run(fresh);
  ASSERT_EQ(first.size(), again.size());
  long differ = 0, differ_fresh = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    differ += first[i] != again[i];
    differ_fresh += first[i] != other[i];
  }
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(differ_fresh, 0);
  // The copy kept its own element state (the drag's work at step 100), untouched by the run.
  EXPECT_EQ(dynamic_cast<const TestDrag&>(*saved.elements[saved.elements.size() - 1]).steps, 100);
  // The run did move (200 steps of a swinging arm are not a resting state).
  const std::size_t per_step = first.size() / 100;
  double change = 0.0;
  for (std::size_t i = 0; i < 2 * 9; ++i) change = std::max(change, std::abs(first[i] - first[99 * per_step + i]));
  EXPECT_GT(change, 1e-3);  // body states (m, m/s, rad/s) changed over the 100 steps
  // Addresses: rigid bodies take 6 DOFs each here, read from the compiled model.
  for (int b = 0; b < 2; ++b) EXPECT_EQ(sim.dof_address(b), 6 * b);
  EXPECT_EQ(sim.dof_count(), 12);
  EXPECT_EQ(sim.row_count(), 2);
}

TEST(ModelAndData, DataOfAnotherModelIsRefused) {
  auto sc = abreast::io::read_scenario(std::string(ABREAST_SOURCE_DIR) + "/examples/loading_arm.yaml");
  mbd::Simulator a(sc.model, sc.options);
  sc.model.forces.pop_back();
  mbd::Simulator b(sc.model, sc.options);
  EXPECT_THROW(b.set_data(a.data()), std::invalid_argument);
}

TEST(ModelAndData, StepStillDoesNotAllocateWithTheDataSaved) {
  auto sc = abreast::io::read_scenario(std::string(ABREAST_SOURCE_DIR) + "/examples/loading_arm.yaml");
  mbd::Simulator sim(sc.model, sc.options);
  sim.step();
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 50; ++k) sim.step();
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}
