// The `icosa learn roll` run: interrupted and resumed, it ends with the identical curve.
#include "coordination/locomotion/openloop/openloop_experiment.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/support/test_support.hpp"

namespace icosa::coordination::locomotion::openloop {
namespace {

TEST(OpenLoopExperiment, AnInterruptedRunResumesToTheIdenticalCurve) {
  const auto experiment = load_openloop_experiment(std::string(ICOSA_SOURCE_DIR) +
                                                   "/config/experiments/quick/openloop_roll.yaml");
  const auto root =
      std::filesystem::temp_directory_path() / ("icosa_roll_resume_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  LearningOptions straight;
  straight.out_dir = root / "straight";
  const LearningReport whole = run_openloop_experiment(experiment, straight);
  ASSERT_EQ(whole.generations, 3u);

  std::atomic<bool> stop{false};
  LearningOptions first;
  first.out_dir = root / "resumed";
  first.stop = &stop;
  first.progress = [&](const GenerationLine& line) {
    if (line.generation == 1) stop = true;  // as Ctrl-C after the first generation
  };
  const LearningReport part = run_openloop_experiment(experiment, first);
  EXPECT_TRUE(part.interrupted);
  EXPECT_EQ(part.generations, 1u);
  LearningOptions second;
  second.out_dir = root / "resumed";
  second.resume = true;
  const LearningReport rest = run_openloop_experiment(experiment, second);
  EXPECT_FALSE(rest.interrupted);
  EXPECT_EQ(icosa::testing::read_text(root / "resumed" / "curve.csv"),
            icosa::testing::read_text(root / "straight" / "curve.csv"));
  EXPECT_EQ(icosa::testing::read_text(root / "resumed" / "best_policy.yaml"),
            icosa::testing::read_text(root / "straight" / "best_policy.yaml"));
  std::filesystem::remove_all(root);
}

TEST(OpenLoopExperiment, ModelOverridesChangeTheRobotThatLearns) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("icosa_roll_overrides_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << "kind: openloop_roll\nmodel: superball-openloop\n"
                         "model_overrides: {muscles: {stiffness_n_m: 1000}, motor: "
                         "{tension_limit_n: 500}}\n";
  const OpenLoopExperiment e = load_openloop_experiment(file);
  std::filesystem::remove(file);
  EXPECT_DOUBLE_EQ(e.robot.muscles[7].stiffness_n_m, 1000.0);
  EXPECT_DOUBLE_EQ(e.robot.motor.tension_limit_n, 500.0);
  EXPECT_EQ(e.coevolution.agents, 24u);
  EXPECT_DOUBLE_EQ(e.coevolution.gene_min, e.robot.motor.min_rest_length_m);
}

}  // namespace
}  // namespace icosa::coordination::locomotion::openloop
