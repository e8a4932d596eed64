#include "coordination/helm/flat_learning.hpp"

#include "coordination/rewards/poi_rewards.hpp"

namespace icosa::coordination::helm {

FlatTeamLearner::FlatTeamLearner(FlatPolicy policy, rewards::RewardKind reward, std::size_t robots)
    : SarsaTeamLearner(std::move(policy), robots), reward_kind_(reward) {}

bool FlatTeamLearner::start(const AbstractPoiDomain& domain, std::mt19937_64& rng) {
  const auto robots = domain.robots();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    policy_.features(robots, domain.pois(), i, features(i));
    action_[i] = policy_.learner(i).choose(features(i), rng);
  }
  return true;
}

void FlatTeamLearner::reward(const AbstractPoiDomain& domain, double global) {
  const auto positions = domain.positions();
  for (std::size_t i = 0; i < reward_.size(); ++i) {
    switch (reward_kind_) {
      case rewards::RewardKind::global:
        reward_[i] = global;
        break;
      case rewards::RewardKind::local:
        reward_[i] = rewards::local_reward(domain.field(), positions, i);
        break;
      case rewards::RewardKind::difference:
        reward_[i] = rewards::difference_reward(domain.field(), positions, i);
        break;
    }
  }
}

void FlatTeamLearner::advance(const AbstractPoiDomain& domain, std::mt19937_64& rng, bool learn) {
  const auto robots = domain.robots();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    policy_.features(robots, domain.pois(), i, next(i));
    learners::LinearSarsa& q = policy_.learner(i);
    const int next_action = q.choose(next(i), rng);
    if (learn) q.update(features(i), action_[i], reward_[i], next(i), next_action);
    action_[i] = next_action;
  }
  next_becomes_current();
}

}  // namespace icosa::coordination::helm
