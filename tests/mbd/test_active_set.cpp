// The active set of one-sided rows (src/mbd/simulator.cpp): a plate on legs — one-sided
// point_on_plane rows on the floor at random places under it — with a random eccentric load.
// The discrete problem is an LCP: every leg either pushes (λ ≥ 0) with its row satisfied, or is
// released and its row's own equation, given the others' pushes, asks for no push (it would
// not sink). Releasing the rows whose λ is negative all at once can drop a leg the plate needs;
// re-activating it is what keeps the plate from sinking through there. Checked on 40 random
// tables after 200 steps (settled): no leg penetrates by more than the stabilisation leaves
// (kPenetration), no multiplier pulls, the active set converged at every step.
#include <gtest/gtest.h>

#include <random>

#include "mbd/simulator.hpp"

namespace mbd = abreast::mbd;
using mbd::Vec3;

namespace {

constexpr double kPenetration = 1e-6;  // m: a settled contact's |g| is O(h² g)·1e-3 here, far below

TEST(ActiveSet, ReleasedLegsThatAreNeededComeBack) {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int reactivated_cases = 0;
  for (int table = 0; table < 40; ++table) {
    mbd::Model m;
    mbd::Body plate;
    plate.name = "plate";
    plate.mass = 100.0;
    plate.inertia = Vec3(50.0, 80.0, 120.0).asDiagonal();
    plate.position = Vec3(0, 0, 0.1);
    m.bodies.push_back(plate);
    const int legs = 5 + table % 4;
    for (int l = 0; l < legs; ++l) {
      mbd::Joint j;
      j.name = "leg" + std::to_string(l);
      j.type = mbd::JointType::point_on_plane;
      j.body1 = mbd::kGround;
      j.body2 = 0;
      j.point1 = Vec3::Zero();
      j.point2 = Vec3(1.5 * u(rng), 1.0 * u(rng), 0.0);  // on the plate's underside, at the floor
      j.axis = Vec3::UnitZ();
      j.unilateral = true;
      m.joints.push_back(j);
    }
    mbd::ForceElement load;
    load.name = "load";
    load.type = mbd::ForceType::constant;
    load.body1 = 0;
    load.point1 = Vec3(1.4 * u(rng), 0.9 * u(rng), 0.1);
    load.force = Vec3(0, 0, -2000.0 * (1.0 + u(rng)));
    m.forces.push_back(load);
    mbd::StepOptions o;
    o.time_step = 1e-3;
    mbd::Simulator sim(m, o);
    int max_passes = 0;
    for (int k = 0; k < 200; ++k) {
      sim.step();
      max_passes = std::max(max_passes, sim.active_set_passes());
    }
    if (max_passes > 2) ++reactivated_cases;
    EXPECT_EQ(sim.active_set_failures(), 0) << "table " << table;
    EXPECT_LE(sim.constraint_violation(), kPenetration) << "table " << table << ": a leg sinks";
    for (int l = 0; l < legs; ++l) EXPECT_GE(sim.row_multiplier(l, 0), 0.0) << "table " << table << " leg " << l;
  }
  std::printf("tables needing more than one release pass: %d of 40\n", reactivated_cases);
}

}  // namespace
