// The symmetries behind flop-and-roll's policy pooling (5.2), derived from the model: every
// face and flop side of the icosahedron maps onto a canonical one, and the muscle map is a
// bijection that keeps the elements.
#include "coordination/locomotion/flop_roll/model_symmetry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "sim/world/placement.hpp"
#include "sim/world/world.hpp"

namespace icosa::coordination::locomotion::flop_roll {
namespace {

TEST(ModelSymmetry, TheTensegrityIcosahedronHas24Symmetries) {
  for (const char* preset : {"superball", "superball-openloop"}) {
    const sim::model::TensegrityModel model = sim::model::load_model_preset(preset);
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
  const sim::model::TensegrityModel model = sim::model::load_model_preset("superball");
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
}  // namespace icosa::coordination::locomotion::flop_roll

namespace icosa::coordination::locomotion::flop_roll {
namespace {

// The hull face with these nodes (in any order), -1 when none.
int face_with(const sim::model::TensegrityModel& model, std::array<int, 3> nodes) {
  std::sort(nodes.begin(), nodes.end());
  for (std::size_t f = 0; f < model.hull_faces.size(); ++f) {
    auto v = model.hull_faces[f].nodes;
    std::sort(v.begin(), v.end());
    if (v == nodes) return static_cast<int>(f);
  }
  return -1;
}

// Resting on `face`, pull `muscle` to the motor's minimum (the others at 0.9 m), as
// tests/sim/world/tools/make_flop_table does: the face it ends on after 3 s.
int flop(const sim::model::TensegrityModel& model, int face, int muscle) {
  sim::world::WorldSpec spec;
  spec.robots.push_back(sim::world::RobotPlacement{model, sim::geometry::Vec3{0, 0, 0.7},
                                                   sim::world::face_down_orientation(model, face)});
  sim::world::World world(spec);
  world.advance(1.0);
  std::vector<double> targets(model.muscles.size(), 0.9);
  targets[muscle] = model.motor.min_rest_length_m;
  world.set_targets(0, targets);
  world.advance(3.0);
  return world.read(0).base_face;
}

TEST(ModelSymmetry, AMappedFlopIsTheMappedFlopInTheWorld) {
  const sim::model::TensegrityModel model = sim::model::load_model_preset("superball");
  const auto symmetries = model_symmetries(model);
  // The first three single-muscle flops from face 0 (as in
  // tests/sim/world/fixtures/flops_superball.txt: muscle 1 tips the robot onto face 1), then
  // each under every symmetry: 72 flops in the world.
  std::vector<std::array<int, 3>> flops;  // face, muscle, new face
  for (int m = 0; m < 24 && flops.size() < 3; ++m) {
    const int to = flop(model, 0, m);
    if (to >= 0 && to != 0) flops.push_back({0, m, to});
  }
  ASSERT_GE(flops.size(), 2u) << "pulling a muscle on face 0 must tip the robot somewhere";
  int checked = 0, agree = 0;
  for (const auto& [face, muscle, to] : flops) {
    for (const ModelSymmetry& s : symmetries) {
      const auto& v = model.hull_faces[face].nodes;
      const auto& w = model.hull_faces[to].nodes;
      const int mapped_face = face_with(model, {s.node_of[v[0]], s.node_of[v[1]], s.node_of[v[2]]});
      const int mapped_to = face_with(model, {s.node_of[w[0]], s.node_of[w[1]], s.node_of[w[2]]});
      ASSERT_GE(mapped_face, 0);
      ASSERT_GE(mapped_to, 0);
      ++checked;
      agree += flop(model, mapped_face, s.muscle_of[muscle]) == mapped_to;
    }
  }
  EXPECT_EQ(agree, checked) << "of " << checked << " mapped flops";
}

}  // namespace
}  // namespace icosa::coordination::locomotion::flop_roll
