#include "coordination/locomotion/flop_roll_playback.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace icosa::locomotion {
FlopRollSensing sensing_of(const sim::RobotReading& reading) {
  const bool leaning = reading.robot_contacts > 0 ||
                       std::any_of(reading.node_on_obstacle.begin(), reading.node_on_obstacle.end(),
                                   [](bool b) { return b; });
  return FlopRollSensing{reading.node_in_contact, reading.orientation, reading.centre_of_mass_m,
                         leaning};
}

void drive_robot(sim::World& world, std::size_t r, FlopRollDriver& driver, std::uint32_t actuated) {
  if (driver.reached()) return;  // stopped: no need to read the world
  const sim::RobotReading now = world.read(r);
  if (const auto targets = driver.update(sensing_of(now), now.time_s)) {
    world.set_targets(r, *targets, actuated);
  }
}

std::vector<FlopRollResult> play_flop_roll(sim::World& world,
                                           const std::vector<FlopRollRobot>& robots, long steps,
                                           double control_period_s, const PlaybackHook& hook) {
  const std::size_t count = world.robot_count();
  if (robots.size() != count) {
    throw std::invalid_argument("flop-and-roll playback: " + std::to_string(robots.size()) +
                                " robots for a world of " + std::to_string(count));
  }
  std::vector<FlopRollDriver> drivers;
  std::vector<sim::Vec3> start(count);
  for (std::size_t r = 0; r < count; ++r) {
    drivers.emplace_back(robots[r].policy);
    drivers.back().set_route(robots[r].route);
    start[r] = world.read(r).centre_of_mass_m;
  }
  const long control_every = std::max(1L, std::lround(control_period_s / world.spec().step_s));
  if (hook) hook(0);
  for (long i = 0; i < steps; ++i) {
    if (i % control_every == 0) {
      for (std::size_t r = 0; r < count; ++r) drive_robot(world, r, drivers[r], robots[r].actuated);
    }
    world.step();
    if (hook) hook(i + 1);
  }
  std::vector<FlopRollResult> out(count);
  for (std::size_t r = 0; r < count; ++r) {
    const sim::RobotReading end = world.read(r);
    const sim::Vec3& goal = robots[r].route.waypoints.back().goal_m;
    FlopRollResult& result = out[r];
    result.start_distance_to_goal_m = horizontal_distance(start[r], goal);
    result.end_distance_to_goal_m = horizontal_distance(end.centre_of_mass_m, goal);
    result.outcome.distance_m = horizontal_distance(start[r], end.centre_of_mass_m);
    result.outcome.infeasible = end.infeasible;
    result.outcome.score_m =
        end.infeasible ? 0.0 : result.start_distance_to_goal_m - result.end_distance_to_goal_m;
    result.reached = drivers[r].reached();
    result.reached_time_s = drivers[r].reached_time_s();
    result.waypoints_passed = drivers[r].waypoints_passed();
    result.faces_entered = drivers[r].controller().faces_entered();
  }
  return out;
}

}  // namespace icosa::locomotion
