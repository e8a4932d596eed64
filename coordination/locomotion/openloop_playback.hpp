#pragma once

#include <functional>
#include <vector>

#include "coordination/locomotion/openloop_player.hpp"
#include "coordination/locomotion/team_runner.hpp"
#include "sim/world/world.hpp"

// Steps a world while its robots follow open-loop players: the one loop behind the learner's
// episodes, `icosa sim --policy` and the policy analyses, so all of them command the same
// targets at the same steps.
namespace icosa::locomotion {

// Called with the number of steps taken: 0 before the first, then after every step.
using PlaybackHook = std::function<void(long steps_done)>;

// Plays `steps` steps from the world's current state. Robot r follows players[r], or
// players[0] when there is one player for all. At every control instant k (step k times the
// control period's steps) each robot is commanded player.targets_at(k). Returns each
// robot's horizontal centre-of-mass distance from the start and whether it turned
// infeasible (score_m 0 then).
std::vector<TeamOutcome> play_open_loop(sim::World& world,
                                        const std::vector<OpenLoopPlayer>& players, long steps,
                                        const PlaybackHook& hook = {});

// The steps of `time_s` at the world's step (rounded).
long steps_of(const sim::World& world, double time_s);

}  // namespace icosa::locomotion
