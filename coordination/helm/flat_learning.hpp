#pragma once

// The flat learner's learning in the rolling-robot POI domain (section 6.2.3): each robot acts
// epsilon-greedily on its 8-variable quadrant state and is rewarded with G, L or D over all
// POIs (eq. 6.1, local_reward, difference_reward); SARSA bootstraps on its successor state.

#include "coordination/helm/flat_policy.hpp"
#include "coordination/helm/sarsa_team_learner.hpp"
#include "coordination/rewards/reward_kind.hpp"

namespace icosa::coordination::helm {

class FlatTeamLearner final : public SarsaTeamLearner<FlatPolicy> {
 public:
  FlatTeamLearner(FlatPolicy policy, rewards::RewardKind reward, std::size_t robots);

  bool start(const AbstractPoiDomain& domain, std::mt19937_64& rng) override;
  void reward(const AbstractPoiDomain& domain, double global) override;
  void advance(const AbstractPoiDomain& domain, std::mt19937_64& rng, bool learn) override;

 private:
  rewards::RewardKind reward_kind_;
};

}  // namespace icosa::coordination::helm
