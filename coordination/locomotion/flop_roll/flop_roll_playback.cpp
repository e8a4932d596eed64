#include "coordination/locomotion/flop_roll/flop_roll_playback.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace icosa::coordination::locomotion::flop_roll {
namespace {

FlopRollResult result_of(const TeamOutcome& outcome, const FlopRollPlayer& player) {
  const FlopRollDriver& driver = player.driver();
  FlopRollResult result;
  result.outcome = outcome;
  result.start_distance_to_goal_m = outcome.start_distance_to_goal_m;
  result.end_distance_to_goal_m = outcome.end_distance_to_goal_m;
  result.reached = driver.reached();
  result.reached_time_s = driver.reached_time_s();
  result.waypoints_passed = driver.waypoints_passed();
  result.faces_entered = driver.controller().faces_entered();
  result.motor_work_j = player.motor_work_j();
  return result;
}

}  // namespace

FlopRollSensing sensing_of(const sim::world::RobotReading& reading) {
  FlopRollSensing out{reading.node_in_contact,
                      reading.orientation,
                      reading.centre_of_mass_m,
                      is_leaning(reading.node_on_obstacle, reading.robot_contacts),
                      {}};
  for (const auto& muscle : reading.muscles) out.rest_lengths_m.push_back(muscle.rest_length_m);
  return out;
}

FlopRollPlayer::FlopRollPlayer(const FlopRollRobot& robot)
    : driver_(robot.policy), actuated_(robot.actuated), senses_(robot.senses) {
  driver_.set_route(robot.route);
}

std::optional<sim::world::MotorCommand> FlopRollPlayer::control(
    const sim::world::ControlInstant& now) {
  if (driver_.reached()) return std::nullopt;  // stopped: no need to read the world
  const sim::world::RobotReading& reading = now.reading();
  motor_work_.observe(reading);
  auto targets = driver_.update(senses_ ? senses_->sense(now) : sensing_of(reading), now.time_s());
  if (!targets) return std::nullopt;
  return sim::world::MotorCommand{std::move(*targets), actuated_};
}

std::optional<sim::geometry::Vec3> FlopRollPlayer::goal_m() const {
  return driver_.route().waypoints.back().goal_m;
}

std::vector<FlopRollResult> play_flop_roll(sim::world::World& world,
                                           const std::vector<FlopRollRobot>& robots, long steps,
                                           double control_period_s,
                                           const openloop::PlaybackHook& hook) {
  const std::size_t count = world.robot_count();
  if (robots.size() != count) {
    throw std::invalid_argument("flop-and-roll playback: " + std::to_string(robots.size()) +
                                " robots for a world of " + std::to_string(count));
  }
  std::vector<FlopRollPlayer> players(robots.begin(), robots.end());
  std::vector<sim::world::Controller*> controllers;
  for (FlopRollPlayer& player : players) controllers.push_back(&player);
  const sim::world::EpisodeSpec spec{steps, sim::world::control_steps(world, control_period_s)};
  const auto outcomes = sim::world::run_episode(world, controllers, spec, hook);
  std::vector<FlopRollResult> out;
  for (std::size_t r = 0; r < count; ++r) out.push_back(result_of(outcomes[r], players[r]));
  return out;
}

}  // namespace icosa::coordination::locomotion::flop_roll
