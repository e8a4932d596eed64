#pragma once

#include <memory>

#include "coordination/locomotion/flop_roll/pooled_flop_policy.hpp"

namespace icosa::coordination::locomotion::flop_roll {

// A pooled policy whose 48 lengths all differ (0.60-0.83 m equilateral, 1.05-0.82 m
// isosceles), so a target read off the wrong role or state shows.
inline std::shared_ptr<const PooledFlopPolicy> distinct_policy(
    const sim::model::TensegrityModel& model) {
  std::array<std::vector<double>, 2> lengths;
  for (std::size_t m = 0; m < 24; ++m) {
    lengths[0].push_back(0.6 + 0.01 * static_cast<double>(m));
    lengths[1].push_back(1.05 - 0.01 * static_cast<double>(m));
  }
  return std::make_shared<PooledFlopPolicy>(model, lengths);
}

}  // namespace icosa::coordination::locomotion::flop_roll
