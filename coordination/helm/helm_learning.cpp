#include "coordination/helm/helm_learning.hpp"

#include "coordination/rewards/poi_rewards.hpp"

namespace icosa::coordination::helm {
namespace {

double task_reward(rewards::RewardKind kind, const domains::PoiField& field,
                   std::span<const domains::Vec2> agents, std::size_t agent, std::size_t poi) {
  switch (kind) {
    case rewards::RewardKind::global:
      return field.poi_observation(poi, agents);
    case rewards::RewardKind::local:
      return rewards::poi_local_reward(field, agents, agent, poi);
    case rewards::RewardKind::difference:
      return rewards::poi_difference_reward(field, agents, agent, poi);
  }
  return 0.0;
}

}  // namespace

HelmTeamLearner::HelmTeamLearner(HelmPolicy policy, rewards::RewardKind reward, std::size_t robots,
                                 std::size_t pois)
    : SarsaTeamLearner(std::move(policy), robots),
      reward_kind_(reward),
      kept_(robots * active_, 0),
      near_(pois, 0),
      task_(robots, 0) {}

bool HelmTeamLearner::start(const AbstractPoiDomain& domain, std::mt19937_64& rng) {
  const auto pois = domain.pois();
  if (pois.empty()) return false;
  const auto robots = domain.robots();
  count_robots_near(pois, robots, policy_.state_spec().density_radius, near_);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const auto pick =
        policy_.best_task(robots[i], i, pois, near_, features(i), pois.size(), {}, &rng);
    task_[i] = pick.poi;
    action_[i] = policy_.learner(i).choose(features(i), rng);
  }
  return true;
}

void HelmTeamLearner::reward(const AbstractPoiDomain& domain, double) {
  const auto positions = domain.positions();
  for (std::size_t i = 0; i < task_.size(); ++i) {
    reward_[i] = task_reward(reward_kind_, domain.field(), positions, i, task_[i]);
  }
}

void HelmTeamLearner::advance(const AbstractPoiDomain& domain, std::mt19937_64& rng, bool learn) {
  const auto pois = domain.pois();
  const auto robots = domain.robots();
  count_robots_near(pois, robots, policy_.state_spec().density_radius, near_);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const auto kept = share(kept_, i);
    const auto pick = policy_.best_task(robots[i], i, pois, near_, next(i), task_[i], kept, &rng);
    learners::LinearSarsa& q = policy_.learner(i);
    const int next_action = q.choose(next(i), rng);
    if (learn) {
      // SARSA on the task just acted on: its successor state and the action the policy
      // takes there (the new task's action when the robot stays on it).
      const int kept_action = pick.poi == task_[i] ? next_action : q.choose(kept, rng);
      q.update(features(i), action_[i], reward_[i], kept, kept_action);
    }
    task_[i] = pick.poi;
    action_[i] = next_action;
  }
  next_becomes_current();
}

}  // namespace icosa::coordination::helm
