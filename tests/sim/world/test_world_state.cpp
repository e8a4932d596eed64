// WorldState: the world's whole mutable state, read, written and copied
// (branching an episode, checkpointing it mid-way), with real Simbody.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "sim/world/reading_json.hpp"
#include "sim/world/world.hpp"
#include "sim/world/world_state.hpp"
#include "tests/sim/world/world_fixtures.hpp"

namespace icosa::sim::world {
namespace {

// Two robots 1.9 m apart (robot 0 is pushed into robot 1 at 2 s), a box
// beside robot 1, actuation noise on: every part of the state is in play.
WorldSpec busy_world(unsigned threads = 1) {
  const model::TensegrityModel model = testing::superball_preset();
  const auto face = face_down_orientation(model, testing::first_equilateral_face(model));
  WorldSpec spec;
  spec.threads = threads;
  spec.actuation_noise_percent = 30.0;
  spec.seed = 3;
  spec.terrain = std::make_shared<CompositeTerrain>(
      std::make_shared<FlatTerrain>(),
      std::vector<Obstacle>{Obstacle::box(3.2, 0.0, 1.0, 3.0, 0.4)});
  spec.robots.push_back(RobotPlacement{model, geometry::Vec3{0.0, 0.0, 0.7}, face});
  spec.robots.push_back(RobotPlacement{model, geometry::Vec3{1.9, 0.0, 0.7}, face});
  return spec;
}

// A controller that changes every robot's targets every 0.1 s, from the
// time and what the robot senses (so a diverged state shows in the targets).
void control(World& world) {
  for (std::size_t r = 0; r < world.robot_count(); ++r) {
    const RobotReading now = world.read(r);
    std::vector<double> targets(now.muscles.size());
    for (std::size_t i = 0; i < targets.size(); ++i) {
      targets[i] = 0.8 + 0.25 * std::sin(1.7 * now.time_s + 0.9 * static_cast<double>(i) +
                                         now.centre_of_mass_m.x);
    }
    world.set_targets(r, targets, (now.time_s > 12.0 ? 0x00FFFF0u : 0xFFFFFFu) >> (r % 2));
  }
}

// Runs `seconds` with the controller every 0.1 s; returns every robot's
// reading at every control instant and at the end, as JSON (every double
// with all its digits: equal text is equal bits).
std::vector<std::string> run(World& world, double seconds) {
  std::vector<std::string> readings;
  const auto steps = static_cast<int>(std::llround(seconds / world.spec().step_s));
  for (int i = 0; i <= steps; ++i) {
    if (i % 100 == 0 || i == steps) {
      for (std::size_t r = 0; r < world.robot_count(); ++r) {
        readings.push_back(to_json(world.read(r)).dump());
      }
    }
    if (i == steps) break;
    if (i % 100 == 0) control(world);
    world.step();
  }
  return readings;
}

void expect_same_runs(const std::vector<std::string>& a, const std::vector<std::string>& b,
                      const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i], b[i]) << what << ": reading " << i << " differs";
  }
}

TEST(WorldState, AnEpisodeBranchedAtTenSecondsContinuesIdenticallyInEveryCopy) {
  World original(busy_world());
  original.schedule_impulse(ScheduledImpulse{0, 2.0, geometry::Vec3{60.0, 0.0, 0.0}});
  const std::vector<std::string> before = run(original, 10.0);
  const WorldState branch = original.save_state();
  ASSERT_EQ(branch.time_s, original.time_s());
  ASSERT_TRUE(std::any_of(before.begin(), before.end(), [](const std::string& reading) {
    return reading.find("\"other_robot_rod_pairs\":0") == std::string::npos;
  })) << "the robots never met: robot-robot contact is left out of the test";

  World copy(busy_world()), threaded_copy(busy_world(2));
  copy.restore_state(branch);
  threaded_copy.restore_state(branch);
  EXPECT_EQ(copy.save_state(), branch);
  EXPECT_EQ(threaded_copy.save_state(), branch);
  for (World* world : {&original, &copy, &threaded_copy}) {
    world->schedule_impulse(ScheduledImpulse{1, 13.5, geometry::Vec3{0.0, -40.0, 10.0}});
  }
  const std::vector<std::string> continued = run(original, 10.0);
  expect_same_runs(continued, run(copy, 10.0), "the copy");
  expect_same_runs(continued, run(threaded_copy, 10.0), "the copy on two threads");
  EXPECT_EQ(copy.save_state(), original.save_state());

  // The continuation used what it should: new noise draws, moving motors.
  const WorldState end = original.save_state();
  EXPECT_NE(end.robots[0].motor_noise, branch.robots[0].motor_noise);
  EXPECT_NE(end.robots[1].rest_lengths_m, branch.robots[1].rest_lengths_m);
  EXPECT_EQ(end.impulses.size(), 2u);
}

