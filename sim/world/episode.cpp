#include "sim/world/episode.hpp"

#include <atomic>
#include <cmath>
#include <thread>

namespace icosa::sim {
namespace {

double horizontal_distance(const Vec3& a, const Vec3& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace

EpisodeResult run_episode(World& world, const Controller& controller, const EpisodeSpec& spec) {
  world.reset();
  EpisodeResult result;
  const double dt = world.spec().step_s;
  const auto steps = static_cast<long>(std::llround(spec.duration_s / dt));
  const auto control_every =
      std::max(1L, static_cast<long>(std::llround(spec.control_period_s / dt)));
  const auto record_every =
      std::max(1L, static_cast<long>(std::llround(spec.trajectory_period_s / dt)));
  const Vec3 start = world.read(0).centre_of_mass_m;
  std::vector<double> targets(world.spec().robots[0].model.muscles.size(), 0.0);
  for (long i = 0; i <= steps; ++i) {
    const bool control = i % control_every == 0;
    const bool record = i % record_every == 0 || i == steps;
    if (control || record) {
      const RobotReading now = world.read(0);
      if (record) result.trajectory.push_back({now.time_s, now.centre_of_mass_m});
      if (control && i < steps) {
        std::uint32_t mask = 0;
        controller(now, targets, mask);
        world.set_targets(0, targets, mask);
      }
    }
    if (world.any_infeasible()) {
      result.infeasible = true;
      break;
    }
    if (i < steps) world.step();
  }
  result.final_reading = world.read(0);
  const Vec3 end = result.final_reading.centre_of_mass_m;
  result.distance_m = horizontal_distance(start, end);
  if (spec.goal_m) {
    result.distance_toward_goal_m =
        horizontal_distance(start, *spec.goal_m) - horizontal_distance(end, *spec.goal_m);
  }
  result.end_time_s = result.final_reading.time_s;
  if (!result.infeasible)
    result.score_m = spec.goal_m ? result.distance_toward_goal_m : result.distance_m;
  return result;
}

std::vector<EpisodeResult> run_episodes(const WorldSpec& world_spec,
                                        const std::vector<Controller>& controllers,
                                        const EpisodeSpec& spec, unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(controllers.size()));
  std::vector<EpisodeResult> results(controllers.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    World world(world_spec);  // one System per thread: Simbody states are not shared
    for (std::size_t i = next++; i < controllers.size(); i = next++) {
      results[i] = run_episode(world, controllers[i], spec);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  if (!controllers.empty()) worker();
  for (auto& thread : pool) thread.join();
  return results;
}

}  // namespace icosa::sim
