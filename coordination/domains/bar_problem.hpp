#pragma once

// The bar problem (section 6.1.4.1, eq. 6.9): every week each agent picks a day to attend;
// the week's reward is G = sum_d f(x_d) with f(x) = x e^(-x/c), c the capacity.

#include <cstddef>
#include <span>
#include <vector>

namespace icosa::coordination::domains {

class BarProblem {
 public:
  explicit BarProblem(double capacity, std::size_t days = 7);

  std::size_t days() const { return days_; }
  double capacity() const { return capacity_; }

  // f(x) = x e^(-x/c) for one day's attendance x.
  double day_reward(double attendance) const;
  // x_d: how many agents chose each day (choices[i] = day of agent i).
  std::vector<int> attendance(std::span<const int> choices) const;
  // G = sum_d f(x_d).
  double global_reward(std::span<const int> attendance) const;
  double global_reward_of_choices(std::span<const int> choices) const;

 private:
  double capacity_;
  std::size_t days_;
};

}  // namespace icosa::coordination::domains
