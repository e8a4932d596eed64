// The pooled policy (5.2): the canonical states play their lengths as given, every other state
// plays them through its symmetry, and every state's roles are a bijection.
#include "coordination/locomotion/flop_roll/pooled_flop_policy.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace icosa::coordination::locomotion::flop_roll {
namespace {

TEST(PooledFlopPolicy, EveryStatePlaysThePoolThroughItsSymmetry) {
  const sim::model::TensegrityModel model = sim::model::load_model_preset("superball");
  std::array<std::vector<double>, 2> lengths;
  for (int m = 0; m < 24; ++m) {
    lengths[0].push_back(0.7 + 0.01 * m);  // distinct, so a role is read off its length
    lengths[1].push_back(0.71 + 0.01 * m);
  }
  const PooledFlopPolicy policy(model, lengths);
  EXPECT_EQ(policy.targets(*canonical_equilateral_state(model)), lengths[0]);
  EXPECT_EQ(policy.targets(*canonical_isosceles_state(model)), lengths[1]);
  int states = 0;
  for (const auto& face : model.hull_faces) {
    for (int k = 0; k < 3; ++k) {
      const int a = face.nodes[k], b = face.nodes[(k + 1) % 3], c = face.nodes[(k + 2) % 3];
      const bool muscle_side =
          std::any_of(model.muscles.begin(), model.muscles.end(), [&](auto& m) {
            return (m.node_a == a && m.node_b == b) || (m.node_a == b && m.node_b == a);
          });
      if (!muscle_side) continue;
      bool isosceles = false;
      const auto roles = policy.roles({a, b, c}, &isosceles);
      EXPECT_EQ(isosceles, face.muscle_edges == 2);
      EXPECT_EQ(std::set<int>(roles.begin(), roles.end()).size(), 24u) << "a bijection";
      const auto targets = policy.targets({a, b, c});
      for (int m = 0; m < 24; ++m) EXPECT_EQ(targets[m], lengths[isosceles ? 1 : 0][roles[m]]);
      ++states;
    }
  }
  EXPECT_EQ(states, 48);
}

TEST(PooledFlopPolicy, WrongSizesAreRejected) {
  const sim::model::TensegrityModel model = sim::model::load_model_preset("superball");
  EXPECT_THROW(
      PooledFlopPolicy(model, {std::vector<double>(23, 0.9), std::vector<double>(24, 0.9)}),
      std::invalid_argument);
}

}  // namespace
}  // namespace icosa::coordination::locomotion::flop_roll
