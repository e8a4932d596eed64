#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "coordination/helm/team_learner.hpp"

namespace icosa::coordination::helm {

// What HELM's and the flat team learner share: one linear SARSA learner per robot in
// `Policy` (agent_count(), learner(i), coder()), each robot's active features of the state it
// acted in and of its successor, its action and its reward, in buffers made once (no
// allocation per step).
template <class Policy>
class SarsaTeamLearner : public TeamLearner {
 public:
  SarsaTeamLearner(Policy policy, std::size_t robots)
      : policy_(std::move(policy)),
        active_(policy_.coder().active_count()),
        features_(robots * active_, 0),
        next_(robots * active_, 0),
        action_(robots, 0),
        reward_(robots, 0.0) {}

  Policy& policy() { return policy_; }
  int action(std::size_t robot) const override { return action_[robot]; }
  void learn_terminal() override {
    for (std::size_t i = 0; i < action_.size(); ++i) {
      policy_.learner(i).update_terminal(features(i), action_[i], reward_[i]);
    }
  }
  void set_epsilon(double epsilon) override {
    for (std::size_t i = 0; i < policy_.agent_count(); ++i) policy_.learner(i).set_epsilon(epsilon);
  }

 protected:
  // Robot i's share of a feature buffer.
  std::span<std::uint32_t> share(std::vector<std::uint32_t>& buffer, std::size_t i) {
    return std::span<std::uint32_t>(buffer.data() + i * active_, active_);
  }
  std::span<std::uint32_t> features(std::size_t i) { return share(features_, i); }
  std::span<std::uint32_t> next(std::size_t i) { return share(next_, i); }
  // The successor states become the states acted in.
  void next_becomes_current() { std::swap(features_, next_); }

  Policy policy_;
  std::size_t active_;
  std::vector<std::uint32_t> features_, next_;
  std::vector<int> action_;
  std::vector<double> reward_;
};

}  // namespace icosa::coordination::helm
