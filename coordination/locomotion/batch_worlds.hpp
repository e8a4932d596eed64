#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/world/world.hpp"

// The worlds a batch evaluator scores teams in, one per robot count and first noise stream,
// made on demand and reused (a World is costly to build). Every robot of a world starts at
// the same place and they do not collide (WorldSpec::robots_collide false): the same
// coordinates give each robot the very arithmetic it would get alone (a shifted start rounds
// differently, and a rolling robot's path amplifies the last bit), so a team scores the same
// in any batch, share or rank.
namespace icosa::coordination::locomotion {

// What every batch evaluator's episodes share.
struct BatchEpisodeSetup {
  sim::world::RobotPlacement robot;  // the model and where each robot starts
  std::shared_ptr<const sim::world::Terrain> terrain = std::make_shared<sim::world::FlatTerrain>();
  double episode_s = 60.0;
  double control_period_s = 0.1;
  double step_s = 0.001;
  double actuation_noise_percent = 0.0;
  std::uint64_t seed = 1;
  unsigned threads = 0;    // 0: all cores
  std::size_t batch = 50;  // robots per world
};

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
