// `icosa learn roll`: the run folder, refusal to overwrite a run, one-line errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

using icosa::testing::CommandResult;

std::string quick_roll() {
  return std::string(ICOSA_SOURCE_DIR) + "/config/experiments/quick/openloop_roll.yaml";
}

TEST(CliRoll, AQuickRunWritesItsRunFolder) {
  TemporaryDirectory dir;
  const auto out = dir.path() / "run";
  const CommandResult result = run_icosa({"learn", "roll", quick_roll(), "--out", out.string()});
  ASSERT_EQ(result.exit_code, 0) << describe(result);
  EXPECT_TRUE(contains(result.err, "generation 3 | episodes 24/24")) << result.err;
  for (const char* name :
       {"config.yaml", "curve.csv", "best_policy.yaml", "checkpoint.json", "curve.gp"}) {
    EXPECT_TRUE(std::filesystem::exists(out / name)) << name;
  }
  const std::string curve = icosa::testing::read_text(out / "curve.csv");
  EXPECT_EQ(curve.rfind("generation,episodes,best_m,mean_m,infeasible_fraction,best_so_far_m\n", 0),
            0u)
      << curve;
  EXPECT_EQ(std::count(curve.begin(), curve.end(), '\n'), 4) << "a header and 3 generations";
  const std::string policy = icosa::testing::read_text(out / "best_policy.yaml");
  EXPECT_EQ(std::count(policy.begin(), policy.end(), '['), 24) << "one signal per muscle";
  EXPECT_EQ(icosa::testing::read_text(out / "config.yaml"),
            icosa::testing::read_text(quick_roll()));
  // A second run into the same folder is refused; --resume finds it finished.
  expect_user_error(run_icosa({"learn", "roll", quick_roll(), "--out", out.string()}),
                    {"checkpoint.json", "--resume"});
  const CommandResult again =
      run_icosa({"learn", "roll", quick_roll(), "--out", out.string(), "--resume"});
  EXPECT_EQ(again.exit_code, 0) << describe(again);
  EXPECT_EQ(icosa::testing::read_text(out / "curve.csv"), curve) << "nothing more to do";
}

TEST(CliRoll, BadFieldsNameFileLineAndField) {
  TemporaryDirectory dir;
  const std::string file =
      write_file(dir.path() / "roll.yaml", "kind: openloop_roll\nfitness: optimistic\n");
  expect_user_error(run_icosa({"learn", "roll", file}), {file + ":2:", "fitness", "lenient"});
  const std::string typo = write_file(dir.path() / "typo.yaml", "kind: openloop_roll\nperiod: 4\n");
  expect_user_error(run_icosa({"learn", "roll", typo}), {typo + ":2:", "'period'"});
  const std::string k =
      write_file(dir.path() / "k.yaml", "kind: openloop_roll\npopulation_size: 4\nreplaced: 3\n");
  expect_user_error(run_icosa({"learn", "roll", k}), {k, "replaced"});
}

TEST(CliRoll, Help) {
  const CommandResult help = run_icosa({"learn", "roll", "--help"});
  EXPECT_EQ(help.exit_code, 0) << describe(help);
  for (const char* part : {"--out", "--resume", "coevolution"}) {
    EXPECT_TRUE(contains(help.out, part)) << part;
  }
}

}  // namespace
}  // namespace icosa::cli_testing
