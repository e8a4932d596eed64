// Cooperative coevolution on synthetic cooperative problems with known optima; each fitness
// assignment checked against its definition, historical average against Algorithm 3.
#include "coordination/coevolution/coevolution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace icosa::coordination::coevolution {
namespace {

// A separable cooperative problem: team score -sum over agents and genes of (g - target)^2,
// optimum 0 at every gene equal to its agent's target.
double target_of(std::size_t agent) { return 0.1 + 0.8 * static_cast<double>(agent) / 7.0; }

TeamEvaluator separable() {
  return [](const std::vector<std::vector<const Genome*>>& teams) {
    std::vector<double> scores;
    for (const auto& team : teams) {
      double score = 0.0;
      for (std::size_t a = 0; a < team.size(); ++a) {
        for (const double g : *team[a]) score -= (g - target_of(a)) * (g - target_of(a));
      }
      scores.push_back(score);
    }
    return scores;
  };
}

CoevolutionSpec small_spec(FitnessAssignment assignment, std::uint64_t seed = 1) {
  CoevolutionSpec spec;
  spec.agents = 8;
  spec.population_size = 10;
  spec.teams_per_generation = 30;
  spec.replaced = 5;
  spec.genes = 3;
  spec.assignment = assignment;
  spec.seed = seed;
  return spec;
}

class EveryAssignment : public ::testing::TestWithParam<FitnessAssignment> {};

TEST_P(EveryAssignment, FindsTheOptimumOfASeparableProblem) {
  Coevolution learner(small_spec(GetParam()));
  const double first = learner.step(separable()).best_score;
  for (int g = 1; g < 150; ++g) learner.step(separable());
  EXPECT_GT(learner.best_score(), -0.01)
      << to_string(GetParam()) << " (first generation " << first << ")";
  EXPECT_GT(learner.best_score(), first);
}

TEST_P(EveryAssignment, TheSameSeedGivesTheSameRun) {
  Coevolution a(small_spec(GetParam(), 7)), b(small_spec(GetParam(), 7)),
      c(small_spec(GetParam(), 8));
  std::vector<double> curve_a, curve_b, curve_c;
  for (int g = 0; g < 20; ++g) {
    curve_a.push_back(a.step(separable()).best_score);
    curve_b.push_back(b.step(separable()).best_score);
    curve_c.push_back(c.step(separable()).best_score);
  }
  EXPECT_EQ(curve_a, curve_b);
  EXPECT_NE(curve_a, curve_c);
}

INSTANTIATE_TEST_SUITE_P(Coevolution, EveryAssignment,
                         ::testing::Values(FitnessAssignment::historical_average,
                                           FitnessAssignment::standard, FitnessAssignment::lenient,
                                           FitnessAssignment::hall_of_fame),
                         [](const auto& info) { return to_string(info.param); });

// Records, per genome (by value), every score credited to it.
struct Recorder {
  std::map<Genome, std::vector<double>> credited;
  std::size_t calls = 0;
  TeamEvaluator evaluator() {
    return [this](const std::vector<std::vector<const Genome*>>& teams) {
      ++calls;
      std::vector<double> scores = separable()(teams);
      for (std::size_t t = 0; t < teams.size(); ++t) {
        scores[t] += 0.001 * static_cast<double>(calls * 100 + t);  // every score distinct
        for (const Genome* g : teams[t]) credited[*g].push_back(scores[t]);
      }
      return scores;
    };
  }
};

TEST(HistoricalAverage, SurvivorsKeepAndGrowTheirHistoryNewMembersStartEmpty) {
  CoevolutionSpec spec = small_spec(FitnessAssignment::historical_average);
  spec.mutation.gene_rate = 1.0;  // every copy differs from its parent: genomes name members
  Coevolution learner(spec);
  Recorder recorder;
  for (int g = 0; g < 12; ++g) {
    learner.step(recorder.evaluator());
    const std::size_t k = learner.spec().replaced;
    for (const auto& population : learner.populations()) {
      const std::size_t size = population.size();
      for (std::size_t i = 0; i < size; ++i) {
        const Member& m = population[i];
        if (i >= size - k) {
          // The refilled: copies, mutated, history cleared, fitness MIN (Algorithm 3).
          EXPECT_TRUE(m.history.empty());
          EXPECT_EQ(m.fitness, -std::numeric_limits<double>::infinity());
          continue;
        }
        // A survivor's history is every score its genome was credited while it lived, in
        // order; its fitness is their mean.
        EXPECT_EQ(recorder.credited[m.genome], m.history);
        double sum = 0.0;
        for (const double s : m.history) sum += s;
        if (!m.history.empty()) {
          EXPECT_DOUBLE_EQ(m.fitness, sum / m.history.size());
        }
      }
    }
  }
  // Histories grow past one generation's worth: some survivor was credited in several.
  std::size_t longest = 0;
  for (const auto& population : learner.populations()) {
    for (const Member& m : population) longest = std::max(longest, m.history.size());
  }
  const double per_generation = 30.0 / 10.0;  // teams / population size, on average
  EXPECT_GT(static_cast<double>(longest), 2.0 * per_generation);
}

// A fixed evaluator whose score identifies the team: team t scores t (0..T-1).
TeamEvaluator team_index_scores() {
  return [](const std::vector<std::vector<const Genome*>>& teams) {
    std::vector<double> scores(teams.size());
    for (std::size_t t = 0; t < teams.size(); ++t) scores[t] = static_cast<double>(t);
    return scores;
  };
}

TEST(FitnessAssignment, StandardIsTheMeanAndLenientTheBestOfThisGeneration) {
  for (const auto assignment : {FitnessAssignment::standard, FitnessAssignment::lenient}) {
    CoevolutionSpec spec = small_spec(assignment);
    spec.replaced = 1;
    Coevolution learner(spec);
    learner.step(team_index_scores());
    learner.step(team_index_scores());
    for (const auto& population : learner.populations()) {
      for (std::size_t i = 0; i + 1 < population.size(); ++i) {
        const Member& m = population[i];
        if (m.history.empty()) continue;
        ASSERT_LE(m.history.size(), 30u) << "only this generation's credits";
        double sum = 0.0, best = -1.0;
        for (const double s : m.history) {
          sum += s;
          best = std::max(best, s);
        }
        EXPECT_DOUBLE_EQ(m.fitness,
                         assignment == FitnessAssignment::standard ? sum / m.history.size() : best);
      }
    }
  }
}

TEST(FitnessAssignment, HallOfFameTriesEachMemberInTheBestTeamSoFar) {
  CoevolutionSpec spec = small_spec(FitnessAssignment::hall_of_fame);
  Coevolution learner(spec);
  std::size_t calls = 0;
  std::vector<std::vector<std::vector<const Genome*>>> batches;
  const auto record = [&](const std::vector<std::vector<const Genome*>>& teams) {
    ++calls;
    batches.push_back(teams);
    return separable()(teams);
  };
  const GenerationResult r = learner.step(record);
  ASSERT_EQ(calls, 2u) << "the random teams, then the hall-of-fame trials";
  EXPECT_EQ(r.evaluations, 30u + 8u * 10u);
  const auto& trials = batches[1];
  ASSERT_EQ(trials.size(), 80u);
  // Trial (a, m): the best team's genomes, with agent a's replaced by member m's.
  for (std::size_t a = 0; a < 8; ++a) {
    for (std::size_t b = 0; b < 8; ++b) {
      if (b != a) {
        EXPECT_EQ(*trials[a * 10][b], r.best_genomes[b]);
      }
    }
  }
}

TEST(Mutation, StaysWithinItsBoundsAndStep) {
  CoevolutionSpec spec = small_spec(FitnessAssignment::historical_average);
  spec.mutation = MutationSpec{1.0, 0.05};
  Coevolution learner(spec);
  for (int g = 0; g < 30; ++g) {
    const auto before = learner.populations();
    learner.step(separable());
    for (const auto& population : learner.populations()) {
      for (const Member& m : population) {
        for (const double gene : m.genome) {
          EXPECT_GE(gene, spec.gene_min);
          EXPECT_LE(gene, spec.gene_max);
        }
      }
    }
    // Each refilled member is a copy of a survivor moved by at most step x range per gene.
    for (std::size_t a = 0; a < before.size(); ++a) {
      const auto& now = learner.populations()[a];
      for (std::size_t i = now.size() - spec.replaced; i < now.size(); ++i) {
        const Genome& child = now[i].genome;
        const Genome& parent = now[i - (now.size() - spec.replaced)].genome;
        for (std::size_t j = 0; j < child.size(); ++j) {
          EXPECT_LE(std::abs(child[j] - parent[j]), 0.05 + 1e-12);
        }
      }
    }
  }
}

TEST(Coevolution, ARestoredCheckpointContinuesToTheIdenticalRun) {
  for (const auto assignment :
       {FitnessAssignment::historical_average, FitnessAssignment::hall_of_fame}) {
    const CoevolutionSpec spec = small_spec(assignment, 11);
    Coevolution straight(spec);
    std::vector<double> expected;
    for (int g = 0; g < 10; ++g) expected.push_back(straight.step(separable()).mean_score);
    Coevolution first(spec);
    std::vector<double> resumed;
    for (int g = 0; g < 4; ++g) resumed.push_back(first.step(separable()).mean_score);
    // Through text, as a checkpoint file would be.
    const auto state = nlohmann::json::parse(first.save().dump());
    Coevolution second = Coevolution::restore(spec, state);
    EXPECT_EQ(second.generation(), 4u);
    for (int g = 4; g < 10; ++g) resumed.push_back(second.step(separable()).mean_score);
    EXPECT_EQ(resumed, expected) << to_string(assignment);
    EXPECT_EQ(second.best_score(), straight.best_score());
  }
}

TEST(Coevolution, ImpossibleSpecsNameTheirField) {
  CoevolutionSpec spec;
  spec.replaced = 6;  // more than half of 10
  EXPECT_THROW(Coevolution{spec}, std::invalid_argument);
  try {
    Coevolution{spec};
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("replaced"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fitness_assignment_from("optimistic"), std::invalid_argument);
  EXPECT_EQ(fitness_assignment_from("lenient"), FitnessAssignment::lenient);
}

}  // namespace
}  // namespace icosa::coordination::coevolution