TEST(WorldState, ASavedStateRestoredIntoTheSameWorldReplaysItsContinuation) {
  World world(busy_world());
  world.schedule_impulse(ScheduledImpulse{0, 2.0, geometry::Vec3{60.0, 0.0, 0.0}});
  run(world, 5.0);
  const WorldState checkpoint = world.save_state();
  const std::vector<std::string> first = run(world, 3.0);
  const WorldState later = world.save_state();
  ASSERT_FALSE(later == checkpoint);

  world.restore_state(checkpoint);
  EXPECT_EQ(world.time_s(), checkpoint.time_s);
  EXPECT_EQ(world.save_state(), checkpoint);
  expect_same_runs(first, run(world, 3.0), "the replay");
  EXPECT_EQ(world.save_state(), later);
}

TEST(WorldState, ResetRestoresTheInitialState) {
  World world(busy_world());
  const std::vector<std::string> fresh = run(world, 1.0);
  world.disable_muscle(0, 3);
  world.schedule_impulse(ScheduledImpulse{1, 1.5, geometry::Vec3{10.0, 0.0, 0.0}});
  run(world, 1.0);
  world.reset();
  EXPECT_EQ(world.save_state(), world.initial_state());
  EXPECT_EQ(world.time_s(), 0.0);
  expect_same_runs(fresh, run(world, 1.0), "after reset");
}

TEST(WorldState, AccessorsShowTheMotors) {
  World world(busy_world());
  const model::TensegrityModel& model = world.spec().robots[0].model;
  ASSERT_EQ(world.rest_lengths_m(0).size(), model.muscles.size());
  EXPECT_EQ(world.rest_lengths_m(0)[0], model.muscles[0].rest_length_m);
  std::vector<double> targets(model.muscles.size(), 0.7);
  world.set_targets(1, targets);
  EXPECT_EQ(world.targets_m(1), targets);
  world.advance(0.1);
  EXPECT_LT(world.rest_lengths_m(1)[0], model.muscles[0].rest_length_m);
  EXPECT_EQ(world.save_state().robots[1].rest_lengths_m, world.rest_lengths_m(1));
  EXPECT_THROW(world.rest_lengths_m(2), std::out_of_range);
}

void expect_refused(World& world, const WorldState& state, const std::string& names) {
  const WorldState before = world.save_state();
  try {
    world.restore_state(state);
    ADD_FAILURE() << "accepted a state that does not fit (" << names << ")";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(names), std::string::npos) << error.what();
  }
  EXPECT_EQ(world.save_state(), before) << "a refused state changed the world";
}

TEST(WorldState, AStateThatDoesNotFitIsRefusedWithWhatDoesNotFit) {
  World world(busy_world());
  world.advance(0.2);
  WorldSpec lone = busy_world();
  lone.robots.pop_back();
  expect_refused(world, World(lone).save_state(), "robots: 1 in the state, 2 in the world");

  WorldState state = world.save_state();
  state.robots[1].rest_lengths_m.pop_back();
  expect_refused(world, state, "robot 1 muscles (rest lengths): 23 in the state, 24 in the world");

  state = world.save_state();
  state.robots[0].rods.pop_back();
  expect_refused(world, state, "robot 0 rods: 5 in the state, 6 in the world");

  state = world.save_state();
  state.robots[0].friction_anchors.resize(3);
  expect_refused(world, state, "robot 0 contact slots (friction anchors): 3 in the state");

  state = world.save_state();
  state.time_s += 1.0;
  expect_refused(world, state, "is not step 200");

  state = world.save_state();
  state.impulses.push_back(ScheduledImpulse{5, 1.0, geometry::Vec3{}});
  expect_refused(world, state, "an impulse for robot 5 of 2");
}

}  // namespace
}  // namespace icosa::sim::world
