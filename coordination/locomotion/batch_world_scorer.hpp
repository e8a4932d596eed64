#pragma once

#include <stdexcept>
#include <string>
#include <utility>

#include "coordination/experiments/parallel_for.hpp"
#include "coordination/locomotion/batch_worlds.hpp"
#include "coordination/locomotion/team_draws.hpp"
#include "coordination/locomotion/team_runner.hpp"

namespace icosa::coordination::locomotion {

// What the local batch evaluators (open loop, flop and roll) share: their setup, its batch
// size, and the reset world of a batch share. A subclass turns genomes into robots and plays
// them in that world (play_teams). On fresh hills (setup().fresh_hills) each team plays alone
// in a world of its own, the teams on the setup's threads.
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
    if (setup_.fresh_hills) return play_on_fresh_hills(genomes, first_stream);
    return play_teams(worlds_.reset_world(genomes.size(), first_stream), genomes);
  }

 protected:
  // Team t's robot is robot t of `world`.
  virtual std::vector<TeamOutcome> play_teams(sim::world::World& world,
                                              const TeamGenomes& genomes) = 0;

  Setup setup_;

 private:
  std::vector<TeamOutcome> play_on_fresh_hills(const TeamGenomes& genomes,
                                               std::size_t first_stream) {
    std::vector<TeamOutcome> out(genomes.size());
    experiments::parallel_for(genomes.size(), static_cast<int>(setup_.threads), [&](std::size_t t) {
      const auto world =
          fresh_hills_world(setup_, terrain_seed_of(genomes[t], setup_.seed), first_stream + t);
      out[t] = play_teams(*world, TeamGenomes{genomes[t]}).front();
    });
    return out;
  }

  BatchWorlds worlds_;
  std::string name_;
};

}  // namespace icosa::coordination::locomotion
