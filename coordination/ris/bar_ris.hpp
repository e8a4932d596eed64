#pragma once

// RIS adapter of the bar problem: the locations are the days; agent A attends loc1, agent B
// attends loc2, and the effect is R_A({A, B}) - R_A({A}) for the chosen reward (Table 6.1).

#include "coordination/domains/bar_problem.hpp"
#include "coordination/rewards/reward_kind.hpp"
#include "coordination/ris/ris_table.hpp"

namespace icosa::coordination::ris {

EffectFunction bar_effect(const domains::BarProblem& bar, rewards::RewardKind reward);
RisTable make_bar_ris(const domains::BarProblem& bar, rewards::RewardKind reward);

}  // namespace icosa::coordination::ris
