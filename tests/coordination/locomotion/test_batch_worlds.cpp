// Where learning episodes start, and learning on fresh hills (5.3.4's random hills): each team
// on a map of its own, drawn from the team, the same map and outcome alone or in a batch, on
// any thread count.
#include "coordination/locomotion/batch_worlds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "coordination/locomotion/flop_roll/flop_roll_evaluator.hpp"
#include "sim/geometry/vec3_math.hpp"
#include "sim/model/tensegrity_model.hpp"
#include "sim/world/placement.hpp"

namespace icosa::coordination::locomotion {
namespace {

using sim::geometry::Vec3;

// The distance of each node of the first equilateral face from the plane through the ground
// point under the origin with the ground's normal there.
std::vector<double> face_heights_over_ground(const sim::world::RobotPlacement& p,
                                             const sim::world::Terrain& terrain) {
  const Vec3 up = terrain.normal(0.0, 0.0);
  const Vec3 ground{0.0, 0.0, terrain.height(0.0, 0.0)};
  std::vector<double> out;
  for (const int n : p.model.hull_faces[sim::world::first_equilateral_face(p.model)].nodes) {
    const Vec3 node = p.position_m + sim::geometry::rotate(p.orientation, p.model.nodes[n]);
    out.push_back(sim::geometry::dot(node - ground, up));
  }
  return out;
}

TEST(LearningPlacement, OnFlatGroundTheFaceIsTurnedStraightDown) {
  const auto model = sim::model::load_model_preset("superball");
  const auto p = learning_placement(model);
  EXPECT_EQ(p.orientation,
            sim::world::face_down_orientation(model, sim::world::first_equilateral_face(model)));
  EXPECT_EQ(p.position_m.z, 0.7);
}

TEST(LearningPlacement, OnASlopeTheFaceLiesAgainstTheGroundAtTheSameClearance) {
  const auto model = sim::model::load_model_preset("superball");
  const sim::world::FlatTerrain flat;
  const sim::world::InclineTerrain slope(std::atan(0.33));
  const auto on_flat = face_heights_over_ground(learning_placement(model, flat), flat);
  const auto on_slope = face_heights_over_ground(learning_placement(model, slope), slope);
  ASSERT_EQ(on_slope.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(on_slope[i], on_flat[i], 1e-9)
        << "face node " << i << ": as high over the slope as over flat ground";
  }
  EXPECT_GT(on_slope[0], 0.0);
}

// Flop-and-roll episodes of `episode_s` on fresh hills (10 degrees, a 20 m square), `batch`
// teams a world.
flop_roll::FlopRollSetup fresh_hills_setup(double episode_s, std::size_t batch, unsigned threads) {
  flop_roll::FlopRollSetup setup;
  setup.robot = learning_placement(sim::model::load_model_preset("superball"));
  sim::world::HillsSpec hills;
  hills.max_grade_rad = 10.0 * M_PI / 180.0;
  hills.extent_m = 20.0;
  setup.fresh_hills = hills;
  setup.episode_s = episode_s;
  setup.batch = batch;
  setup.threads = threads;
  return setup;
}

// `count` teams of 24 roles, each two random lengths in 0.75-1.05 m.
std::vector<std::vector<coevolution::Genome>> random_flop_teams(std::size_t count,
                                                                std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<coevolution::Genome>> teams(count);
  for (auto& team : teams) {
    for (int role = 0; role < 24; ++role) {
      coevolution::Genome g(2);
      for (double& x : g) x = 0.75 + 0.3 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
      team.push_back(g);
    }
  }
  return teams;
}

TeamGenomes pointers_to(const std::vector<std::vector<coevolution::Genome>>& teams) {
  TeamGenomes out;
  for (const auto& team : teams) {
    out.emplace_back();
    for (const auto& g : team) out.back().push_back(&g);
  }
  return out;
}

TEST(FreshHills, EachTeamDrawsAMapOfItsOwn) {
  const auto teams = random_flop_teams(3, 5);
  const auto genomes = pointers_to(teams);
  const auto setup = fresh_hills_setup(1.0, 3, 1);
  std::set<double> start_heights;
  for (std::size_t t = 0; t < 3; ++t) {
    const auto world = fresh_hills_world(setup, terrain_seed_of(genomes[t], setup.seed), t);
    const auto& hills = dynamic_cast<const sim::world::HillsTerrain&>(*world->spec().terrain);
    EXPECT_EQ(hills.spec().seed, terrain_seed_of(genomes[t], setup.seed));
    EXPECT_DOUBLE_EQ(hills.max_slope(), std::tan(setup.fresh_hills->max_grade_rad));
    // Three maps sampled on a grid differ somewhere.
    double signature = 0.0;
    for (int i = -8; i <= 8; ++i) signature += hills.height(i * 1.1, 0.3 * i);
    start_heights.insert(signature);
  }
  EXPECT_EQ(start_heights.size(), 3u) << "three teams, three maps";
}

TEST(FreshHills, ATeamScoresTheSameAloneOrInABatchOnAnyThreadCount) {
  const auto teams = random_flop_teams(3, 9);
  flop_roll::FlopRollEvaluator batched(fresh_hills_setup(3.0, 3, 2)),
      alone(fresh_hills_setup(3.0, 1, 1));
  const auto together = batched.run(pointers_to(teams));
  const auto single = alone.run(pointers_to(teams));
  ASSERT_EQ(together.size(), 3u);
  for (std::size_t t = 0; t < 3; ++t) {
    EXPECT_EQ(together[t].distance_m, single[t].distance_m) << "team " << t;
    EXPECT_EQ(together[t].distance_toward_goal_m, single[t].distance_toward_goal_m) << t;
  }
  // And on the flat ground of the same setup the teams do something else: the hills count.
  auto flat_setup = fresh_hills_setup(3.0, 3, 2);
  flat_setup.fresh_hills.reset();
  flop_roll::FlopRollEvaluator flat(flat_setup);
  const auto on_flat = flat.run(pointers_to(teams));
  std::size_t differ = 0;
  for (std::size_t t = 0; t < 3; ++t) differ += on_flat[t].distance_m != together[t].distance_m;
  EXPECT_EQ(differ, 3u);
}

}  // namespace
}  // namespace icosa::coordination::locomotion
