#pragma once

// Automated discovery of the Reward Interaction Space (section 6.1.2, Algorithm 4).
// For every pair of locations it places agent A at loc1 and agent B at loc2 and evaluates
// the effect of B on A (eq. 6.8): E(loc1, loc2) = R_A(z) - R_A(z - B). loc2 is in RIS(loc1)
// when |E| > tolerance. The cost is |L| effect evaluations per loc1 (|L|^2 in all) and does
// not depend on the number of agents. The table is filled lazily: RIS(loc1) is discovered the
// first time it is asked for, so a learner pays only for the locations its agents visit.

#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "coordination/rewards/information_mask.hpp"

namespace icosa::coordination::ris {

// E(loc1, loc2): the effect of an agent at loc2 on the reward of an agent at loc1.
using EffectFunction = std::function<double(std::size_t loc1, std::size_t loc2)>;

// Algorithm 4's inner loop for one loc1.
rewards::InformationMask discover_ris(std::size_t locations, const EffectFunction& effect,
                                      std::size_t loc1, double tolerance = 1e-12);

class RisTable {
 public:
  RisTable(std::size_t locations, EffectFunction effect, double tolerance = 1e-12);

  std::size_t size() const { return locations_; }
  // RIS(loc1), discovered on first use. Safe to call from several threads.
  const rewards::InformationMask& of(std::size_t loc1) const;
  bool contains(std::size_t loc1, std::size_t loc2) const { return of(loc1).visible(loc2); }
  // Discovers every location now (Algorithm 4 in full).
  void discover_all() const;
  // How many loc1 have been discovered, and the effect evaluations spent on them.
  std::size_t discovered() const;
  std::size_t evaluations() const;

 private:
  std::size_t locations_;
  EffectFunction effect_;
  double tolerance_;
  mutable std::unique_ptr<std::mutex> mutex_ = std::make_unique<std::mutex>();
  mutable std::vector<std::optional<rewards::InformationMask>> table_;
};

}  // namespace icosa::coordination::ris
