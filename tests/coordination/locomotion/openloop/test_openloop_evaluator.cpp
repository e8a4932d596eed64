// Open-loop teams scored on the Simbody world, batched; and a short coevolution on the real
// model (dissertation chapter 4).
#include "coordination/locomotion/openloop/openloop_evaluator.hpp"

#include <gtest/gtest.h>

#include "sim/model/tensegrity_model.hpp"
#include "sim/world/placement.hpp"

namespace icosa::coordination::locomotion::openloop {
namespace {

OpenLoopSetup openloop_setup(double episode_s, std::size_t batch) {
  OpenLoopSetup setup;
  sim::model::TensegrityModel model = sim::model::load_model_preset("superball-openloop");
  const auto orientation =
      sim::world::face_down_orientation(model, sim::world::first_equilateral_face(model));
  setup.robot =
      sim::world::RobotPlacement{std::move(model), sim::geometry::Vec3{0.0, 0.0, 0.7}, orientation};
  setup.episode_s = episode_s;
  setup.batch = batch;
  setup.threads = 2;
  return setup;
}

// `teams` random teams of 24 five-value signals within 0.7-1.1 m.
std::vector<std::vector<coevolution::Genome>> random_teams(std::size_t teams, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<coevolution::Genome>> out(teams);
  for (auto& team : out) {
    for (int m = 0; m < 24; ++m) {
      coevolution::Genome g(5);
      for (double& y : g) y = 0.7 + 0.4 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
      team.push_back(g);
    }
  }
  return out;
}

std::vector<std::vector<const coevolution::Genome*>> pointers(
    const std::vector<std::vector<coevolution::Genome>>& teams) {
  std::vector<std::vector<const coevolution::Genome*>> out;
  for (const auto& team : teams) {
    out.emplace_back();
    for (const auto& g : team) out.back().push_back(&g);
  }
  return out;
}

TEST(OpenLoopEvaluator, BatchedTeamsScoreExactlyAsEachAlone) {
  const auto teams = random_teams(4, 3);
  OpenLoopEvaluator together(openloop_setup(4.0, 4)), alone(openloop_setup(4.0, 1));
  const auto batched = together.run(pointers(teams));
  const auto single = alone.run(pointers(teams));
  ASSERT_EQ(batched.size(), 4u);
  bool moved = false;
  for (std::size_t t = 0; t < 4; ++t) {
    EXPECT_EQ(batched[t].distance_m, single[t].distance_m) << "team " << t;
    EXPECT_EQ(batched[t].infeasible, single[t].infeasible) << "team " << t;
    EXPECT_EQ(batched[t].score_m, batched[t].infeasible ? 0.0 : batched[t].distance_m);
    moved = moved || batched[t].distance_m > 0.01;
  }
  EXPECT_TRUE(moved) << "no team moved: the test would be empty";
  EXPECT_EQ(together.episodes(), 4u);
}

TEST(OpenLoopEvaluator, AShareOfABatchOnItsNoiseStreamsScoresAsInTheWholeBatch) {
  // What an MPI worker does: teams 2-3 of a batch of 4, as robots 2-3 of that batch.
  const auto teams = random_teams(4, 11);
  OpenLoopSetup setup = openloop_setup(3.0, 4);
  setup.actuation_noise_percent = 30.0;
  OpenLoopEvaluator whole(setup), share(setup);
  const auto all = whole.run(pointers(teams));
  auto tail = pointers(teams);
  tail.erase(tail.begin(), tail.begin() + 2);
  const auto part = share.score_robots(tail, 2);
  ASSERT_EQ(part.size(), 2u);
  EXPECT_EQ(part[0].distance_m, all[2].distance_m);
  EXPECT_EQ(part[1].distance_m, all[3].distance_m);
  // On the wrong streams the noise differs, and so does the motion.
  const auto wrong = share.score_robots(tail, 0);
  EXPECT_NE(wrong[0].distance_m, all[2].distance_m);
  EXPECT_EQ(share.episodes(), 0u) << "shares are counted by whoever asked for them";
}

TEST(OpenLoopEvaluator, ASignalOutsideTheMotorsRangeIsRejected) {
  auto teams = random_teams(1, 1);
  teams[0][3][2] = 1.3;
  OpenLoopEvaluator evaluator(openloop_setup(1.0, 1));
  EXPECT_THROW(evaluator.run(pointers(teams)), std::invalid_argument);
}

TEST(OpenLoopCoevolution, AShortRunOnTheRealModelBeatsItsFirstGeneration) {
  OpenLoopEvaluator evaluator(openloop_setup(10.0, 12));
  coevolution::CoevolutionSpec spec;
  spec.agents = 24;
  spec.population_size = 6;
  spec.replaced = 3;
  spec.teams_per_generation = 12;
  spec.genes = 5;
  spec.gene_min = 0.7;
  spec.gene_max = 1.1;
  spec.seed = 5;
  coevolution::Coevolution learner(spec);
  const auto score = evaluator.as_team_evaluator();
  const double first = learner.step(score).best_score;
  double last_mean = 0.0;
  for (int g = 1; g < 8; ++g) last_mean = learner.step(score).mean_score;
  EXPECT_GT(learner.best_score(), first) << "8 generations of 12 ten-second episodes";
  EXPECT_GT(last_mean, 0.0);
  EXPECT_EQ(evaluator.episodes(), 8u * 12u);
}

}  // namespace
}  // namespace icosa::coordination::locomotion::openloop
