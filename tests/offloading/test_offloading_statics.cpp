// The reference job's calm statics (issue 14, "Done when" 1 without the arms): the coarse
// case examples/offloading/offloading.yaml (FLNG on 8 chains, the LNG carrier held by 4
// pretensioned hawsers against 4 fenders) relaxed to rest in calm water by
// simulation.equilibrium (study/equilibrium.hpp), no wave step taken (duration 0). Asserted:
// - the relaxation converged (no warning) with a static residual below 1e-4 m/s²;
// - every line's fairlead tension at rest equals the elastic catenary's for its settled
//   anchor–fairlead geometry within 0.5 % (the tolerance; the ANCF line of 20
//   elements of 30 m against the closed form: docs/theory_mooring.md measures −0.04 % … 1.5 %
//   depending on the elements on the suspended part);
// - the carrier's sway and yaw balance: nothing else holds it in sway at rest (its
//   hydrostatic restoring has no sway or yaw terms, radiation and damping vanish at rest), so
//   the hawsers' pull equals the fenders' reactions, the remainder bounded by the rest state's
//   residual: |ΣF_y| ≤ 2 m a_res (m + A∞ ≤ 2 m for a ship in sway), |ΣM_z| ≤ 2 I_zz a_res / r_g;
// - the hawsers and fenders carry loads of the size set (pretension 100 kN, preload 40 kN)
//   within 15 %: the carrier settles towards the FLNG, so the hawsers slacken a little.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "io/scenario_yaml.hpp"
#include "mooring/catenary.hpp"
#include "mooring/line.hpp"
#include "study/simulation_study.hpp"

