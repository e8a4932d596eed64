#pragma once

#include <array>
#include <vector>

#include "coordination/locomotion/flop_roll/flop_state.hpp"
#include "coordination/locomotion/flop_roll/model_symmetry.hpp"

// Flop and roll's pooled policy (dissertation 5.2, Figures 5.2-5.3): one preferred rest length
// per role for each of the two canonical flop states (equilateral and isosceles base), 2 x 24
// numbers. In any other state the controller of muscle m plays the role F(state, m): the
// muscle that the symmetry taking the state onto its canonical state gives m.
namespace icosa::coordination::locomotion::flop_roll {

class PooledFlopPolicy {
 public:
  // lengths[0]: the roles on the canonical equilateral state, lengths[1]: isosceles; each one
  // per muscle of the model, in its muscle order.
  PooledFlopPolicy(const sim::model::TensegrityModel& model,
                   std::array<std::vector<double>, 2> lengths);

  // Every muscle's preferred rest length in `state` (a face and a flop side of the model).
  std::vector<double> targets(const FlopState& state) const;
  // F(state, ·): role_of[m] for the controller of muscle m; the canonical state's type in
  // `isosceles`.
  std::vector<int> roles(const FlopState& state, bool* isosceles = nullptr) const;

  const sim::model::TensegrityModel& model() const { return model_; }
  const std::array<std::vector<double>, 2>& lengths() const { return lengths_; }

 private:
  sim::model::TensegrityModel model_;
  std::vector<ModelSymmetry> symmetries_;
  FlopState canonical_[2];
  std::array<std::vector<double>, 2> lengths_;
};

}  // namespace icosa::coordination::locomotion::flop_roll
