// RIS of D in the POI domain: the discovered set is the union of beta-discs around the POIs
// within beta of the agent (eq. 6.12), and D restricted to the RIS is the full D.
#include "coordination/ris/poi_ris.hpp"

#include <gtest/gtest.h>

#include <random>

#include "coordination/domains/poi_layout.hpp"
#include "coordination/rewards/poi_rewards.hpp"

namespace icosa::coordination::ris {
namespace {

TEST(PoiRis, DiscoveredSetIsTheUnionOfBetaDiscs) {
  for (const domains::PoiLayout layout :
       {domains::PoiLayout::uniform, domains::PoiLayout::concentrated,
        domains::PoiLayout::corners}) {
    const domains::PoiField field(make_poi_layout(layout, 30, 60.0, 60.0, 9), 6.0);
    const domains::CellGrid grid(60.0, 60.0, 3.0);
    const RisTable table = make_poi_ris(field, grid);
    std::size_t non_empty = 0;
    for (std::size_t loc1 = 0; loc1 < grid.size(); loc1 += 7) {
      EXPECT_EQ(table.of(loc1), poi_difference_ris_reference(field, grid, loc1)) << loc1;
      non_empty += table.of(loc1).visible_count() > 0;
    }
    EXPECT_GT(non_empty, 3u) << "the check must not pass on empty sets only";
  }
}

TEST(PoiRis, LocalRewardHasAnEmptyRisGlobalAWideOne) {
  const domains::PoiField field(make_poi_layout(domains::PoiLayout::uniform, 20, 40.0, 40.0, 1),
                                5.0);
  const domains::CellGrid grid(40.0, 40.0, 4.0);
  const RisTable local = make_poi_ris(field, grid, {rewards::RewardKind::local, 1});
  const RisTable global = make_poi_ris(field, grid, {rewards::RewardKind::global, 1});
  const RisTable difference = make_poi_ris(field, grid);
  std::size_t empty_neighbourhoods = 0;
  for (std::size_t loc1 = 0; loc1 < grid.size(); loc1 += 5) {
    EXPECT_EQ(local.of(loc1).visible_count(), 0u);
    std::vector<std::size_t> near;
    field.pois_near(grid.centre(loc1), near);
    if (!near.empty()) continue;
    // An agent that observes nothing: D ignores everyone, G sees every cell that observes
    // some POI (the union of all beta-discs).
    ++empty_neighbourhoods;
    EXPECT_EQ(difference.of(loc1).visible_count(), 0u);
    for (std::size_t loc2 = 0; loc2 < grid.size(); ++loc2) {
      field.pois_near(grid.centre(loc2), near);
      EXPECT_EQ(global.contains(loc1, loc2), !near.empty()) << loc1 << " " << loc2;
    }
  }
  EXPECT_GT(empty_neighbourhoods, 0u);
}

TEST(PoiRis, DifferenceOnTheRisEqualsFullDifferenceOnRandomStates) {
  std::mt19937_64 rng(4);
  const domains::CellGrid grid(50.0, 50.0, 2.5);
  for (const domains::PoiLayout layout :
       {domains::PoiLayout::uniform, domains::PoiLayout::concentrated}) {
    std::vector<domains::Poi> pois = make_poi_layout(layout, 25, 50.0, 50.0, 17);
    std::uniform_real_distribution<double> value(0.5, 3.0);
    for (domains::Poi& poi : pois) poi.value = value(rng);
    const domains::PoiField field(pois, 5.0);
    const RisTable table = make_poi_ris(field, grid);
    std::uniform_int_distribution<std::size_t> cell(0, grid.size() - 1);
    double fraction = 0.0;
    int uses = 0, nonzero = 0;
    for (int trial = 0; trial < 60; ++trial) {
      std::vector<domains::Vec2> agents;  // abstract problem: agents stand at cell centres
      for (int k = 0; k < 40; ++k) agents.push_back(grid.centre(cell(rng)));
      for (std::size_t i = 0; i < agents.size(); ++i) {
        const auto& ris = table.of(grid.cell_of(agents[i]));
        const double full = rewards::difference_reward(field, agents, i);
        EXPECT_NEAR(difference_reward_partial(field, agents, i, grid, ris), full, 1e-9);
        fraction += ris.fraction();
        ++uses;
        nonzero += full > 0.0;
      }
    }
    EXPECT_GT(nonzero, 100) << "enough states where D is not trivially zero";
    EXPECT_LT(fraction / uses, 0.2) << "the RIS is a small part of the field";
  }
}

TEST(PoiRis, SampledCellsCoverRobotsAnywhereInTheirCells) {
  std::mt19937_64 rng(8);
  const domains::CellGrid grid(40.0, 40.0, 2.0);
  const domains::PoiField field(make_poi_layout(domains::PoiLayout::uniform, 15, 40.0, 40.0, 3),
                                5.0);
  const RisTable table = make_poi_ris(field, grid, {rewards::RewardKind::difference, 4});
  std::uniform_real_distribution<double> u(0.0, 40.0);
  int mismatches = 0, checks = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<domains::Vec2> agents;
    for (int k = 0; k < 30; ++k) agents.push_back({u(rng), u(rng)});
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const auto& ris = table.of(grid.cell_of(agents[i]));
      const double full = rewards::difference_reward(field, agents, i);
      mismatches += std::abs(difference_reward_partial(field, agents, i, grid, ris) - full) > 1e-9;
      ++checks;
    }
  }
  // Sampling is not a proof for continuous positions, but misses are rare.
  EXPECT_LT(mismatches, checks / 50) << mismatches << " of " << checks;
}

}  // namespace
}  // namespace icosa::coordination::ris
