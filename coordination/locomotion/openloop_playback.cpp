#include "coordination/locomotion/openloop_playback.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace icosa::locomotion {

long steps_of(const sim::World& world, double time_s) {
  return static_cast<long>(std::llround(time_s / world.spec().step_s));
}

std::vector<TeamOutcome> play_open_loop(sim::World& world,
                                        const std::vector<OpenLoopPlayer>& players, long steps,
                                        const PlaybackHook& hook) {
  const std::size_t robots = world.robot_count();
  if (players.size() != 1 && players.size() != robots) {
    throw std::invalid_argument("open-loop playback: " + std::to_string(players.size()) +
                                " players for " + std::to_string(robots) + " robots");
  }
  const auto player_of = [&](std::size_t r) -> const OpenLoopPlayer& {
    return players.size() == 1 ? players[0] : players[r];
  };
  const long control_every =
      std::max(1L, std::lround(players[0].control_period_s() / world.spec().step_s));
  std::vector<sim::Vec3> start(robots);
  for (std::size_t r = 0; r < robots; ++r) start[r] = world.read(r).centre_of_mass_m;
  if (hook) hook(0);
  for (long i = 0; i < steps; ++i) {
    if (i % control_every == 0) {
      for (std::size_t r = 0; r < robots; ++r) {
        world.set_targets(r, player_of(r).targets_at(i / control_every));
      }
    }
    world.step();
    if (hook) hook(i + 1);
  }
  std::vector<TeamOutcome> out(robots);
  for (std::size_t r = 0; r < robots; ++r) {
    const sim::RobotReading end = world.read(r);
    out[r].distance_m =
        std::hypot(end.centre_of_mass_m.x - start[r].x, end.centre_of_mass_m.y - start[r].y);
    out[r].infeasible = end.infeasible;
    out[r].score_m = end.infeasible ? 0.0 : out[r].distance_m;
  }
  return out;
}

}  // namespace icosa::locomotion
