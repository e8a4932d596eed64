#pragma once

#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

#include "coordination/coevolution/coevolution.hpp"
#include "sim/world/episode.hpp"

// Where a learner's teams are scored: the threads of this process (OpenLoopEvaluator) or
// MPI ranks (MpiTeamRunner). Every backend gives each team the identical outcome, so the
// same seed gives the same learning curve on any of them.
namespace icosa::coordination::locomotion {

// genomes[t][m]: agent (muscle) m's genome in team t.
using TeamGenomes = std::vector<std::vector<const coevolution::Genome*>>;

// What a team's episode gave: its robot's outcome in the episode loop (score_m is what the
// learner gets; 0 when infeasible).
using TeamOutcome = sim::world::EpisodeOutcome;

// Scores teams in consecutive batches of at most `batch` (a world's robots; each batch's
// robots draw noise streams 0, 1, ...), `score_batch` scoring one batch; outcomes in order.
std::vector<TeamOutcome> score_in_batches(
    const TeamGenomes& genomes, std::size_t batch,
    const std::function<std::vector<TeamOutcome>(const TeamGenomes&)>& score_batch);

class TeamRunner {
 public:
  virtual ~TeamRunner() = default;

  // One outcome per team, in order; counted.
  std::vector<TeamOutcome> run(const TeamGenomes& genomes);
  // The same as a coevolution::TeamEvaluator (scores only).
  coevolution::TeamEvaluator as_team_evaluator();

  std::size_t episodes() const { return episodes_; }
  std::size_t infeasible_episodes() const { return infeasible_; }
  // Episodes since the last call (and how many of them were infeasible).
  std::pair<std::size_t, std::size_t> take_counts();

 protected:
  virtual std::vector<TeamOutcome> score(const TeamGenomes& genomes) = 0;

 private:
  std::size_t episodes_ = 0, infeasible_ = 0, counted_episodes_ = 0, counted_infeasible_ = 0;
};

// A local backend that scores a batch of teams as the robots of one world: the open-loop and
// the flop-and-roll evaluators. The MPI backend hands each worker rank a share of a batch.
class BatchScorer : public TeamRunner {
 public:
  // Teams per world.
  virtual std::size_t batch() const = 0;
  // Scores teams as robots first_stream, first_stream + 1, ... of a batch (their noise
  // streams, see sim::world::WorldSpec::noise_stream_offset), uncounted: what an MPI worker runs
  // for its share of a batch. At most batch() teams.
  virtual std::vector<TeamOutcome> score_robots(const TeamGenomes& genomes,
                                                std::size_t first_stream) = 0;

 protected:
  // Batches of batch() teams, each batch's robots on streams 0, 1, ...
  std::vector<TeamOutcome> score(const TeamGenomes& genomes) override;
};

}  // namespace icosa::coordination::locomotion
