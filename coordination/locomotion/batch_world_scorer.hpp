#pragma once

#include <stdexcept>
#include <string>
#include <utility>

#include "coordination/locomotion/batch_worlds.hpp"
#include "coordination/locomotion/team_runner.hpp"

namespace icosa::locomotion {

// What the local batch evaluators (open loop, flop and roll) share: their setup, its batch
// size, and the reset world of a batch share. A subclass turns genomes into robots and plays
// them in that world (score_robots).
template <class Setup>
class BatchWorldScorer : public BatchScorer {
 public:
  // `name` names the evaluator in errors ("open-loop evaluator").
  BatchWorldScorer(Setup setup, std::string name)
      : setup_(std::move(setup)), worlds_(setup_), name_(std::move(name)) {}

  const Setup& setup() const { return setup_; }
  std::size_t batch() const override { return setup_.batch; }

 protected:
  // The world of `teams` teams (at most batch()), reset, their noise streams from
  // first_stream.
  sim::World& world_for(std::size_t teams, std::size_t first_stream) {
    if (teams > setup_.batch) {
      throw std::invalid_argument(name_ + ": " + std::to_string(teams) + " teams for a batch of " +
                                  std::to_string(setup_.batch));
    }
    return worlds_.reset_world(teams, first_stream);
  }

  Setup setup_;

 private:
  BatchWorlds worlds_;
  std::string name_;
};

}  // namespace icosa::locomotion
