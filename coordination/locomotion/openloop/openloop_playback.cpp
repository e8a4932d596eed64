#include "coordination/locomotion/openloop/openloop_playback.hpp"

#include <stdexcept>
#include <string>

namespace icosa::coordination::locomotion::openloop {

std::optional<sim::world::MotorCommand> OpenLoopController::control(
    const sim::world::ControlInstant& now) {
  return sim::world::MotorCommand{player_.targets_at(now.index())};
}

std::vector<TeamOutcome> play_open_loop(sim::world::World& world,
                                        const std::vector<OpenLoopPlayer>& players, long steps,
                                        const PlaybackHook& hook) {
  const std::size_t robots = world.robot_count();
  if (players.size() != 1 && players.size() != robots) {
    throw std::invalid_argument("open-loop playback: " + std::to_string(players.size()) +
                                " players for " + std::to_string(robots) + " robots");
  }
  std::vector<OpenLoopController> controllers;
  controllers.reserve(players.size());
  for (const OpenLoopPlayer& player : players) controllers.emplace_back(player);
  std::vector<sim::world::Controller*> of_robot;
  for (std::size_t r = 0; r < robots; ++r) {
    of_robot.push_back(&controllers[players.size() == 1 ? 0 : r]);
  }
  const sim::world::EpisodeSpec spec{
      steps, sim::world::control_steps(world, players[0].control_period_s())};
  return sim::world::run_episode(world, of_robot, spec, hook);
}

}  // namespace icosa::coordination::locomotion::openloop
