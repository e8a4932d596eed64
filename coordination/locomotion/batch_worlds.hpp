#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "sim/world/terrain.hpp"
#include "sim/world/world.hpp"

// The worlds a batch evaluator scores teams in, one per robot count and first noise stream,
// made on demand and reused (a World is costly to build). Every robot of a world starts at
// the same place and they do not collide (WorldSpec::robots_collide false): the same
// coordinates give each robot the very arithmetic it would get alone (a shifted start rounds
// differently, and a rolling robot's path amplifies the last bit), so a team scores the same
// in any batch, share or rank.
namespace icosa::coordination::locomotion {

// Where every episode starts: centre 0.7 m above the ground at the origin (along the ground's
// normal there), on the model's first equilateral face laid against the ground
// (config/worlds/roll_openloop.yaml is the same as a world file).
sim::world::RobotPlacement learning_placement(
    const sim::model::TensegrityModel& model,
    const sim::world::Terrain& terrain = sim::world::FlatTerrain());

// What every batch evaluator's episodes share.
struct BatchEpisodeSetup {
  sim::world::RobotPlacement robot;  // the model and where each robot starts
  std::shared_ptr<const sim::world::Terrain> terrain = std::make_shared<sim::world::FlatTerrain>();
  // Set: every team plays on hills of its own, these settings with a seed the team draws
  // (terrain_seed_of), in a world of its own (`terrain` is then unused).
  std::optional<sim::world::HillsSpec> fresh_hills;
  double episode_s = 60.0;
  double control_period_s = 0.1;
  double step_s = 0.001;
  double actuation_noise_percent = 0.0;
  std::uint64_t seed = 1;
  unsigned threads = 0;    // 0: all cores
  std::size_t batch = 50;  // robots per world
};

// A world of one robot for a team on fresh hills: setup.fresh_hills with `terrain_seed`, the
// robot at learning_placement on them, its noise stream `stream`, one thread, reset.
std::unique_ptr<sim::world::World> fresh_hills_world(const BatchEpisodeSetup& setup,
                                                     std::uint64_t terrain_seed,
                                                     std::size_t stream);

class BatchWorlds {
 public:
  explicit BatchWorlds(const BatchEpisodeSetup& setup);

  // A world of `robots` copies of the robot, their noise streams from `first_stream`, reset.
  sim::world::World& reset_world(std::size_t robots, std::size_t first_stream);

 private:
  sim::world::WorldSpec base_;
  std::vector<std::unique_ptr<sim::world::World>> worlds_;
};

}  // namespace icosa::coordination::locomotion
