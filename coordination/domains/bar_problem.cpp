#include "coordination/domains/bar_problem.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace icosa::coordination::domains {

BarProblem::BarProblem(double capacity, std::size_t days) : capacity_(capacity), days_(days) {
  if (!(capacity > 0.0)) throw std::invalid_argument("BarProblem: capacity must be positive");
  if (days == 0) throw std::invalid_argument("BarProblem: needs at least one day");
}

double BarProblem::day_reward(double attendance) const {
  return attendance * std::exp(-attendance / capacity_);
}

std::vector<int> BarProblem::attendance(std::span<const int> choices) const {
  std::vector<int> counts(days_, 0);
  for (const int day : choices) {
    if (day < 0 || static_cast<std::size_t>(day) >= days_) {
      throw std::out_of_range("BarProblem: day " + std::to_string(day) + " out of range");
    }
    ++counts[static_cast<std::size_t>(day)];
  }
  return counts;
}

double BarProblem::global_reward(std::span<const int> attendance) const {
  double total = 0.0;
  for (const int x : attendance) total += day_reward(x);
  return total;
}

double BarProblem::global_reward_of_choices(std::span<const int> choices) const {
  const std::vector<int> counts = attendance(choices);
  return global_reward(counts);
}

}  // namespace icosa::coordination::domains
