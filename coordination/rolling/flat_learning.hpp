#pragma once

// The flat learner's learning in the rolling-robot POI domain (section 6.2.3): each robot acts
// epsilon-greedily on its 8-variable quadrant state and is rewarded with G, L or D over all
// POIs (eq. 6.1, local_reward, difference_reward); SARSA bootstraps on its successor state.

#include "coordination/rewards/reward_kind.hpp"
#include "coordination/rolling/flat_policy.hpp"
#include "coordination/rolling/sarsa_team_learner.hpp"

namespace icosa::coordination {

class FlatTeamLearner final : public SarsaTeamLearner<FlatPolicy> {
 public:
  FlatTeamLearner(FlatPolicy policy, RewardKind reward, std::size_t robots);

  bool start(const RollingPoiDomain& domain, std::mt19937_64& rng) override;
  void reward(const RollingPoiDomain& domain, double global) override;
  void advance(const RollingPoiDomain& domain, std::mt19937_64& rng, bool learn) override;

 private:
  RewardKind reward_kind_;
};

}  // namespace icosa::coordination
