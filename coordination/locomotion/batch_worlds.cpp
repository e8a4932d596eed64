#include "coordination/locomotion/batch_worlds.hpp"

#include <stdexcept>

namespace icosa::coordination::locomotion {

BatchWorlds::BatchWorlds(const BatchEpisodeSetup& setup) {
  if (setup.batch == 0) throw std::invalid_argument("batch evaluator: batch must be >= 1");
  base_.terrain = setup.terrain;
  base_.step_s = setup.step_s;
  base_.actuation_noise_percent = setup.actuation_noise_percent;
  base_.seed = setup.seed;
  base_.threads = setup.threads;
  base_.robots_collide = false;
  base_.robots.push_back(setup.robot);
}

sim::world::World& BatchWorlds::reset_world(std::size_t robots, std::size_t first_stream) {
  for (auto& world : worlds_) {
    if (world->robot_count() == robots && world->spec().noise_stream_offset == first_stream) {
      world->reset();
      return *world;
    }
  }
  sim::world::WorldSpec spec = base_;
  spec.noise_stream_offset = first_stream;
  spec.robots.assign(robots, base_.robots.front());
  worlds_.push_back(std::make_unique<sim::world::World>(std::move(spec)));
  worlds_.back()->reset();
  return *worlds_.back();
}

}  // namespace icosa::coordination::locomotion
