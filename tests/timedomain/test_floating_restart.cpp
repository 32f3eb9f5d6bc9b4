// A floating-body run resumed from a copy of its SimulationData (Simulator::data / set_data:
// the force elements are cloned with their state) continues bit for bit as the unbroken run
// (issue 11, "Long runs"): the single barge in a regular wave, released with a heave
// velocity, both radiation methods; 300 steps, the copy put back after 150. Compared: every
// body's position, orientation and velocities, and every element's body forces, exactly.
// (RadiationForce's copy constructor dropped its v_{k−1}; a resumed run then read an empty
// vector: a segmentation fault, before the fix.)
#include <gtest/gtest.h>

#include <string>

#include "timedomain/floating_support.hpp"

namespace {

void resume(const std::string& radiation) {
  const auto sc = abreast::io::parse_scenario(
      abreast::test::floating_scenario("td_barge.nc", {"barge"}, radiation, 0.005, 1.5,
                                       "waves: {type: regular, amplitude: 0.001, omega: 5.8, heading_deg: 45, ramp: 0.5}\n",
                                       {"velocity: [0, 0, 0.01]"}),
      "restart.yaml");
  abreast::mbd::Simulator unbroken(sc.model, sc.options), resumed(sc.model, sc.options);
  for (int k = 0; k < 150; ++k) unbroken.step(), resumed.step();
  const abreast::mbd::SimulationData snapshot = resumed.data();
  resumed.set_data(snapshot);
  for (int k = 0; k < 150; ++k) unbroken.step(), resumed.step();
  const auto& a = unbroken.state()[0];
  const auto& b = resumed.state()[0];
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.position[i], b.position[i]);
    EXPECT_EQ(a.velocity[i], b.velocity[i]);
    EXPECT_EQ(a.angular_velocity[i], b.angular_velocity[i]);
  }
  EXPECT_EQ(a.orientation.coeffs(), b.orientation.coeffs());
  ASSERT_EQ(unbroken.element_count(), resumed.element_count());
  Eigen::VectorXd fa(6), fb(6);
  for (int f = 0; f < unbroken.element_count(); ++f) {
    if (!unbroken.element_body_forces(f, fa)) continue;
    ASSERT_TRUE(resumed.element_body_forces(f, fb));
    EXPECT_EQ(fa, fb) << unbroken.element(f).name();
  }
}

TEST(FloatingRestart, ResumedRunContinuesBitForBitWithConvolution) { resume("convolution"); }
TEST(FloatingRestart, ResumedRunContinuesBitForBitWithStateSpace) { resume("state_space"); }

}  // namespace
