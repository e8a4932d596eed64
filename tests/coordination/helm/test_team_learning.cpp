#include "coordination/helm/team_learning.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace icosa::coordination::helm {
namespace {

// The quick 4/4 corners setting of config/experiments/quick/.
AbstractPoiSpec quick_spec() {
  AbstractPoiSpec spec;  // 50 x 50, 4 robots, 4 POIs at the corners, beta 10, 300 steps
  return spec;
}

TeamLearningParams quick_learning(int episodes) {
  TeamLearningParams l;
  l.episodes = episodes;
  l.eval_every = 10;
  l.final_evals = 3;
  l.sarsa = learners::SarsaParams{0.1, 0.95, 0.1, 0.0};
  l.epsilon_final = 0.01;
  return l;
}

double mean_of(const std::vector<double>& v, std::size_t from, std::size_t to) {
  return std::accumulate(v.begin() + static_cast<long>(from), v.begin() + static_cast<long>(to),
                         0.0) /
         static_cast<double>(to - from);
}

TEST(TeamVariant, ParsesMethodAndReward) {
  const auto v = team_variant_from_string("helm-D");
  EXPECT_EQ(v.method, TeamMethod::helm);
  EXPECT_EQ(v.reward, rewards::RewardKind::difference);
  EXPECT_EQ(to_string(team_variant_from_string("flat-L")), "flat-L");
  EXPECT_THROW(team_variant_from_string("helm"), std::invalid_argument);
  EXPECT_THROW(team_variant_from_string("deep-D"), std::invalid_argument);
  EXPECT_THROW(team_variant_from_string("flat-X"), std::invalid_argument);
}

TEST(TeamLearning, HelmWithDLearnsOnTheQuickCorners) {
  // Over 3 seeds: the late evaluation episodes score clearly better than before learning.
  double first = 0.0, late = 0.0, observed = 0.0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto out = run_team_learning(quick_spec(), quick_learning(150),
                                       team_variant_from_string("helm-D"), seed);
    ASSERT_EQ(out.episodes.size(), 16u);  // 0, 10, ..., 150
    first += out.score.front();
    late += mean_of(out.score, out.score.size() - 5, out.score.size());
    observed += out.final_pois_observed / 3.0;
    // The corners are 50 m apart (beta 10): a robot adds at most one POI, so every robot
    // either observes its own POI or is redundant.
    EXPECT_NEAR(out.final_pois_observed + out.final_redundant_robots, 4.0, 1e-9);
    ASSERT_TRUE(out.helm.has_value());
    EXPECT_EQ(out.agent_steps, (150u + 16u + 3u) * 300u * 4u);
  }
  EXPECT_GT(late, 1.5 * first);
  EXPECT_GE(observed, 2.5);  // of 4
}

TEST(TeamLearning, FlatWithDLearnsOnTheQuickCorners) {
  double first = 0.0, late = 0.0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto out = run_team_learning(quick_spec(), quick_learning(150),
                                       team_variant_from_string("flat-D"), seed);
    first += out.score.front();
    late += mean_of(out.score, out.score.size() - 5, out.score.size());
    ASSERT_TRUE(out.flat.has_value());
  }
  EXPECT_GT(late, 1.3 * first);
}

TEST(TeamLearning, SameSeedSameResult) {
  for (const char* name : {"helm-G", "flat-L"}) {
    const auto a =
        run_team_learning(quick_spec(), quick_learning(20), team_variant_from_string(name), 7);
    const auto b =
        run_team_learning(quick_spec(), quick_learning(20), team_variant_from_string(name), 7);
    const auto c =
        run_team_learning(quick_spec(), quick_learning(20), team_variant_from_string(name), 8);
    EXPECT_EQ(a.score, b.score) << name;
    EXPECT_EQ(a.pois_observed, b.pois_observed) << name;
    EXPECT_EQ(a.final_score, b.final_score) << name;
    EXPECT_NE(a.score, c.score) << name;
  }
}

TEST(TeamLearning, StateScalingsFollowTheSpec) {
  AbstractPoiSpec spec;
  spec.width = 30.0;
  spec.height = 40.0;  // diagonal 50
  spec.robots = 6;
  spec.pois = 5;
  spec.density_radius = 7.0;
  const TaskStateSpec t = task_state_spec(spec);
  EXPECT_DOUBLE_EQ(t.distance_max, 50.0);
  EXPECT_DOUBLE_EQ(t.density_radius, 7.0);
  const QuadrantStateSpec q = quadrant_state_spec(spec);
  EXPECT_DOUBLE_EQ(q.poi_scale, 5.0 / 25.0);
  EXPECT_DOUBLE_EQ(q.robot_scale, 5.0 / 25.0);
}

}  // namespace
}  // namespace icosa::coordination::helm
