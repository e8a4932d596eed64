#pragma once

#include <memory>
#include <vector>

#include "coordination/coevolution/coevolution.hpp"
#include "coordination/locomotion/batch_world_scorer.hpp"
#include "sim/world/world.hpp"

// Scores teams of open-loop signals (dissertation chapter 4) on the Simbody world: agent m's
// genome is muscle m's n preferred rest lengths (one PeriodicSignal per muscle), and a team's
// score is the horizontal distance its robot's centre of mass moves in one episode, 0 when
// the episode turns infeasible (a muscle over its limit while fully let out). Teams are
// batched: one world holds a robot per team, all at the same start and not colliding
// (WorldSpec::robots_collide false), stepped on `threads` threads, so a generation uses the
// world's multi-robot speed; each robot moves exactly as it would alone, bit for bit.
namespace icosa::coordination::locomotion::openloop {

struct OpenLoopSetup : BatchEpisodeSetup {
  double period_s = 4.0;
};

// The local backend: the threads of this process.
class OpenLoopEvaluator final : public BatchWorldScorer<OpenLoopSetup> {
 public:
  explicit OpenLoopEvaluator(OpenLoopSetup setup);

 protected:
  std::vector<TeamOutcome> play_teams(sim::world::World& world,
                                      const TeamGenomes& genomes) override;
};

}  // namespace icosa::coordination::locomotion::openloop
