// What a team's episode draws: the same for the same team and seed, uniform over many teams,
// and a terrain seed apart from the goal's direction.
#include "coordination/locomotion/team_draws.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

namespace icosa::coordination::locomotion {
namespace {

TEST(TeamDraws, TheSameTeamDrawsTheSameAndOtherTeamsSpreadEvenly) {
  std::mt19937_64 rng(3);
  constexpr int kTeams = 4000;
  std::array<int, 8> octants{};
  std::set<std::uint64_t> terrain_seeds;
  for (int t = 0; t < kTeams; ++t) {
    std::vector<coevolution::Genome> genomes(24, coevolution::Genome(2));
    for (auto& g : genomes) {
      for (double& x : g) x = 0.6 + 0.5 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
    }
    std::vector<const coevolution::Genome*> team;
    for (const auto& g : genomes) team.push_back(&g);
    const double angle = goal_angle_of(team, 7);
    ASSERT_GE(angle, 0.0);
    ASSERT_LT(angle, 2.0 * std::numbers::pi);
    EXPECT_EQ(angle, goal_angle_of(team, 7));
    EXPECT_NE(angle, goal_angle_of(team, 8)) << "the run's seed enters";
    ++octants[static_cast<std::size_t>(angle / (std::numbers::pi / 4.0))];
    terrain_seeds.insert(terrain_seed_of(team, 7));
    EXPECT_NE(terrain_seed_of(team, 7), team_hash(team, 7)) << "apart from the goal's draw";
  }
  for (const int count : octants) EXPECT_NEAR(count, kTeams / 8, 4 * std::sqrt(kTeams / 8.0));
  EXPECT_EQ(terrain_seeds.size(), static_cast<std::size_t>(kTeams));
}

}  // namespace
}  // namespace icosa::coordination::locomotion
