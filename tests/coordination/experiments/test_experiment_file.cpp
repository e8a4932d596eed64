// Experiment files: fields, defaults, errors naming file:line:field, the kind check and
// the fingerprint (what changes it and what does not).
#include "coordination/experiments/experiment_file.hpp"

#include <gtest/gtest.h>

#include "sim/config/config_error.hpp"
#include "tests/coordination/experiments/noisy_curve_kind.hpp"

namespace icosa::coordination::experiments {
namespace {

class ExperimentFileTest : public ::testing::Test {
 protected:
  void SetUp() override { testing::register_noisy_curve_kind(); }
};

std::string error_of(const std::string& text) {
  try {
    parse_experiment_file(text, "exp.yaml");
  } catch (const sim::config::ConfigError& error) {
    return error.what();
  }
  return "no error";
}

TEST_F(ExperimentFileTest, ReadsEveryField) {
  const ExperimentFile file = parse_experiment_file(
      "kind: noisy_curve\ndescription: a test\nruns: 7\nseed: 42\nthreads: 3\n"
      "params:\n  points: 9\n",
      "exp.yaml");
  EXPECT_EQ(file.kind, "noisy_curve");
  EXPECT_EQ(file.description, "a test");
  EXPECT_EQ(file.runs, 7);
  EXPECT_EQ(file.seed, 42u);
  EXPECT_EQ(file.threads, 3);
  EXPECT_EQ(file.params.child("points").as<int>(), 9);
  EXPECT_EQ(file.params.path(), "params");
  EXPECT_EQ(file.fingerprint.size(), 16u);
}

TEST_F(ExperimentFileTest, DefaultsWhenOnlyKindIsGiven) {
  const ExperimentFile file = parse_experiment_file("kind: noisy_curve\n", "exp.yaml");
  EXPECT_EQ(file.runs, 20);
  EXPECT_EQ(file.seed, 1u);
  EXPECT_EQ(file.threads, 0);
  EXPECT_TRUE(file.params.is_map());
  EXPECT_EQ(file.params.size(), 0u);
}

TEST_F(ExperimentFileTest, UnknownKindListsTheKnownOnes) {
  const std::string error = error_of("runs: 2\nkind: no_such_kind\n");
  EXPECT_NE(error.find("exp.yaml:2:"), std::string::npos) << error;
  EXPECT_NE(error.find("no_such_kind"), std::string::npos) << error;
  EXPECT_NE(error.find("noisy_curve"), std::string::npos) << error;
}

TEST_F(ExperimentFileTest, BadFieldsNameFileLineAndField) {
  std::string error = error_of("kind: noisy_curve\nruns: many\n");
  EXPECT_NE(error.find("exp.yaml:2:"), std::string::npos) << error;
  EXPECT_NE(error.find("'runs'"), std::string::npos) << error;
  error = error_of("kind: noisy_curve\nruns: 0\n");
  EXPECT_NE(error.find("at least 1"), std::string::npos) << error;
  error = error_of("kind: noisy_curve\nseed: -4\n");
  EXPECT_NE(error.find("'seed'"), std::string::npos) << error;
  error = error_of("kind: noisy_curve\nthreads: -1\n");
  EXPECT_NE(error.find("'threads'"), std::string::npos) << error;
  error = error_of("kind: noisy_curve\nrnus: 3\n");
  EXPECT_NE(error.find("exp.yaml:2:"), std::string::npos) << error;
  EXPECT_NE(error.find("'rnus'"), std::string::npos) << error;
  error = error_of("kind: noisy_curve\nparams: [1, 2]\n");
  EXPECT_NE(error.find("'params'"), std::string::npos) << error;
  error = error_of("runs: 3\n");
  EXPECT_NE(error.find("missing field 'kind'"), std::string::npos) << error;
  error = error_of("");
  EXPECT_NE(error.find("empty"), std::string::npos) << error;
}

TEST_F(ExperimentFileTest, MissingFileIsAConfigError) {
  EXPECT_THROW(load_experiment_file("/nonexistent/exp.yaml"), sim::config::ConfigError);
}

TEST_F(ExperimentFileTest, FingerprintFollowsKindSeedAndParamsOnly) {
  auto print = [](const std::string& text) {
    return parse_experiment_file(text, "exp.yaml").fingerprint;
  };
  const std::string base = print("kind: noisy_curve\nseed: 1\nparams: {points: 5}\n");
  // Layout, comments, runs, threads and description do not change what a run computes.
  EXPECT_EQ(base, print("# comment\nkind: noisy_curve\nruns: 40\nthreads: 2\ndescription: x\n"
                        "seed: 1\nparams:\n  points: 5   # five\n"));
  EXPECT_NE(base, print("kind: noisy_curve\nseed: 2\nparams: {points: 5}\n"));
  EXPECT_NE(base, print("kind: noisy_curve\nseed: 1\nparams: {points: 6}\n"));
  EXPECT_NE(base, print("kind: noisy_curve\nseed: 1\nparams: {points: 5, noise: 0.5}\n"));
}

}  // namespace
}  // namespace icosa::coordination::experiments
