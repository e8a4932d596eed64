#pragma once

// Rewards of agent i in the bar problem. choices[i] is the day agent i attends; the location
// map (eq. 6.2) is the days, and the information attached to a day is who attends it.
//   G   = sum_d f(x_d)
//   L_i = f(x_d), d the agent's day
//   D_i = G(z) - G(z - z_i) = f(x_d) - f(x_d - 1)   (eq. 6.7: only the agent's day differs)

#include <cstddef>
#include <span>

#include "coordination/domains/bar_problem.hpp"
#include "coordination/rewards/information_mask.hpp"
#include "coordination/rewards/reward_kind.hpp"

namespace icosa::coordination::rewards {

double bar_local_reward(const domains::BarProblem& bar, std::span<const int> attendance, int day);
// The reduced form f(x_d) - f(x_d - 1).
double bar_difference_reward(const domains::BarProblem& bar, std::span<const int> attendance,
                             int day);
// By the definition: G of all choices minus G with agent `agent` removed.
double bar_difference_by_definition(const domains::BarProblem& bar, std::span<const int> choices,
                                    std::size_t agent);
// Agent `agent`'s reward of the given kind from the full choices (used by RIS discovery).
double bar_reward(const domains::BarProblem& bar, RewardKind kind, std::span<const int> choices,
                  std::size_t agent);

// D_i from partial information: the agent sees itself and the other agents on the days
// `visible` shows (a day it cannot see looks empty apart from itself):
// G(z_seen) - G(z_seen - z_i).
double bar_difference_partial(const domains::BarProblem& bar, std::span<const int> choices,
                              std::size_t agent, const InformationMask& visible);

}  // namespace icosa::coordination::rewards
