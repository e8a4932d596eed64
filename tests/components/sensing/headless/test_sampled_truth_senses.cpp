// The truth as late as the sensors: what the controller senses at t is the world's state when
// the end caps last sampled, latency_s before it could arrive.
#include <gtest/gtest.h>

#include <map>

#include "components/sensing/headless/sampled_truth_senses.hpp"
#include "sim/world/world.hpp"
#include "tests/components/sensing/headless/superball_on_a_face.hpp"

namespace icosa::components::sensing::headless {
namespace {

TEST(SampledTruthSenses, TheControllerSensesTheLastSampleThatHasArrived) {
  sim::world::World world(superball_on_a_face());
  ASSERT_NEAR(world.spec().step_s, 0.001, 1e-12);
  SampledTruthSenses senses(world, 100.0, 0.005);  // every 10 steps, due 5 steps later
  std::map<long, double> height_at;                // the centre's height at each step
  EXPECT_TRUE(senses.sense(sim::world::ControlInstant(world, 0, 0)).node_in_contact.empty())
      << "nothing has arrived before the first sample";
  senses.observe(world, 0);
  height_at[0] = world.read(0).centre_of_mass_m.z;
  for (long step = 1; step <= 300; ++step) {
    world.step();
    senses.observe(world, step);
    height_at[step] = world.read(0).centre_of_mass_m.z;
    if (step < 50 || (step % 50 != 0 && step % 50 != 4 && step % 50 != 5)) continue;
    // Samples at steps 0, 10, 20, ...: at step 50 the newest arrived is step 40's (step 50's
    // is due at 55), still at 54, and at 55 step 50's.
    const long sampled = step % 10 >= 5 ? step - step % 10 : step - step % 10 - 10;
    const auto sensed = senses.sense(sim::world::ControlInstant(world, 0, step));
    EXPECT_DOUBLE_EQ(sensed.position_m.z, height_at.at(sampled)) << "step " << step;
  }
}

}  // namespace
}  // namespace icosa::components::sensing::headless
