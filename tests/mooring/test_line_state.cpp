// A line's state in the engine's data (issue 12 with the time-domain issue's checkpoints): a
// run saved to doubles (mbd::save_data) and read into a fresh simulator of the same model
// continues bit for bit, nodes, contacts and tensions included; copying SimulationData copies
// the line; the lines run concurrently (StepOptions::concurrent_elements) give the serial run
// bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <omp.h>

#include "line_support.hpp"

namespace abreast::mooring {
namespace {

LineSpec moored_chain() {
  LineType t = test::uniform_type(115.0, 4.9e8, 0.0, 0.137);
  t.Cd = 1.33;
  t.Ca = 1.0;
  LineSpec s;
  s.name = "chain";
  s.segments = {{t, 420.0, 12}};
  s.anchor = Vec3(-400.0, 0.0, -50.0);
  s.fairlead.body = 0;
  s.fairlead.point = Vec3(0.0, 0.0, -5.0);
  s.seabed.point = Vec3(0.0, 0.0, -50.0);
  s.seabed.friction = 0.5;
  return s;
}

mbd::Model buoy() {
  mbd::Model m;
  mbd::Body b;
  b.name = "buoy";
  b.mass = 5e4;
  b.inertia = Eigen::Matrix3d::Identity() * 1e5;
  b.position = Vec3(0.0, 0.0, -5.0);
  b.velocity = Vec3(1.0, 0.3, 0.0);  // set moving, so that the line and its contacts change
  m.bodies.push_back(b);
  return m;
}

TEST(LineState, SavedRunContinuesBitForBit) {
  mbd::Model model = buoy();
  model.gravity = Vec3::Zero();  // the buoy floats: only the line pulls it
  const LineSpec s = moored_chain();
  auto make = [&] {
    mbd::Model m = model;
    m.elements.push_back(std::make_shared<MooringLine>(s));
    mbd::StepOptions o;
    o.time_step = 0.05;
    return mbd::Simulator(m, o);
  };
  mbd::Simulator a = make();
  for (int k = 0; k < 100; ++k) a.step();
  const std::vector<double> flat = mbd::save_data(a.data());
  mbd::Simulator b = make();
  mbd::SimulationData d = b.data();
  mbd::load_data(flat, d);
  b.set_data(d);
  for (int k = 0; k < 100; ++k) {
    a.step();
    b.step();
  }
  const MooringLine& la = test::line_of(a);
  const MooringLine& lb = test::line_of(b);
  EXPECT_EQ(la.coordinates(), lb.coordinates());
  EXPECT_EQ(la.velocities(), lb.velocities());
  EXPECT_EQ(la.fairlead_tension(), lb.fairlead_tension());
  EXPECT_EQ(a.state()[0].position, b.state()[0].position);
  EXPECT_GT(la.fairlead_tension(), 0.0);
}

// StepOptions::concurrent_elements runs the lines (Force::self_contained) as an OpenMP loop:
// each line's step reads the bodies' state and writes only its own data, so the run is bit for
// bit the serial one (two threads forced here, whatever OMP_NUM_THREADS says).
TEST(LineState, ConcurrentLinesAreBitForBitTheSerialRun) {
  mbd::Model model = buoy();
  model.gravity = Vec3::Zero();
  for (int l = 0; l < 4; ++l) {  // four chains 90° apart, the buoy pulled off-centre
    LineSpec s = moored_chain();
    s.name = "chain" + std::to_string(l);
    const double a = 0.5 * 3.141592653589793 * l;
    s.anchor = Vec3(-400.0 * std::cos(a), -400.0 * std::sin(a), -50.0);
    model.elements.push_back(std::make_shared<MooringLine>(s));
  }
  auto run = [&](bool concurrent) {
    mbd::StepOptions o;
    o.time_step = 0.05;
    o.concurrent_elements = concurrent;
    mbd::Simulator sim(model, o);
    for (int k = 0; k < 200; ++k) sim.step();
    return sim.data();
  };
  const auto line = [](const mbd::SimulationData& d, int l) -> const MooringLine& {
    return dynamic_cast<const MooringLine&>(*d.elements[static_cast<std::size_t>(l)]);
  };
  const int threads = omp_get_max_threads();
  omp_set_num_threads(2);
  const mbd::SimulationData a = run(false), b = run(true);
  omp_set_num_threads(threads);
  for (int l = 0; l < 4; ++l) {
    EXPECT_EQ(line(a, l).coordinates(), line(b, l).coordinates()) << l;
    EXPECT_EQ(line(a, l).fairlead_tension(), line(b, l).fairlead_tension()) << l;
    EXPECT_GT(line(a, l).fairlead_tension(), 0.0) << l;
  }
  EXPECT_EQ(a.bodies[0].position, b.bodies[0].position);
  EXPECT_EQ(a.bodies[0].velocity, b.bodies[0].velocity);
  EXPECT_GT((a.bodies[0].position - Vec3(0.0, 0.0, -5.0)).norm(), 1.0);  // the buoy moved: the lines changed
}

TEST(LineState, CopiedDataIsASnapshot) {
  mbd::Model model = buoy();
  model.gravity = Vec3::Zero();
  model.elements.push_back(std::make_shared<MooringLine>(moored_chain()));
  mbd::StepOptions o;
  o.time_step = 0.05;
  mbd::Simulator sim(model, o);
  for (int k = 0; k < 50; ++k) sim.step();
  const mbd::SimulationData snapshot = sim.data();
  const Eigen::VectorXd q50 = test::line_of(sim).coordinates();
  for (int k = 0; k < 50; ++k) sim.step();
  EXPECT_NE(test::line_of(sim).coordinates(), q50);
  sim.set_data(snapshot);
  EXPECT_EQ(test::line_of(sim).coordinates(), q50);
}

}  // namespace
}  // namespace abreast::mooring
