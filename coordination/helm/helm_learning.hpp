#pragma once

// HELM's learning in the rolling-robot POI domain (section 6.2.1): every step each robot picks
// the task (POI) with the highest max_a Q(s_p, a) over its per-task states s_p, acts
// epsilon-greedily on that task's state and is rewarded with the task-specific G_p, L_p or
// D_p of the chosen POI (poi_observation, poi_local_reward, poi_difference_reward). The SARSA
// target bootstraps on the successor state of the same task (the low-level MDP M' of that POI)
// and the action taken there.

#include <vector>

#include "coordination/helm/helm_policy.hpp"
#include "coordination/helm/sarsa_team_learner.hpp"
#include "coordination/rewards/reward_kind.hpp"

namespace icosa::coordination::helm {

class HelmTeamLearner final : public SarsaTeamLearner<HelmPolicy> {
 public:
  HelmTeamLearner(HelmPolicy policy, rewards::RewardKind reward, std::size_t robots,
                  std::size_t pois);

  bool start(const AbstractPoiDomain& domain, std::mt19937_64& rng) override;
  void reward(const AbstractPoiDomain& domain, double global) override;
  void advance(const AbstractPoiDomain& domain, std::mt19937_64& rng, bool learn) override;

 private:
  rewards::RewardKind reward_kind_;
  std::vector<std::uint32_t> kept_;  // the successor state of the task each robot was on
  std::vector<int> near_;            // robots near each POI
  std::vector<std::size_t> task_;    // each robot's POI
};

}  // namespace icosa::coordination::helm
