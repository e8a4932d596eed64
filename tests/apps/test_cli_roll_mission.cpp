// `icosa run config/missions/roll_openloop.yaml`: the shipped policy rolls the robot over DDS
// (world component in lockstep with the openloop_locomotion component), and the distance seen
// on robot_state is the headless `icosa sim --policy` distance, to the last digit (on
// --state ground_truth: the headless run reads the truth; docs/results.md's Sensing section
// compares the two).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

using icosa::testing::CommandResult;
using icosa::testing::read_text;

TEST(CliRollMission, TheShippedPolicyRollsOverDdsAsItDoesHeadless) {
  TemporaryDirectory dir;
  // The shipped mission, 10 simulated seconds.
  const auto summary = dir.path() / "summary.json";
  const std::string file =
      shipped_mission("roll_openloop", dir.path(), summary, {{"duration_s: 60", "duration_s: 10"}});

  const CommandResult ran = run_icosa({"run", file, "--duration", "15", "--state", "ground_truth"},
                                      {}, std::chrono::seconds(60));
  ASSERT_EQ(ran.exit_code, 0) << describe(ran);
  const auto seen = nlohmann::json::parse(read_text(summary));
  ASSERT_EQ(seen.at("end_time_s").get<double>(), 10.0) << "the world reached 10 s within 15 s";

  const auto headless = dir.path() / "headless";
  const CommandResult played = run_icosa(
      {"sim", "--policy", source("config/policies/openloop_roll.yaml"), "--world",
       source("config/worlds/roll_openloop.yaml"), "--time", "10", "--out", headless.string()});
  ASSERT_EQ(played.exit_code, 0) << describe(played);
  const auto final_state = nlohmann::json::parse(read_text(headless / "final.json"));
  const double expected = final_state.at("robots").at(0).at("distance_m").get<double>();
  EXPECT_EQ(seen.at("distance_m").get<double>(), expected);
  EXPECT_GT(expected, 2.0) << "the shipped policy rolls (about 5 m per 10 s)";
}

TEST(CliRollMission, FlopAndRollReachesItsGoalOverDdsAsItDoesHeadless) {
  TemporaryDirectory dir;
  const auto summary = dir.path() / "summary.json";
  const std::string file = shipped_mission(
      "flop_roll", dir.path(), summary,
      {{"duration_s: 60", "duration_s: 12"}, {"goal_m: [12, 6]", "goal_m: [5, -2]"}});

  const CommandResult ran = run_icosa({"run", file, "--duration", "18", "--state", "ground_truth"},
                                      {}, std::chrono::seconds(60));
  ASSERT_EQ(ran.exit_code, 0) << describe(ran);
  const auto seen = nlohmann::json::parse(read_text(summary));
  ASSERT_EQ(seen.at("end_time_s").get<double>(), 12.0) << "the world reached 12 s within 18 s";

  const auto headless = dir.path() / "headless";
  const CommandResult played =
      run_icosa({"sim", "--policy", source("config/policies/flop_roll.yaml"), "--world",
                 source("config/worlds/roll_openloop.yaml"), "--goal", "5,-2", "--time", "12",
                 "--out", headless.string()});
  ASSERT_EQ(played.exit_code, 0) << describe(played);
  const auto robot = nlohmann::json::parse(read_text(headless / "final.json")).at("robots").at(0);
  EXPECT_TRUE(robot.at("reached").get<bool>()) << robot.dump();
  EXPECT_TRUE(seen.at("reached").get<bool>()) << seen.dump();
  // The same control instant (seen as the state's stamp, headless as the world's clock).
  EXPECT_NEAR(seen.at("reached_time_s").get<double>(), robot.at("reached_time_s").get<double>(),
              1e-9);
  EXPECT_EQ(seen.at("distance_to_goal_m").at("start").get<double>(),
            robot.at("distance_to_goal_m").at("start").get<double>());
  EXPECT_EQ(seen.at("distance_to_goal_m").at("end").get<double>(),
            robot.at("distance_to_goal_m").at("end").get<double>())
      << "to the last digit";
  EXPECT_LT(robot.at("distance_to_goal_m").at("end").get<double>(), 1.0);
}

}  // namespace
}  // namespace icosa::cli_testing
