// POI rewards: L, D by hand; incremental D (eq. 6.12) equals G(z) - G(z - z_i) on random
// states; task-specific rewards sum to the whole; partial D.
#include "coordination/rewards/poi_rewards.hpp"

#include <gtest/gtest.h>

#include <random>

namespace icosa::coordination::rewards {
namespace {

double d_by_definition(const domains::PoiField& field, std::vector<domains::Vec2> agents,
                       std::size_t i) {
  const double with = field.global_reward(agents);
  agents.erase(agents.begin() + static_cast<std::ptrdiff_t>(i));
  return with - field.global_reward(agents);
}

TEST(PoiRewards, ByHand) {
  // beta 4; POI 0 at (0,0) value 1; POI 1 at (6,0) value 3.
  const domains::PoiField field({{{0, 0}, 1.0}, {{6, 0}, 3.0}}, 4.0);
  // Agent 0 at (1,0): 3 from POI 0 (the closest), 5 from POI 1 (out of range).
  // Agent 1 at (3,0): 3 from POI 0 and 3 from POI 1.
  const std::vector<domains::Vec2> agents{{1, 0}, {3, 0}};
  EXPECT_DOUBLE_EQ(local_reward(field, agents, 0), 1.0 * 3.0);
  EXPECT_DOUBLE_EQ(local_reward(field, agents, 1), 1.0 * 1.0 + 3.0 * 1.0);
  // Agent 0 improves POI 0 from 1 (agent 1's) to 3: D = 2.
  EXPECT_DOUBLE_EQ(difference_reward(field, agents, 0), 2.0);
  // Agent 1 adds nothing to POI 0 (agent 0 is closer) and all of POI 1: D = 3.
  EXPECT_DOUBLE_EQ(difference_reward(field, agents, 1), 3.0);
  EXPECT_DOUBLE_EQ(poi_difference_reward(field, agents, 1, 0), 0.0);
  EXPECT_DOUBLE_EQ(poi_difference_reward(field, agents, 1, 1), 3.0);
  EXPECT_DOUBLE_EQ(poi_local_reward(field, agents, 1, 0), 1.0);
  EXPECT_DOUBLE_EQ(poi_local_reward(field, agents, 0, 1), 0.0);
  EXPECT_DOUBLE_EQ(poi_reward(field, RewardKind::global, agents, 0), 3.0 + 3.0);
}

TEST(PoiRewards, IncrementalDifferenceEqualsDefinitionOnRandomStates) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 60.0);
  std::uniform_real_distribution<double> value(0.5, 4.0);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<domains::Poi> pois;
    for (int k = 0; k < 25; ++k) pois.push_back({{u(rng), u(rng)}, value(rng)});
    const domains::PoiField field(pois, 2.0 + trial % 10);
    std::vector<domains::Vec2> agents;
    for (int k = 0; k < 20; ++k) agents.push_back({u(rng), u(rng)});
    agents.push_back(agents[3]);  // two agents at the same spot
    for (std::size_t i = 0; i < agents.size(); ++i) {
      EXPECT_NEAR(difference_reward(field, agents, i), d_by_definition(field, agents, i), 1e-9);
      double by_task = 0.0, local_by_task = 0.0;
      for (std::size_t p = 0; p < pois.size(); ++p) {
        by_task += poi_difference_reward(field, agents, i, p);
        local_by_task += poi_local_reward(field, agents, i, p);
      }
      EXPECT_NEAR(by_task, difference_reward(field, agents, i), 1e-9);
      EXPECT_NEAR(local_by_task, local_reward(field, agents, i), 1e-9);
      const std::vector<domains::Vec2> alone{agents[i]};
      EXPECT_NEAR(local_reward(field, agents, i), field.global_reward(alone), 1e-9);
    }
  }
}

TEST(PoiRewards, PartialDifferenceIgnoresHiddenAgents) {
  const domains::PoiField field({{{1.5, 1.5}, 1.0}}, 4.0);
  const std::vector<domains::Vec2> agents{{2.5, 1.5}, {1.5, 0.9}};  // agent 1 is closer: D_0 = 0
  const domains::CellGrid grid(10.0, 10.0, 1.0);
  InformationMask visible(grid.size());
  visible.set(grid.cell_of(field.pois()[0].position));  // the POI is known, agent 1 is not
  EXPECT_DOUBLE_EQ(difference_reward_partial(field, agents, 0, grid, visible), 3.0)
      << "agent 1 hidden: agent 0 believes it alone observes the POI";
  visible.set(grid.cell_of(agents[1]));
  EXPECT_DOUBLE_EQ(difference_reward_partial(field, agents, 0, grid, visible), 0.0);
  EXPECT_DOUBLE_EQ(difference_reward_seen(field, agents, 0, [](std::size_t) { return true; }),
                   difference_reward(field, agents, 0));
}

// Section 6.1.2: a location's information is the presence of other agents there; the POIs
// are known wherever they are, so a POI in a hidden cell still counts in D_i.
TEST(PoiRewards, PartialDifferenceKnowsPoisInHiddenCells) {
  const domains::PoiField field({{{0, 0}, 1.0}, {{3, 0}, 2.0}}, 4.0);
  const std::vector<domains::Vec2> agents{{1, 0}};  // observes both: 1 * 3 + 2 * 2 = 7
  const domains::CellGrid grid(10.0, 10.0, 1.0);
  InformationMask visible(grid.size());  // nothing visible
  EXPECT_DOUBLE_EQ(difference_reward_partial(field, agents, 0, grid, visible), 7.0);
  EXPECT_DOUBLE_EQ(difference_reward(field, agents, 0), 7.0);
  // A second agent nearer POI 1, hidden: agent 0 believes it observes both alone.
  const std::vector<domains::Vec2> two{{1, 0}, {3, 0.5}};
  EXPECT_DOUBLE_EQ(difference_reward_partial(field, two, 0, grid, visible), 7.0);
  visible.set(grid.cell_of(two[1]));
  EXPECT_DOUBLE_EQ(difference_reward_partial(field, two, 0, grid, visible),
                   difference_reward(field, two, 0));
}

}  // namespace
}  // namespace icosa::coordination::rewards
