#include "coordination/helm/team_learner.hpp"

namespace icosa::coordination::helm {

EpisodeStats run_team_episode(AbstractPoiDomain& domain, TeamLearner& team, std::mt19937_64& rng,
                              bool learn) {
  domain.reset(rng);
  EpisodeStats stats;
  if (!team.start(domain, rng)) return stats;
  const std::size_t robots = domain.robots().size();
  const int steps = domain.spec().steps;
  for (int t = 0; t < steps; ++t) {
    for (std::size_t i = 0; i < robots; ++i) domain.act(i, team.action(i));
    domain.step();
    const double global = domain.global_reward();
    stats.score += global;
    if (learn) team.reward(domain, global);
    if (t + 1 == steps) {
      if (learn) team.learn_terminal();
      break;
    }
    team.advance(domain, rng, learn);
  }
  return stats;
}

}  // namespace icosa::coordination::helm
