// The estimated senses give the controller the motors' encoders with the estimate: what the
// robot's own motors report, which a robot that stops holds.
#include "components/sensing/headless/estimated_senses.hpp"

#include <gtest/gtest.h>

#include "sim/model/tensegrity_model.hpp"
#include "sim/world/placement.hpp"
#include "sim/world/world.hpp"

namespace icosa::components::sensing::headless {
namespace {

TEST(EstimatedSenses, TheEncodersAreTheMotorsRestLengths) {
  const auto model = sim::model::load_model_preset("superball");
  sim::world::WorldSpec spec;
  spec.robots.push_back(sim::world::RobotPlacement{model, sim::geometry::Vec3{0, 0, 0.7},
                                                   sim::world::face_down_orientation(model, 0)});
  sim::world::World world(spec);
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
