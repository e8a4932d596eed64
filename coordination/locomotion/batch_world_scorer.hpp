#pragma once

#include <stdexcept>
#include <string>
#include <utility>

#include "coordination/locomotion/batch_worlds.hpp"
#include "coordination/locomotion/team_runner.hpp"

namespace icosa::coordination::locomotion {

// What the local batch evaluators (open loop, flop and roll) share: their setup, its batch
// size, and the reset world of a batch share. A subclass turns genomes into robots and plays
// them in that world (play_teams).
template <class Setup>
class BatchWorldScorer : public BatchScorer {
 public:
  // `name` names the evaluator in errors ("open-loop evaluator").
  BatchWorldScorer(Setup setup, std::string name)
      : setup_(std::move(setup)), worlds_(setup_), name_(std::move(name)) {}

  const Setup& setup() const { return setup_; }
  std::size_t batch() const override { return setup_.batch; }

  // The teams' robots in the reset world of `genomes.size()` teams (at most batch()), their
  // noise streams from first_stream.
  std::vector<TeamOutcome> score_robots(const TeamGenomes& genomes,
                                        std::size_t first_stream) final {
    if (genomes.empty()) return {};
    if (genomes.size() > setup_.batch) {
      throw std::invalid_argument(name_ + ": " + std::to_string(genomes.size()) +
                                  " teams for a batch of " + std::to_string(setup_.batch));
    }
    return play_teams(worlds_.reset_world(genomes.size(), first_stream), genomes);
  }

 protected:
  // Team t's robot is robot t of `world`.
  virtual std::vector<TeamOutcome> play_teams(sim::world::World& world,
                                              const TeamGenomes& genomes) = 0;

  Setup setup_;

 private:
  BatchWorlds worlds_;
  std::string name_;
};

}  // namespace icosa::coordination::locomotion
