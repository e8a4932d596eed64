#pragma once

#include <vector>

#include "coordination/locomotion/openloop/openloop_player.hpp"
#include "coordination/locomotion/team_runner.hpp"
#include "sim/world/episode.hpp"
#include "sim/world/world.hpp"

// Open-loop players in the episode loop (sim/world/episode.hpp): what the learner's episodes,
// the policy analyses and `icosa sim --policy` play, so all of them command the same targets
// at the same steps.
namespace icosa::coordination::locomotion::openloop {

using sim::world::steps_of;
// Called with the number of steps taken: 0 before the first, then after every step.
using PlaybackHook = sim::world::EpisodeHook;

// A robot's open-loop player as the loop's controller: at control instant k it commands
// player.targets_at(k), every muscle (it never reads the robot).
class OpenLoopController : public sim::world::Controller {
 public:
  explicit OpenLoopController(const OpenLoopPlayer& player) : player_(player) {}
  std::optional<sim::world::MotorCommand> control(const sim::world::ControlInstant& now) override;

 private:
  const OpenLoopPlayer& player_;
};

// Plays `steps` steps from the world's current state, a control instant every control period
// of players[0]. Robot r follows players[r], or players[0] when there is one player for all.
// Returns each robot's outcome: its distance from the start, scored (0 if infeasible).
std::vector<TeamOutcome> play_open_loop(sim::world::World& world,
                                        const std::vector<OpenLoopPlayer>& players, long steps,
                                        const PlaybackHook& hook = {});

}  // namespace icosa::coordination::locomotion::openloop
