// PoiField: eq. 6.1 by hand, and the spatial index agrees with brute force.
#include "coordination/domains/poi_field.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "coordination/domains/cell_grid.hpp"

namespace icosa::coordination::domains {
namespace {

double brute_global(const PoiField& field, const std::vector<Vec2>& agents) {
  double total = 0.0;
  for (const Poi& poi : field.pois()) {
    double best = 1e300;
    for (const Vec2& a : agents) best = std::min(best, distance(a, poi.position));
    total += poi.value * std::max(0.0, field.beta() - best);
  }
  return total;
}

TEST(PoiField, GlobalRewardByHand) {
  // Two POIs, beta 5. POI 0 at (0,0) value 2; POI 1 at (10,0) value 1.
  const PoiField field({{{0, 0}, 2.0}, {{10, 0}, 1.0}}, 5.0);
  // Agent at (3,0): 2*(5-3) = 4; agent at (10,4): 1*(5-4) = 1; agent at (1,0) is closer to 0.
  const std::vector<Vec2> agents{{3, 0}, {10, 4}, {0, 1}};
  EXPECT_DOUBLE_EQ(field.global_reward(agents), 2.0 * 4.0 + 1.0);
  EXPECT_DOUBLE_EQ(field.poi_observation(0, agents), 8.0);
  EXPECT_DOUBLE_EQ(field.poi_observation(1, agents), 1.0);
  EXPECT_EQ(field.pois_observed(agents), 2u);
  const std::vector<Vec2> far{{50, 50}};
  EXPECT_DOUBLE_EQ(field.global_reward(far), 0.0);
  EXPECT_EQ(field.pois_observed(far), 0u);
  // Exactly at beta is not observed (strictly within).
  const std::vector<Vec2> edge{{5, 0}};
  EXPECT_EQ(field.pois_observed(edge), 0u) << "(5,0) is exactly beta from both POIs";
  EXPECT_DOUBLE_EQ(field.global_reward(edge), 0.0);
}

TEST(PoiField, RedundantAgentsByHand) {
  // beta 5; POIs at (0,0) and (10,0).
  const PoiField field({{{0, 0}, 1.0}, {{10, 0}, 1.0}}, 5.0);
  // Agent 0 at (1,0) observes POI 0; agent 1 at (3,0) also, but farther: redundant; agent 2
  // at (10,2) observes POI 1; agent 3 at (30,0) observes nothing: redundant.
  EXPECT_EQ(field.redundant_agents(std::vector<Vec2>{{1, 0}, {3, 0}, {10, 2}, {30, 0}}), 2u);
  // Two agents at the same distance share the POI: removing either leaves G unchanged.
  EXPECT_EQ(field.redundant_agents(std::vector<Vec2>{{0, 2}, {0, -2}}), 2u);
  // One agent between both POIs, 5 m from each, is exactly at beta: observes neither.
  EXPECT_EQ(field.redundant_agents(std::vector<Vec2>{{5, 0}}), 1u);
  EXPECT_EQ(field.redundant_agents(std::vector<Vec2>{{4, 0}}), 0u);
  EXPECT_EQ(field.redundant_agents(std::vector<Vec2>{}), 0u);
}

TEST(PoiField, RedundantAgentsAreThoseWhoseRemovalLeavesGUnchanged) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 60.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Poi> pois;
    for (int k = 0; k < 12; ++k) pois.push_back({{u(rng), u(rng)}, 1.0 + k % 4});
    const PoiField field(pois, 8.0);
    std::vector<Vec2> agents;
    for (int k = 0; k < 15; ++k) agents.push_back({u(rng), u(rng)});
    std::size_t expected = 0;
    const double g = brute_global(field, agents);
    for (std::size_t i = 0; i < agents.size(); ++i) {
      std::vector<Vec2> without = agents;
      without.erase(without.begin() + static_cast<std::ptrdiff_t>(i));
      expected += brute_global(field, without) == g ? 1 : 0;
    }
    EXPECT_EQ(field.redundant_agents(agents), expected) << trial;
  }
}

TEST(PoiField, SpatialIndexMatchesBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-10.0, 110.0);
  for (const double beta : {0.5, 3.0, 17.0, 400.0}) {
    std::vector<Poi> pois;
    for (int k = 0; k < 200; ++k) pois.push_back({{u(rng) + 10, u(rng) + 10}, 0.5 + k % 3});
    const PoiField field(pois, beta);
    std::vector<Vec2> agents;
    for (int k = 0; k < 30; ++k) agents.push_back({u(rng), u(rng)});
    EXPECT_NEAR(field.global_reward(agents), brute_global(field, agents), 1e-9) << beta;
    std::vector<std::size_t> near;
    for (const Vec2& a : agents) {
      field.pois_near(a, near);
      std::vector<std::size_t> expected;
      for (std::size_t p = 0; p < pois.size(); ++p) {
        if (distance(a, pois[p].position) < beta) expected.push_back(p);
      }
      EXPECT_EQ(near, expected) << beta;
    }
  }
}

TEST(PoiField, EmptyFieldObservesNothing) {
  const PoiField field({}, 3.0);
  const std::vector<Vec2> agents{{1, 1}};
  EXPECT_DOUBLE_EQ(field.global_reward(agents), 0.0);
  std::vector<std::size_t> near{4};
  field.pois_near({0, 0}, near);
  EXPECT_TRUE(near.empty());
}

TEST(CellGrid, CellsCentresAndClamping) {
  const CellGrid grid(10.0, 6.0, 4.0);  // 3 x 2 cells, the last column/row narrower
  EXPECT_EQ(grid.columns(), 3u);
  EXPECT_EQ(grid.rows(), 2u);
  EXPECT_EQ(grid.cell_of({1, 1}), 0u);
  EXPECT_EQ(grid.cell_of({9, 5}), 5u);
  EXPECT_EQ(grid.cell_of({-3, 100}), 3u);
  EXPECT_DOUBLE_EQ(grid.centre(2).x, 9.0);
  EXPECT_DOUBLE_EQ(grid.centre(2).y, 2.0);
  for (std::size_t c = 0; c < grid.size(); ++c) EXPECT_EQ(grid.cell_of(grid.centre(c)), c);
}

}  // namespace
}  // namespace icosa::coordination::domains
