// The estimated senses give the controller the motors' encoders with the estimate: what the
// robot's own motors report, which a robot that stops holds.
#include "components/sensing/headless/estimated_senses.hpp"

#include <gtest/gtest.h>

#include "sim/world/world.hpp"
#include "tests/components/sensing/headless/superball_on_a_face.hpp"

namespace icosa::components::sensing::headless {
namespace {

TEST(EstimatedSenses, TheEncodersAreTheMotorsRestLengths) {
  sim::world::World world(superball_on_a_face());
  const auto& model = world.spec().robots[0].model;
  world.set_targets(0, std::vector<double>(24, 0.8));
  const sim::sensors::SensorSpec sensors;
  EstimatedSenses senses(world, sensors, sensors, 1, true);
  for (long step = 0; step < 200; ++step) {
    senses.observe(world, step);
    world.step();
  }
  const auto sensed = senses.sense(sim::world::ControlInstant(world, 0, 200));
  ASSERT_EQ(sensed.rest_lengths_m.size(), 24u);
  for (std::size_t m = 0; m < 24; ++m) {
    EXPECT_EQ(sensed.rest_lengths_m[m], world.rest_lengths_m(0)[m]) << "muscle " << m;
  }
  EXPECT_LT(sensed.rest_lengths_m[0], model.muscles[0].rest_length_m)
      << "the motors have moved toward their 0.8 m targets";
}

}  // namespace
}  // namespace icosa::components::sensing::headless
