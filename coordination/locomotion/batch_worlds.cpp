#include "coordination/locomotion/batch_worlds.hpp"

#include <stdexcept>

#include "sim/world/placement.hpp"

namespace icosa::coordination::locomotion {
namespace {

// The world settings of the setup's episodes, without robots.
sim::world::WorldSpec episode_world(const BatchEpisodeSetup& setup) {
  sim::world::WorldSpec spec;
  spec.terrain = setup.terrain;
  spec.step_s = setup.step_s;
  spec.actuation_noise_percent = setup.actuation_noise_percent;
  spec.seed = setup.seed;
  spec.threads = setup.threads;
  spec.robots_collide = false;
  return spec;
}

}  // namespace

sim::world::RobotPlacement learning_placement(const sim::model::TensegrityModel& model,
                                              const sim::world::Terrain& terrain) {
  constexpr double kCentreHeightM = 0.7;
  const sim::geometry::Vec3 up = terrain.normal(0.0, 0.0);
  const auto down =
      sim::world::face_down_orientation(model, sim::world::first_equilateral_face(model));
  // On flat ground the tilt is none at all: keep the face-down turn exactly as it is.
  const bool flat = up.x == 0.0 && up.y == 0.0;
  return sim::world::RobotPlacement{
      model, sim::geometry::Vec3{0.0, 0.0, terrain.height(0.0, 0.0) + kCentreHeightM / up.z},
      flat ? down : sim::world::onto_ground(down, up)};
}

std::unique_ptr<sim::world::World> fresh_hills_world(const BatchEpisodeSetup& setup,
                                                     std::uint64_t terrain_seed,
                                                     std::size_t stream) {
  if (!setup.fresh_hills) throw std::invalid_argument("fresh_hills_world: the setup has no hills");
  sim::world::HillsSpec hills = *setup.fresh_hills;
  hills.seed = terrain_seed;
  sim::world::WorldSpec spec = episode_world(setup);
  spec.terrain = std::make_shared<sim::world::HillsTerrain>(hills);
  spec.threads = 1;
  spec.noise_stream_offset = stream;
  spec.robots.push_back(learning_placement(setup.robot.model, *spec.terrain));
  auto world = std::make_unique<sim::world::World>(std::move(spec));
  world->reset();
  return world;
}

BatchWorlds::BatchWorlds(const BatchEpisodeSetup& setup) : base_(episode_world(setup)) {
  if (setup.batch == 0) throw std::invalid_argument("batch evaluator: batch must be >= 1");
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
