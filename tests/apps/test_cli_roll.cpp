// `icosa learn roll`: the run folder, refusal to overwrite a run, one-line errors.
#include <gtest/gtest.h>

#include <cmath>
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

// The number after `key: ` in `text` (NaN when absent).
double number_after(const std::string& text, const std::string& key) {
  const auto at = text.find(key + ": ");
  return at == std::string::npos ? std::nan("") : std::stod(text.substr(at + key.size() + 2));
}

TEST(CliRoll, TheLearnedPolicyPlaysHeadlessToItsLearningScore) {
  TemporaryDirectory dir;
  const auto run = dir.path() / "run";
  ASSERT_EQ(run_icosa({"learn", "roll", quick_roll(), "--out", run.string()}).exit_code, 0);
  const std::string policy = icosa::testing::read_text(run / "best_policy.yaml");
  const double learned = number_after(policy, "episode_score_m");
  ASSERT_GT(learned, 0.1);
  // The quick file's episodes are 5 s; icosa sim starts the robot where learning does.
  const auto out = dir.path() / "play";
  const CommandResult played = run_icosa({"sim", "--policy", (run / "best_policy.yaml").string(),
                                          "--time", "5", "--out", out.string()});
  ASSERT_EQ(played.exit_code, 0) << describe(played);
  const std::string final_json = icosa::testing::read_text(out / "final.json");
  EXPECT_NEAR(number_after(final_json, "\"distance_m\""), learned, 1e-9)
      << final_json.substr(0, 200);
  EXPECT_TRUE(contains(final_json, "\"infeasible\": false"));
}

TEST(CliRoll, ABadPolicyFileNamesFileLineAndField) {
  TemporaryDirectory dir;
  const std::string few = write_file(dir.path() / "few.yaml",
                                     "kind: openloop\nmodel: superball-openloop\nperiod_s: 4\n"
                                     "signals:\n  - [0.8, 0.9]\n");
  expect_user_error(
      run_icosa({"sim", "--policy", few, "--time", "1", "--out", (dir.path() / "o").string()}),
      {few, "1 signals", "24 muscles"});
  std::string signals = "signals:\n  - [1.5]\n";  // beyond the motor's 1.1 m
  for (int m = 1; m < 24; ++m) signals += "  - [0.9]\n";
  const std::string range =
      write_file(dir.path() / "range.yaml",
                 "kind: openloop\nmodel: superball-openloop\nperiod_s: 4\n" + signals);
  expect_user_error(run_icosa({"sim", "--policy", range, "--out", (dir.path() / "o").string()}),
                    {range, "outside the motor's range"});
  const std::string no_period = write_file(dir.path() / "p.yaml",
                                           "kind: openloop\nmodel: superball-openloop\n"
                                           "signals: [[0.9]]\n");
  expect_user_error(run_icosa({"sim", "--policy", no_period}), {no_period, "period_s"});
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

TEST(CliRoll, AnUnknownKindListsTheKnownOnes) {
  TemporaryDirectory dir;
  const std::string policy = write_file(dir.path() / "walk.yaml", "kind: walk\n");
  expect_user_error(
      run_icosa({"sim", "--policy", policy, "--time", "1", "--out", (dir.path() / "o").string()}),
      {policy + ": kind walk is not a policy (openloop, flop_roll)"});
  const std::string experiment = write_file(dir.path() / "hop.yaml", "kind: hop\n");
  expect_user_error(run_icosa({"learn", "roll", experiment}),
                    {experiment + ": kind hop is not a rolling experiment (openloop_roll or "
                                  "flop_roll)"});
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
