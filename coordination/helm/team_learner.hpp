#pragma once

// One episode of a learning team in the rolling-robot POI domain, with the learner plugged in
// (HELM: helm_learning.hpp, flat: flat_learning.hpp). Every step all robots act, the world
// moves, the team is scored by G (eq. 6.1) and, when learning, each robot's learner gets its
// reward and a SARSA(0) update; the last step of an episode is terminal.

#include <cstddef>
#include <random>

#include "coordination/helm/abstract_poi_domain.hpp"

namespace icosa::coordination::helm {

struct EpisodeStats {
  double score = 0.0;             // sum over the steps of G (eq. 6.1)
  std::size_t pois_observed = 0;  // at the end of the episode
  // Robots adding nothing to G at the end of the episode (shadowing another at its POI, or
  // observing none); what keeps a team from observing as many POIs as it has robots.
  std::size_t redundant_robots = 0;
};

// What the episode loop asks of a team's learners, in this order: start, then every step
// action (each robot), reward (when learning), and advance or, after the last step,
// learn_terminal (when learning). The random draws happen in start and advance only.
class TeamLearner {
 public:
  virtual ~TeamLearner() = default;
  // Every robot's first action on the domain just reset; false when there is nothing to act
  // on (no POIs: the episode scores 0).
  virtual bool start(const AbstractPoiDomain& domain, std::mt19937_64& rng) = 0;
  virtual int action(std::size_t robot) const = 0;
  // Each robot's reward for the step just taken; `global` is G of that step.
  virtual void reward(const AbstractPoiDomain& domain, double global) = 0;
  // Every robot's next action from its new state; with `learn`, the update of the step just
  // taken toward that successor.
  virtual void advance(const AbstractPoiDomain& domain, std::mt19937_64& rng, bool learn) = 0;
  // The update of the last step (no successor).
  virtual void learn_terminal() = 0;
  virtual void set_epsilon(double epsilon) = 0;
};

// One episode from domain.reset(rng); the score only (the caller counts the end state).
EpisodeStats run_team_episode(AbstractPoiDomain& domain, TeamLearner& team, std::mt19937_64& rng,
                              bool learn);

}  // namespace icosa::coordination::helm