namespace {

using abreast::mbd::Vec3;

TEST(OffloadingStatics, CalmSystemSettlesLinesMatchCatenaryHawsersBalanceFenders) {
  const std::string file = std::string(ABREAST_SOURCE_DIR) + "/examples/offloading/offloading.yaml";
  std::ifstream in(file);
  ASSERT_TRUE(in.good()) << file;
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  const std::string dur = "duration: 600.0";
  ASSERT_NE(text.find(dur), std::string::npos);
  text.replace(text.find(dur), dur.size(), "duration: 0.0");
  const abreast::io::Scenario sc = abreast::io::parse_scenario(text, file);
  ASSERT_TRUE(sc.equilibrium.has_value());
  const abreast::study::SimulationResult res = abreast::study::run_simulation(sc);
  const auto& m = res.summary.simulation;
  for (const auto& w : res.summary.warnings) EXPECT_EQ(w.find("equilibrium"), std::string::npos) << w;
  EXPECT_TRUE(m.equilibrium);
  EXPECT_LT(m.equilibrium_acceleration, 1e-4);
  std::printf("equilibrium: %ld steps, %.1f s, speed %.3g m/s, residual %.3g m/s^2\n", m.equilibrium_steps,
              m.equilibrium_time, m.equilibrium_speed, m.equilibrium_acceleration);
  const abreast::io::SimulationRecord& r = res.record;
  ASSERT_EQ(r.time.size(), 1u);

  // Lines against the elastic catenary of their settled geometry.
  ASSERT_EQ(r.lines.size(), 8u);
  const std::size_t nn = r.node_line.size();
  int line_index = 0;
  for (const auto& e : sc.model.elements) {
    const auto* line = dynamic_cast<const abreast::mooring::MooringLine*>(e.get());
    if (!line) continue;
    const int l = line_index++;
    std::size_t first = nn, last = 0;
    for (std::size_t k = 0; k < nn; ++k)
      if (r.node_line[k] == l) first = std::min(first, k), last = k;
    const Vec3 a(r.node_position[3 * first], r.node_position[3 * first + 1], r.node_position[3 * first + 2]);
    const Vec3 f(r.node_position[3 * last], r.node_position[3 * last + 1], r.node_position[3 * last + 2]);
    const double X = std::hypot(f.x() - a.x(), f.y() - a.y()), Z = f.z() - a.z();
    const auto cat = abreast::mooring::solve_catenary(abreast::mooring::equivalent_catenary(line->spec()), X, Z);
    const double T = r.fairlead_tension[static_cast<std::size_t>(l)];
    std::printf("line %s: T %.1f N, catenary %.1f N (%+.3f %%)\n", r.lines[static_cast<std::size_t>(l)].c_str(), T,
                cat.fairlead_tension, 100.0 * (T / cat.fairlead_tension - 1.0));
    EXPECT_NEAR(T, cat.fairlead_tension, 5e-3 * cat.fairlead_tension) << r.lines[static_cast<std::size_t>(l)];
  }

  // The carrier (body 1): hawsers (forces 0-3) pull, fenders (4-7) push.
  const int carrier = sc.model.body_index("lngc"), flng = sc.model.body_index("flng");
  ASSERT_GE(carrier, 0);
  ASSERT_GE(flng, 0);
  const auto pose = [&](int b, Vec3& c, abreast::mbd::Mat3& R) {
    const std::size_t i = static_cast<std::size_t>(b);
    c = Vec3(r.position[3 * i], r.position[3 * i + 1], r.position[3 * i + 2]);
    R = abreast::mbd::Quat(r.orientation[4 * i], r.orientation[4 * i + 1], r.orientation[4 * i + 2],
                           r.orientation[4 * i + 3])
            .toRotationMatrix();
  };
  Vec3 c1, c2;
  abreast::mbd::Mat3 R1, R2;
  pose(flng, c1, R1);
  pose(carrier, c2, R2);
  const auto& b1 = sc.model.bodies[static_cast<std::size_t>(flng)];
  const auto& b2 = sc.model.bodies[static_cast<std::size_t>(carrier)];
  // Points are global at t = 0 (bodies unrotated then): body axes p - c0.
  const auto now1 = [&](const Vec3& p) { return Vec3(c1 + R1 * (p - b1.position)); };
  const auto now2 = [&](const Vec3& p) { return Vec3(c2 + R2 * (p - b2.position)); };
  Vec3 F = Vec3::Zero(), M = Vec3::Zero();
  double reactions = 0.0;
  for (std::size_t i = 0; i < sc.model.forces.size(); ++i) {
    const auto& fe = sc.model.forces[i];
    const double mag = r.element_force[i];
    if (fe.type == abreast::mbd::ForceType::hawser) {
      const Vec3 x1 = now1(fe.point1), x2 = now2(fe.point2);
      const Vec3 f2 = -mag * (x2 - x1).normalized();
      F += f2;
      M += (x2 - c2).cross(f2);
      EXPECT_NEAR(mag, 1.0e5, 0.15e5) << fe.name;
    } else if (fe.type == abreast::mbd::ForceType::fender) {
      const Vec3 x2 = now2(fe.point2), f2 = mag * (R1 * fe.normal);
      F += f2;
      M += (x2 - c2).cross(f2);
      reactions += mag;
      EXPECT_NEAR(mag, 4.0e4, 0.15 * 4.0e4) << fe.name;
    }
  }
  const double a = m.equilibrium_acceleration;
  const double rg = std::sqrt(b2.inertia(2, 2) / b2.mass);
  std::printf("carrier: sum F_y %.3g N of fender reactions %.4g N; sum M_z %.3g N m; bounds %.3g N, %.3g N m\n",
              F.y(), reactions, M.z(), 2 * b2.mass * a, 2 * b2.inertia(2, 2) * a / rg);
  EXPECT_LE(std::abs(F.y()), 2.0 * b2.mass * a);
  EXPECT_LE(std::abs(M.z()), 2.0 * b2.inertia(2, 2) * a / rg);

  // Gap widths at rest: the 4.5 m gap, narrowed by the fenders' deflection (< 0.1 m here).
  ASSERT_EQ(r.gaps.size(), 3u);
  for (std::size_t g = 0; g < 3; ++g) EXPECT_NEAR(r.gap_width[g], 4.5, 0.1) << r.gaps[g];
}

}  // namespace
