// The RIS experiment kinds: registration, parameter errors, determinism, and the defining
// results on small problems (D+RIS learns exactly what D learns; D beats G).
#include <gtest/gtest.h>

#include "coordination/experiments/experiment_kind.hpp"
#include "coordination/stateless/stateless_experiments.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::coordination::stateless {
namespace {

sim::config::YamlField params_of(const std::string& text) {
  return sim::config::YamlField::load_string(text, "test.yaml").child("params");
}

experiments::RunResult run(const experiments::ExperimentKind& kind, const std::string& variant,
                           std::uint64_t seed) {
  experiments::RunContext context;
  context.variant = variant;
  context.seed = seed;
  return kind.run(context);
}

const experiments::Curve& curve(const experiments::RunResult& result, const std::string& name) {
  for (const experiments::Curve& c : result.curves) {
    if (c.name == name) return c;
  }
  throw std::runtime_error("no curve " + name);
}

class StatelessExperiments : public ::testing::Test {
 protected:
  void SetUp() override { register_stateless_experiments(); }
};

TEST_F(StatelessExperiments, KindsAreRegistered) {
  const auto names = experiments::experiment_kind_names();
  for (const char* kind : {"bar_ris", "abstract_ris", "stochastic_ris"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), kind), names.end()) << kind;
  }
}

TEST_F(StatelessExperiments, BadParamsNameTheField) {
  for (const std::string& text :
       {std::string("params: {capacity: -1}\n"), std::string("params: {variants: [D, X]}\n"),
        std::string("params: {agentz: 3}\n"), std::string("params: {information_levels: [2]}\n")}) {
    try {
      experiments::make_experiment_kind("bar_ris", params_of(text));
      FAIL() << text;
    } catch (const sim::config::ConfigError& error) {
      EXPECT_NE(std::string(error.what()).find("test.yaml"), std::string::npos) << error.what();
    }
  }
  EXPECT_THROW(
      experiments::make_experiment_kind("abstract_ris", params_of("params: {layout: ring}\n")),
      sim::config::ConfigError);
}

TEST_F(StatelessExperiments, MisspeltKeyIsRefusedNamingItAndTheKeyMeant) {
  for (const char* kind : {"bar_ris", "abstract_ris", "stochastic_ris"}) {
    try {
      experiments::make_experiment_kind(kind,
                                        params_of("params:\n  episodes: 10\n  epsilonn: 0.1\n"));
      FAIL() << kind;
    } catch (const sim::config::ConfigError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("test.yaml:3:3: field 'params.epsilonn': unknown parameter (did you "
                             "mean 'epsilon'?"),
                std::string::npos)
          << message;
    }
  }
}

TEST_F(StatelessExperiments, BarDPlusRisLearnsExactlyWhatDLearnsAndBeatsG) {
  const auto kind = experiments::make_experiment_kind(
      "bar_ris", params_of("params: {agents: 60, capacity: 4, episodes: 400, eval_every: 20,\n"
                           "  epsilon_decay: 0.99, information_levels: [0.1, 1.0]}\n"));
  EXPECT_EQ(kind->variants(), (std::vector<std::string>{"D", "D+RIS", "G", "D-random"}));
  const experiments::RunResult d = run(*kind, "D", 5);
  const experiments::RunResult ris = run(*kind, "D+RIS", 5);
  const experiments::RunResult g = run(*kind, "G", 5);
  EXPECT_EQ(curve(d, "learning").y, curve(ris, "learning").y)
      << "on its RIS the partial D is the full D, so the same seed learns the same";
  EXPECT_NEAR(ris.metrics.at("information_fraction"), 1.0 / 7.0, 1e-12);
  EXPECT_NEAR(curve(ris, "information").x.at(0), 1.0 / 7.0, 1e-12);
  EXPECT_GT(d.metrics.at("final_G"), g.metrics.at("final_G") + 1.0);
  // The bar's best week keeps 6 days at capacity: G* = 6 * 4 / e.
  EXPECT_GT(d.metrics.at("final_G"), 0.95 * 6 * 4 / std::exp(1.0));
  // Random information: one curve point per level; a random 1 of 7 days is much worse.
  const experiments::RunResult random = run(*kind, "D-random", 5);
  const experiments::Curve& info = curve(random, "information");
  ASSERT_EQ(info.x.size(), 2u);
  EXPECT_NEAR(info.x[0], 1.0 / 7.0, 1e-12);
  EXPECT_NEAR(info.x[1], 1.0, 1e-12);
  EXPECT_LT(info.y[0], d.metrics.at("final_G") - 1.0);
  EXPECT_NEAR(info.y[1], d.metrics.at("final_G"), 0.5) << "100 % random information is D";
  // Deterministic in the seed.
  EXPECT_EQ(curve(run(*kind, "D", 5), "learning").y, curve(d, "learning").y);
}

TEST_F(StatelessExperiments, AbstractDPlusRisMatchesDWithLittleInformation) {
  const auto kind = experiments::make_experiment_kind(
      "abstract_ris",
      params_of("params: {width: 30, height: 30, cell_size: 3, beta: 5, pois: 6, agents: 6,\n"
                "  poi_value_max: 3, episodes: 400, eval_every: 20, epsilon_decay: 0.995,\n"
                "  variants: [D, D+RIS, G]}\n"));
  const experiments::RunResult d = run(*kind, "D", 3);
  const experiments::RunResult ris = run(*kind, "D+RIS", 3);
  const experiments::RunResult g = run(*kind, "G", 3);
  EXPECT_EQ(curve(d, "learning").y, curve(ris, "learning").y)
      << "agents stand at cell centres, where D on the RIS is exactly D";
  EXPECT_LT(ris.metrics.at("information_fraction"), 0.5);
  EXPECT_GT(d.metrics.at("final_G"), g.metrics.at("final_G"));
  EXPECT_GT(d.metrics.at("pois_observed"), 4.0);
}

TEST_F(StatelessExperiments, StochasticLearnsAndRisStaysCloseToD) {
  const auto kind = experiments::make_experiment_kind(
      "stochastic_ris",
      params_of("params: {width: 30, height: 30, cell_size: 3, beta: 5, pois: 5, agents: 5,\n"
                "  targets_per_axis: 4, decisions: 4, episodes: 300, eval_every: 25,\n"
                "  eval_episodes: 2, ris_samples: 5, variants: [D, D+RIS, G]}\n"));
  const experiments::RunResult d = run(*kind, "D", 2);
  const experiments::RunResult ris = run(*kind, "D+RIS", 2);
  const auto& learning = curve(d, "learning").y;
  ASSERT_GE(learning.size(), 4u);
  EXPECT_GT(d.metrics.at("final_G"), learning.front()) << "learning improves the greedy policy";
  EXPECT_GT(ris.metrics.at("final_G"), 0.8 * d.metrics.at("final_G"));
  EXPECT_LT(ris.metrics.at("information_fraction"), 0.6);
}

}  // namespace
}  // namespace icosa::coordination::stateless
