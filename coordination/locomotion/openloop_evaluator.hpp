#pragma once

#include <memory>
#include <vector>

#include "coordination/coevolution/coevolution.hpp"
#include "coordination/locomotion/team_runner.hpp"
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

// The local backend: the threads of this process.
class OpenLoopEvaluator final : public TeamRunner {
 public:
  explicit OpenLoopEvaluator(OpenLoopSetup setup);
  ~OpenLoopEvaluator() override;

  const OpenLoopSetup& setup() const { return setup_; }

  // Scores teams as robots first_stream, first_stream + 1, ... of a batch (their noise
  // streams, see sim::WorldSpec::noise_stream_offset), uncounted: what an MPI worker runs
  // for its share of a batch. At most setup().batch teams.
  std::vector<TeamOutcome> score_robots(const TeamGenomes& genomes, std::size_t first_stream);

 protected:
  // Batches of setup().batch teams, each batch's robots on streams 0, 1, ...
  std::vector<TeamOutcome> score(const TeamGenomes& genomes) override;

 private:
  sim::World& world_for(std::size_t robots, std::size_t first_stream);

  OpenLoopSetup setup_;
  std::vector<std::unique_ptr<sim::World>> worlds_;  // by robot count and stream, on demand
};

}  // namespace icosa::locomotion
