// The symmetries behind flop-and-roll's policy pooling (5.2), derived from the model: every
// face and flop side of the icosahedron maps onto a canonical one, and the muscle map is a
// bijection that keeps the elements.
#include "coordination/locomotion/model_symmetry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace icosa::locomotion {
namespace {

TEST(ModelSymmetry, TheTensegrityIcosahedronHas24Symmetries) {
  for (const char* preset : {"superball", "superball-openloop"}) {
    const sim::TensegrityModel model = sim::load_model_preset(preset);
    const auto symmetries = model_symmetries(model);
    // T_h: 12 rotations of the tetrahedral group and as many rotation-reflections.
    ASSERT_EQ(symmetries.size(), 24u) << preset;
    for (int n = 0; n < 12; ++n) EXPECT_EQ(symmetries[0].node_of[n], n) << "identity first";
    for (const ModelSymmetry& s : symmetries) {
      // Muscles go to muscles as a bijection, with their nodes; rods to rods.
      std::set<int> images(s.muscle_of.begin(), s.muscle_of.end());
      EXPECT_EQ(images.size(), 24u);
      for (std::size_t m = 0; m < model.muscles.size(); ++m) {
        const auto& from = model.muscles[m];
        const auto& to = model.muscles[s.muscle_of[m]];
        const std::set<int> mapped{s.node_of[from.node_a], s.node_of[from.node_b]};
        EXPECT_EQ(mapped, (std::set<int>{to.node_a, to.node_b}));
      }
      for (const auto& rod : model.rods) {
        const int a = s.node_of[rod.node_a], b = s.node_of[rod.node_b];
        EXPECT_TRUE(std::any_of(model.rods.begin(), model.rods.end(), [&](const auto& r) {
          return (r.node_a == a && r.node_b == b) || (r.node_a == b && r.node_b == a);
        }));
      }
    }
  }
}

TEST(ModelSymmetry, EveryFaceAndFlopSideMapsOntoItsCanonicalState) {
  const sim::TensegrityModel model = sim::load_model_preset("superball");
  const auto symmetries = model_symmetries(model);
  const auto equilateral = canonical_equilateral_state(model);
  const auto isosceles = canonical_isosceles_state(model);
  ASSERT_TRUE(equilateral && isosceles);
  auto is_muscle = [&](int a, int b) {
    return std::any_of(model.muscles.begin(), model.muscles.end(), [&](const auto& m) {
      return (m.node_a == a && m.node_b == b) || (m.node_a == b && m.node_b == a);
    });
  };
  int equilateral_states = 0, isosceles_states = 0;
  for (const auto& face : model.hull_faces) {
    for (int k = 0; k < 3; ++k) {
      const int a = face.nodes[k], b = face.nodes[(k + 1) % 3], c = face.nodes[(k + 2) % 3];
      // Flop over a muscle side (5.2: AB, BC, CA; on an isosceles face DE and EF, never
      // the open DF).
      if (!is_muscle(a, b)) continue;
      const bool equal = face.muscle_edges == 3;
      const FlopState state{a, b, c};
      const FlopState& canonical = equal ? *equilateral : *isosceles;
      const auto onto = symmetry_onto(symmetries, state, canonical);
      ASSERT_TRUE(onto) << "face (" << a << ", " << b << ", " << c << ")";
      // Exactly one symmetry does it, so the pooling map F is unique.
      int matching = 0;
      for (const ModelSymmetry& s : symmetries) {
        const std::set<int> side{s.node_of[a], s.node_of[b]};
        matching +=
            side == std::set<int>{canonical[0], canonical[1]} && s.node_of[c] == canonical[2];
      }
      EXPECT_EQ(matching, 1) << "face (" << a << ", " << b << ", " << c << ")";
      ++(equal ? equilateral_states : isosceles_states);
    }
  }
  // 8 equilateral faces x 3 sides; 12 isosceles faces x 2 muscle sides.
  EXPECT_EQ(equilateral_states, 24);
  EXPECT_EQ(isosceles_states, 24);
}

}  // namespace
}  // namespace icosa::locomotion
