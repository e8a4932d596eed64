#include "coordination/rewards/bar_rewards.hpp"

#include <stdexcept>
#include <vector>

namespace icosa::coordination::rewards {
namespace {

int attendance_of(std::span<const int> attendance, int day) {
  if (day < 0 || static_cast<std::size_t>(day) >= attendance.size()) {
    throw std::out_of_range("bar reward: day out of range");
  }
  return attendance[static_cast<std::size_t>(day)];
}

}  // namespace

double bar_local_reward(const domains::BarProblem& bar, std::span<const int> attendance, int day) {
  return bar.day_reward(attendance_of(attendance, day));
}

double bar_difference_reward(const domains::BarProblem& bar, std::span<const int> attendance,
                             int day) {
  const int x = attendance_of(attendance, day);
  return bar.day_reward(x) - bar.day_reward(x - 1);
}

double bar_difference_by_definition(const domains::BarProblem& bar, std::span<const int> choices,
                                    std::size_t agent) {
  std::vector<int> without(choices.begin(), choices.end());
  without.erase(without.begin() + static_cast<std::ptrdiff_t>(agent));
  return bar.global_reward_of_choices(choices) - bar.global_reward_of_choices(without);
}

double bar_reward(const domains::BarProblem& bar, RewardKind kind, std::span<const int> choices,
                  std::size_t agent) {
  switch (kind) {
    case RewardKind::global:
      return bar.global_reward_of_choices(choices);
    case RewardKind::local: {
      const std::vector<int> counts = bar.attendance(choices);
      return bar_local_reward(bar, counts, choices[agent]);
    }
    case RewardKind::difference:
      return bar_difference_by_definition(bar, choices, agent);
  }
  return 0.0;
}

double bar_difference_partial(const domains::BarProblem& bar, std::span<const int> choices,
                              std::size_t agent, const InformationMask& visible) {
  const int day = choices[agent];
  int seen = 1;  // the agent itself
  for (std::size_t j = 0; j < choices.size(); ++j) {
    if (j != agent && choices[j] == day && visible.visible(static_cast<std::size_t>(day))) ++seen;
  }
  // Only the agent's day differs between z_seen and z_seen - z_i.
  return bar.day_reward(seen) - bar.day_reward(seen - 1);
}

}  // namespace icosa::coordination::rewards
