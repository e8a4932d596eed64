#include "coordination/ris/bar_ris.hpp"

#include <array>

#include "coordination/rewards/bar_rewards.hpp"

namespace icosa::coordination::ris {

EffectFunction bar_effect(const domains::BarProblem& bar, rewards::RewardKind reward) {
  return [bar, reward](std::size_t loc1, std::size_t loc2) {
    const std::array<int, 2> both{static_cast<int>(loc1), static_cast<int>(loc2)};
    const std::array<int, 1> alone{static_cast<int>(loc1)};
    return bar_reward(bar, reward, both, 0) - bar_reward(bar, reward, alone, 0);
  };
}

RisTable make_bar_ris(const domains::BarProblem& bar, rewards::RewardKind reward) {
  return RisTable(bar.days(), bar_effect(bar, reward));
}

}  // namespace icosa::coordination::ris
