#include "coordination/rolling/flat_learning.hpp"

#include "coordination/rewards/poi_rewards.hpp"

namespace icosa::coordination {

FlatTeamLearner::FlatTeamLearner(FlatPolicy policy, RewardKind reward, std::size_t robots)
    : SarsaTeamLearner(std::move(policy), robots), reward_kind_(reward) {}

bool FlatTeamLearner::start(const RollingPoiDomain& domain, std::mt19937_64& rng) {
  const auto robots = domain.robots();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    policy_.features(robots, domain.pois(), i, features(i));
    action_[i] = policy_.learner(i).choose(features(i), rng);
  }
  return true;
}

void FlatTeamLearner::reward(const RollingPoiDomain& domain, double global) {
  const auto positions = domain.positions();
  for (std::size_t i = 0; i < reward_.size(); ++i) {
    switch (reward_kind_) {
      case RewardKind::global:
        reward_[i] = global;
        break;
      case RewardKind::local:
        reward_[i] = local_reward(domain.field(), positions, i);
        break;
      case RewardKind::difference:
        reward_[i] = difference_reward(domain.field(), positions, i);
        break;
    }
  }
}

void FlatTeamLearner::advance(const RollingPoiDomain& domain, std::mt19937_64& rng, bool learn) {
  const auto robots = domain.robots();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    policy_.features(robots, domain.pois(), i, next(i));
    LinearSarsa& q = policy_.learner(i);
    const int next_action = q.choose(next(i), rng);
    if (learn) q.update(features(i), action_[i], reward_[i], next(i), next_action);
    action_[i] = next_action;
  }
  next_becomes_current();
}

}  // namespace icosa::coordination
