#include "coordination/locomotion/flop_roll/pooled_flop_policy.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace icosa::coordination::locomotion::flop_roll {
PooledFlopPolicy::PooledFlopPolicy(const sim::model::TensegrityModel& model,
                                   std::array<std::vector<double>, 2> lengths)
    : model_(model), symmetries_(model_symmetries(model)), lengths_(std::move(lengths)) {
  const auto equilateral = canonical_equilateral_state(model);
  const auto isosceles = canonical_isosceles_state(model);
  if (!equilateral || !isosceles) {
    throw std::invalid_argument("pooled flop policy: model '" + model.name +
                                "' lacks an equilateral or an isosceles hull face");
  }
  canonical_[0] = *equilateral;
  canonical_[1] = *isosceles;
  for (const auto& l : lengths_) {
    if (l.size() != model.muscles.size()) {
      throw std::invalid_argument("pooled flop policy: " + std::to_string(l.size()) +
                                  " lengths for " + std::to_string(model.muscles.size()) +
                                  " roles");
    }
  }
}

std::vector<int> PooledFlopPolicy::roles(const FlopState& state, bool* isosceles) const {
  // An isosceles state's third node ends a muscle side too; an equilateral face is all muscles.
  const bool equal = joined_by_muscle(model_, state[0], state[1]) &&
                     joined_by_muscle(model_, state[1], state[2]) &&
                     joined_by_muscle(model_, state[2], state[0]);
  const auto onto = symmetry_onto(symmetries_, state, canonical_[equal ? 0 : 1]);
  if (!onto) {
    throw std::invalid_argument("pooled flop policy: no symmetry takes state (" +
                                std::to_string(state[0]) + ", " + std::to_string(state[1]) + ", " +
                                std::to_string(state[2]) + ") onto a canonical one");
  }
  if (isosceles) *isosceles = !equal;
  return onto->muscle_of;
}

std::vector<double> PooledFlopPolicy::targets(const FlopState& state) const {
  bool isosceles = false;
  const std::vector<int> role = roles(state, &isosceles);
  std::vector<double> out(role.size());
  for (std::size_t m = 0; m < role.size(); ++m) out[m] = lengths_[isosceles ? 1 : 0][role[m]];
  return out;
}

}  // namespace icosa::coordination::locomotion::flop_roll
