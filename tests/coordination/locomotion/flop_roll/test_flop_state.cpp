// Flop and roll's state from contact flags and the goal direction (5.2), for every face.
#include "coordination/locomotion/flop_roll/flop_state.hpp"

#include "sim/world/placement.hpp"

#include <gtest/gtest.h>

#include "sim/geometry/vec3_math.hpp"

namespace icosa::coordination::locomotion::flop_roll {
namespace {

std::vector<bool> flags(std::initializer_list<int> nodes) {
  std::vector<bool> contact(12, false);
  for (const int n : nodes) contact[n] = true;
  return contact;
}

TEST(FlopState, TheBaseFaceIsTheFaceOfTheThreeContacts) {
  const sim::model::TensegrityModel model = sim::model::load_model_preset("superball");
  ASSERT_EQ(model.hull_faces.size(), 20u);
  for (std::size_t f = 0; f < 20; ++f) {
    const auto& v = model.hull_faces[f].nodes;
    EXPECT_EQ(base_face_from_contacts(model, flags({v[0], v[1], v[2]})), static_cast<int>(f));
    EXPECT_EQ(base_face_from_contacts(model, flags({v[0], v[1]})), -1) << "two contacts";
    const int fourth =
        (v[0] + 1) % 12 == v[1] || (v[0] + 1) % 12 == v[2] ? (v[0] + 5) % 12 : (v[0] + 1) % 12;
    EXPECT_EQ(base_face_from_contacts(model, flags({v[0], v[1], v[2], fourth})), -1);
  }
  EXPECT_EQ(base_face_from_contacts(model, flags({0, 1, 2})), -1) << "not a face";
}

TEST(FlopState, LeaningOnSomethingTheFaceTowardTheGroundIsTheBase) {
  const sim::model::TensegrityModel model = sim::model::load_model_preset("superball");
  for (std::size_t f = 0; f < 20; ++f) {
    const auto& v = model.hull_faces[f].nodes;
    const auto down = sim::world::face_down_orientation(model, f);
    const int fourth =
        (v[0] + 1) % 12 == v[1] || (v[0] + 1) % 12 == v[2] ? (v[0] + 5) % 12 : (v[0] + 1) % 12;
    const auto touching = flags({v[0], v[1], v[2], fourth});
    EXPECT_EQ(base_face_from_contacts(model, touching, down), static_cast<int>(f));
    EXPECT_EQ(base_face_from_contacts(model, flags({v[0], v[1], v[2]}), down), static_cast<int>(f));
    // Face f turned up: no face with its nodes touching faces the ground.
    const std::array<double, 4> up{-down[1], down[0], -down[3], down[2]};  // then 180 deg about x
    EXPECT_EQ(base_face_from_contacts(model, touching, up), -1) << "face " << f;
  }
}

TEST(FlopState, TheGoalPicksTheSideItLiesBeyond) {
  const sim::model::TensegrityModel model = sim::model::load_model_preset("superball");
  int equilateral = 0, isosceles = 0;
  for (std::size_t f = 0; f < 20; ++f) {
    const auto& v = model.hull_faces[f].nodes;
    const sim::geometry::Vec3 centre =
        (1.0 / 3.0) * (model.nodes[v[0]] + model.nodes[v[1]] + model.nodes[v[2]]);
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
      // A goal straight out over side (a, b), with some of the face normal in it.
      const sim::geometry::Vec3 out = 0.5 * (model.nodes[a] + model.nodes[b]) - centre;
      const FlopState state = flop_state_toward(model, static_cast<int>(f), out + 0.3 * centre);
      const bool open =
          model.hull_faces[f].muscle_edges == 2 &&
          std::none_of(model.muscles.begin(), model.muscles.end(), [&](auto& m) {
            return (m.node_a == a && m.node_b == b) || (m.node_a == b && m.node_b == a);
          });
      if (open) {
        // Never over the open side: one of the two muscle sides instead.
        EXPECT_TRUE(state[2] == a || state[2] == b) << "face " << f;
        continue;
      }
      EXPECT_EQ(state, (FlopState{a, b, c})) << "face " << f << " side " << k;
      ++(model.hull_faces[f].muscle_edges == 3 ? equilateral : isosceles);
    }
  }
  EXPECT_EQ(equilateral, 24);
  EXPECT_EQ(isosceles, 24);
}

}  // namespace
}  // namespace icosa::coordination::locomotion::flop_roll
