// "One source of truth" (issue 13): `abreast solve` on a case whose body says `loading: {file,
// ship, time_h}` (src/io/frequency_case.cpp, stability::mass_properties). Checked:
//  - the mass and centre of gravity written to the results equal the hand computation for a
//    box barge (lightship + one box tank half full, upright: the liquid a block) to 1e-12;
//  - the same case with those values typed in (printed round-trip exact: fmt's shortest form;
//    radii of gyration √(I/m)) gives bit-identical A, B, F (same mesh, same reference point),
//    the same M to 1e-12 (the radii's square root) and C equal except C44, C55, which differ by
//    exactly the documented free-surface term −g ρ_t i_t, −g ρ_t i_l (i_t = l b³/12) to 1e-9;
//  - without a mesh of its own the body is the stability hull clipped at the equilibrium:
//    C33 = ρ g L B and the draft attribute m/(ρ L B) of the box, to 1e-9; at time_h of the
//    transfer the draft includes the cargo received (rate × t × ρ_c);
//  - an own mesh more than 1 % off the condition's draft is warned about;
//  - the clipped LNG carrier hull has the closed hull's hydrostatics (1e-11; measured 8e-14);
//  - `abreast simulate`'s rigid body takes the same mass and inertia (1e-12), a floating body's
//    condition must have its database's mass;
//  - bad input (unknown ship, missing file, time outside the schedule, mass beside loading) is
//    one line with the file, the line and the key, exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "cli/run_command.hpp"
#include "io/dataset.hpp"
#include "io/netcdf_file.hpp"
#include "io/scenario_yaml.hpp"
#include "core/error.hpp"
#include "hydrostatics/hydrostatics.hpp"
#include "mesh/ship_hull.hpp"
#include "stability/hull.hpp"
#include "lng_carrier.hpp"

namespace {

using abreast::test::run_abreast;
using abreast::test::ScratchDir;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::Not;

constexpr double kRho = 1025.0, kG = 9.81, kL = 40.0, kB = 10.0;
constexpr double kLightship = 4.0e5, kTankMass = 470.0 * 16 * 6 * 4 * 0.5;  // 16 × 6 × 4 m tank, half full

const char* kStability = R"(environment: {rho: 1025.0, g: 9.81}
ships:
  - name: barge
    hull: {box: {length: 40.0, beam: 10.0, depth: 6.0}}
    lightship: {mass: 4.0e5, center_of_gravity: [0.0, 0.0, 3.0], radii_of_gyration: [3.5, 11.0, 11.5]}
    tanks:
      - {name: T1, box: {min: [-8, -3, 0.5], max: [8, 3, 4.5]}, density: 470.0, fill: 0.5}
  - name: donor
    hull: {box: {length: 40.0, beam: 10.0, depth: 6.0}}
    lightship: {mass: 4.0e5, center_of_gravity: [0.0, 0.0, 3.0], radii_of_gyration: [3.5, 11.0, 11.5]}
    tanks:
      - {name: D1, box: {min: [-8, -3, 0.5], max: [8, 3, 4.5]}, density: 470.0, fill: 0.9}
transfer: {from: donor, to: barge, rate_m3_per_h: 50.0, density: 470.0, duration_h: 2.0, step_h: 1.0,
           from_tanks: [D1], to_tanks: [T1]}
)";

std::string body_case(const std::string& body) {
  return "environment: {rho: 1025.0, g: 9.81, depth: inf}\nbodies:\n  - name: barge\n" + body +
         "frequencies: [0.6, 1.2]\nheadings_deg: [0, 90]\n";
}

void write(const ScratchDir& d, const std::string& name, const std::string& text) { std::ofstream(d.path / name) << text; }

const std::string kOwnMesh = "    mesh: {box: {length: 40.0, beam: 10.0, draft: 1.2, panel_size: 2.5}}\n";

