#pragma once

#include <memory>
#include <vector>

#include "coordination/coevolution/coevolution.hpp"
#include "sim/world/world.hpp"

// Scores teams of open-loop signals (dissertation chapter 4) on the Simbody world: agent m's
// genome is muscle m's n preferred rest lengths (one PeriodicSignal per muscle), and a team's
// score is the horizontal distance its robot's centre of mass moves in one episode, 0 when
// the episode turns infeasible (a muscle over its limit while fully let out). Teams are
// batched: one world holds a robot per team, all at the same start and not colliding
// (WorldSpec::robots_collide false), stepped on `threads` threads, so a generation uses the
// world's multi-robot speed; each robot moves exactly as it would alone, bit for bit.
namespace icosa::locomotion {

struct OpenLoopSetup {
  sim::RobotPlacement robot;  // the model and where each robot starts (x, y are offsets)
  std::shared_ptr<const sim::Terrain> terrain = std::make_shared<sim::FlatTerrain>();
  double period_s = 4.0;
  double episode_s = 60.0;
  double control_period_s = 0.1;
  double step_s = 0.001;
  double actuation_noise_percent = 0.0;
  std::uint64_t seed = 1;
  unsigned threads = 0;    // 0: all cores
  std::size_t batch = 50;  // robots per world
};

struct TeamOutcome {
  double score_m = 0.0;  // what the learner gets: distance_m, or 0 when infeasible
  double distance_m = 0.0;
  bool infeasible = false;
};

class OpenLoopEvaluator {
 public:
  explicit OpenLoopEvaluator(OpenLoopSetup setup);
  ~OpenLoopEvaluator();

  // One outcome per team, in order. genomes[t][m]: muscle m's preferred lengths in team t.
  std::vector<TeamOutcome> run(const std::vector<std::vector<const coevolution::Genome*>>& genomes);
  // The same as a coevolution::TeamEvaluator (scores only), counting infeasible episodes.
  coevolution::TeamEvaluator as_team_evaluator();

  std::size_t episodes() const { return episodes_; }
  std::size_t infeasible_episodes() const { return infeasible_; }
  // Episodes since the last call (and how many of them were infeasible).
  std::pair<std::size_t, std::size_t> take_counts();

 private:
  std::vector<TeamOutcome> run_batch(
      const std::vector<std::vector<const coevolution::Genome*>>& genomes, std::size_t first,
      std::size_t count);
  sim::World& world_for(std::size_t robots);

  OpenLoopSetup setup_;
  std::vector<std::unique_ptr<sim::World>> worlds_;  // by robot count, built on demand
  std::size_t episodes_ = 0, infeasible_ = 0, counted_episodes_ = 0, counted_infeasible_ = 0;
};

}  // namespace icosa::locomotion