TEST(LoadingSolve, SameMatricesAsTheTypedValuesAndTheFreeSurfaceTerm) {
  ScratchDir d("loading_solve");
  write(d, "stability.yaml", kStability);
  write(d, "loading.yaml", body_case(kOwnMesh + "    loading: {file: stability.yaml, ship: barge}\n"));
  const auto r = run_abreast("solve loading.yaml -o loading.nc", d.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto a = abreast::io::read_netcdf(d.path / "loading.nc");
  // Hand computation: the liquid is a 16 × 6 × 2 m block centred at z = 1.5 m (upright, level).
  const double m = kLightship + kTankMass;
  const double zg = (kLightship * 3.0 + kTankMass * 1.5) / m;
  ASSERT_EQ(a.body_centers_of_gravity.size(), 1u);
  const Eigen::Vector3d cog = a.body_centers_of_gravity[0];  // body frame: the keel at z = −1.2 m
  EXPECT_NEAR(cog.z(), zg - 1.2, 1e-12 * zg);
  EXPECT_NEAR(cog.x(), 0.0, 1e-12);
  EXPECT_NEAR(a.inertia_matrix(0, 0), m, 1e-12 * m);
  const double Ixx = kLightship * (3.5 * 3.5 + (3.0 - zg) * (3.0 - zg)) + kTankMass * ((36.0 + 4.0) / 12 + (1.5 - zg) * (1.5 - zg));
  EXPECT_NEAR(a.inertia_matrix(3, 3), Ixx, 1e-12 * Ixx);
  {
    abreast::io::NetcdfReader nc(d.path / "loading.nc");
    EXPECT_THAT(nc.text_attribute("barge__loading"), HasSubstr("ship 'barge' of"));
    EXPECT_THAT(nc.text_attribute("barge__loading"), HasSubstr("the mesh is the body's own"));
    EXPECT_NEAR(nc.double_attribute("barge__loading_draft"), m / (kRho * kL * kB), 1e-9);
  }
  // The same body with the values typed in.
  const double rx = std::sqrt(a.inertia_matrix(3, 3) / m), ry = std::sqrt(a.inertia_matrix(4, 4) / m),
               rz = std::sqrt(a.inertia_matrix(5, 5) / m);
  write(d, "typed.yaml",
        body_case(kOwnMesh + fmt::format("    mass: {}\n    center_of_gravity: [{}, {}, {}]\n    radii_of_gyration: [{}, {}, {}]\n",
                                         a.inertia_matrix(0, 0), cog.x(), cog.y(), cog.z(), rx, ry, rz)));
  const auto t = run_abreast("solve typed.yaml -o typed.nc", d.path);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto b = abreast::io::read_netcdf(d.path / "typed.nc");
  ASSERT_EQ(a.added_mass.size(), b.added_mass.size());
  for (std::size_t w = 0; w < a.added_mass.size(); ++w) {
    EXPECT_EQ((a.added_mass[w] - b.added_mass[w]).norm(), 0.0) << w;
    EXPECT_EQ((a.radiation_damping[w] - b.radiation_damping[w]).norm(), 0.0) << w;
    EXPECT_EQ((a.froude_krylov[w] - b.froude_krylov[w]).norm(), 0.0) << w;
    EXPECT_EQ((a.diffraction[w] - b.diffraction[w]).norm(), 0.0) << w;
  }
  EXPECT_LT((a.inertia_matrix - b.inertia_matrix).norm(), 1e-12 * a.inertia_matrix.norm());
  Eigen::MatrixXd dc = a.hydrostatic_stiffness - b.hydrostatic_stiffness;
  const double it = 16.0 * 6 * 6 * 6 / 12, il = 6.0 * 16 * 16 * 16 / 12;  // the tank's free surface, m⁴
  EXPECT_NEAR(dc(3, 3), -kG * 470.0 * it, 1e-9 * kG * 470.0 * it);
  EXPECT_NEAR(dc(4, 4), -kG * 470.0 * il, 1e-9 * kG * 470.0 * il);
  dc(3, 3) = dc(4, 4) = 0;
  EXPECT_EQ(dc.norm(), 0.0) << dc;
}

TEST(LoadingSolve, StabilityHullClippedAtTheEquilibriumAndAlongTheTransfer) {
  ScratchDir d("loading_solve_hull");
  write(d, "stability.yaml", kStability);
  for (const double time : {-1.0, 1.0}) {
    const std::string tk = time < 0 ? "" : fmt::format(", time_h: {}", time);
    write(d, "case.yaml", body_case("    loading: {file: stability.yaml, ship: barge" + tk + "}\n"));
    const auto r = run_abreast("solve case.yaml -o out.nc", d.path);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto a = abreast::io::read_netcdf(d.path / "out.nc");
    const double m = kLightship + kTankMass + (time < 0 ? 0.0 : 50.0 * time * 470.0);
    EXPECT_NEAR(a.inertia_matrix(0, 0), m, 1e-12 * m);
    EXPECT_NEAR(a.hydrostatic_stiffness(2, 2), kRho * kG * kL * kB, 1e-9 * kRho * kG * kL * kB);
    abreast::io::NetcdfReader nc(d.path / "out.nc");
    EXPECT_NEAR(nc.double_attribute("barge__loading_draft"), m / (kRho * kL * kB), 1e-9);
    EXPECT_THAT(nc.text_attribute("barge__loading"), HasSubstr("the stability hull clipped at the equilibrium"));
    if (time > 0) {
      EXPECT_THAT(nc.text_attribute("barge__loading"), HasSubstr("at t = 1 h of its transfer"));
    }
  }
  // An own mesh 25 % deeper than the condition floats: warned.
  write(d, "case.yaml", body_case("    mesh: {box: {length: 40.0, beam: 10.0, draft: 1.5, panel_size: 2.5}}\n"
                                  "    loading: {file: stability.yaml, ship: barge}\n"));
  const auto r = run_abreast("solve case.yaml -o out.nc", d.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("its mesh's draft 1.5 m differs from the draft"));
}

// A generated hull form (`mesh: {ship: ...}`, the reference job's BEM cases) is an own mesh
// too: upright with its keel at its lowest point, z = -draft, so z_G = KG - draft (it was taken
// as draft 0 before, putting G at KG above the waterline). KG of the condition by hand: the
// lightship at 3 m, the half-full upright tank's liquid at 0.5 + 2/2 = 1.5 m; exact.
TEST(LoadingSolve, GeneratedShipHullMeshIsAnOwnMeshWithItsDraft) {
  ScratchDir d("loading_solve_ship_mesh");
  write(d, "stability.yaml", kStability);
  write(d, "case.yaml", body_case("    mesh: {ship: {length: 40.0, beam: 10.0, depth: 6.0, draft: 1.2, block_coefficient: 0.9,"
                                  " stations: 8, girth: 6}}\n    loading: {file: stability.yaml, ship: barge}\n"));
  const auto r = run_abreast("solve case.yaml -o out.nc", d.path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, Not(HasSubstr("its mesh's draft")));  // 1.2 m, the condition's 1.196 m: within 1 %
  abreast::io::NetcdfReader nc(d.path / "out.nc");
  const auto cog = nc.doubles("body_center_of_gravity");
  ASSERT_EQ(cog.size(), 3u);
  const double kg = (kLightship * 3.0 + kTankMass * 1.5) / (kLightship + kTankMass);
  EXPECT_NEAR(cog[2], kg - 1.2, 1e-9);
  EXPECT_THAT(nc.text_attribute("barge__loading"), HasSubstr("the mesh is the body's own (draft 1.2 m, upright)"));
}

TEST(LoadingSolve, BadLoadingKeysAreOneLocatedLine) {
  ScratchDir d("loading_solve_bad");
  write(d, "stability.yaml", kStability);
  const auto error_of = [&](const std::string& loading) {
    write(d, "case.yaml", body_case(kOwnMesh + loading));
    const auto r = run_abreast("solve case.yaml -o out.nc", d.path);
    EXPECT_EQ(r.exit_code, 2) << loading;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    return r.err;
  };
  EXPECT_THAT(error_of("    loading: {file: stability.yaml, ship: lngc}\n"),
              HasSubstr("case.yaml:5: key 'ship' in bodies[0].loading: no ship 'lngc' in"));
  EXPECT_THAT(error_of("    loading: {file: nowhere.yaml, ship: barge}\n"),
              HasSubstr("case.yaml:5: key 'file' in bodies[0].loading: no file"));
  EXPECT_THAT(error_of("    loading: {file: stability.yaml, ship: barge, time_h: 2.5}\n"),
              HasSubstr("case.yaml:5: key 'time_h' in bodies[0].loading is 2.5 h, outside the transfer of"));
  EXPECT_THAT(error_of("    mass: 1.0e5\n    loading: {file: stability.yaml, ship: barge}\n"),
              HasSubstr("case.yaml:5: key 'mass' in bodies[0] with 'loading'"));
  EXPECT_FALSE(std::ifstream(d.path / "out.nc").good()) << "no results file after bad input";
}

// The mesh a body without its own gets: the stability hull at the equilibrium, clipped at z = 0
// (stability::wetted_surface). On the LNG carrier form (295 m, 23,958 triangles) heeled 1.15°
// and trimmed −0.57° the wetted mesh's volume, centre of buoyancy and waterplane area (the
// hydrostatics of `abreast solve`, normals out) equal the closed hull's immersed part to 1e-11
// relative (measured 1e-14 to 8e-14: both integrate the same flat triangles exactly).
TEST(LoadingSolve, ClippedStabilityHullHasTheClosedHullsHydrostatics) {
  const abreast::mesh::ShipForm f = abreast::test::lng_carrier_form();
  namespace st = abreast::stability;
  const st::ClosedHull hull(abreast::mesh::make_ship_hull(f), "lngc");
  const st::Attitude at{9.0, 0.02, -0.01};
  const st::Immersed im = hull.immersed(at);
  abreast::hydrostatics::Options o;
  o.rho = kRho;
  const auto hs = abreast::hydrostatics::compute_hydrostatics(st::wetted_surface(hull, at), o);
  const Eigen::Vector3d B = st::rotation(at) * im.center_of_buoyancy - Eigen::Vector3d(0, 0, at.draft);
  EXPECT_NEAR(hs.volume, im.volume, 1e-11 * im.volume);
  EXPECT_LT((hs.center_of_buoyancy - B).norm(), 1e-11 * f.length);
  EXPECT_NEAR(hs.waterplane.area, im.waterplane_area, 1e-11 * im.waterplane_area);
}

// The same key on a rigid body of `abreast simulate`: mass and inertia tensor from the
// condition (hand values as above, upright: body axes = ship axes, 1e-12); beside `mass` an
// error; on a floating body whose database was computed for another condition (here the
// condition at t = 1 h against the database of t = 0) an error naming both masses.
TEST(LoadingSolve, SimulationBodyTakesMassAndInertia) {
  ScratchDir d("loading_simulate");
  write(d, "stability.yaml", kStability);
  const std::string head = "simulation: {duration: 0.1, time_step: 0.01}\nbodies:\n  - name: barge\n    position: [0, 0, 0]\n";
  write(d, "scenario.yaml", head + "    loading: {file: stability.yaml, ship: barge}\n");
  const abreast::io::Scenario sc = abreast::io::read_scenario((d.path / "scenario.yaml").string());
  const double m = kLightship + kTankMass, zg = (kLightship * 3.0 + kTankMass * 1.5) / m;
  const double Ixx = kLightship * (3.5 * 3.5 + (3.0 - zg) * (3.0 - zg)) + kTankMass * ((36.0 + 4.0) / 12 + (1.5 - zg) * (1.5 - zg));
  const double Iyy = kLightship * (11.0 * 11.0 + (3.0 - zg) * (3.0 - zg)) + kTankMass * ((256.0 + 4.0) / 12 + (1.5 - zg) * (1.5 - zg));
  ASSERT_EQ(sc.model.bodies.size(), 1u);
  EXPECT_NEAR(sc.model.bodies[0].mass, m, 1e-12 * m);
  EXPECT_NEAR(sc.model.bodies[0].inertia(0, 0), Ixx, 1e-12 * Ixx);
  EXPECT_NEAR(sc.model.bodies[0].inertia(1, 1), Iyy, 1e-12 * Iyy);
  write(d, "scenario.yaml", head + "    mass: 1.0\n    loading: {file: stability.yaml, ship: barge}\n");
  try {
    abreast::io::read_scenario((d.path / "scenario.yaml").string());
    FAIL() << "no throw";
  } catch (const abreast::InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("scenario.yaml:5: key 'mass' in bodies[0] with 'loading'"));
  }
  // A database of the condition at t = 0, a body asking for t = 1 h.
  write(d, "loading.yaml", body_case(kOwnMesh + "    loading: {file: stability.yaml, ship: barge}\n"));
  ASSERT_EQ(run_abreast("solve loading.yaml -o db.nc", d.path).exit_code, 0);
  write(d, "scenario.yaml", "simulation: {duration: 0.1, time_step: 0.01}\nhydrodynamics: {database: db.nc}\nbodies:\n"
                            "  - name: barge\n    hydrodynamic_body: barge\n"
                            "    loading: {file: stability.yaml, ship: barge, time_h: 1.0}\n");
  try {
    abreast::io::read_scenario((d.path / "scenario.yaml").string());
    FAIL() << "no throw";
  } catch (const abreast::InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("scenario.yaml:6: the loading condition of bodies[0].loading has 513740 kg, "
                                                 "the database's body 490240 kg"));
  }
}

}  // namespace
