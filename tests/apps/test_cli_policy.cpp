// `icosa policy analyze`: the files of a policy's analysis, its episode equal to `icosa sim
// --policy`'s (and to that of --episode-only, which plays nothing else), and one-line errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/apps/cli_test_support.hpp"
#include "tests/apps/csv_table.hpp"

namespace icosa::cli_testing {
namespace {

using icosa::testing::CommandResult;
using icosa::testing::read_text;

std::string learned_policy(const std::filesystem::path& dir) {
  const auto run = dir / "run";
  const CommandResult learned =
      run_icosa({"learn", "roll",
                 std::string(ICOSA_SOURCE_DIR) + "/config/experiments/quick/openloop_roll.yaml",
                 "--out", run.string()});
  EXPECT_EQ(learned.exit_code, 0) << describe(learned);
  return (run / "best_policy.yaml").string();
}

// `icosa policy analyze --episode-only` of `policy` (5 s) beside its full analysis in `full`:
// the same episode (timeline, muscle profiles, summary), nothing else played.
void expect_episode_only_plays_the_same_episode(const std::string& policy,
                                                const std::filesystem::path& full,
                                                const std::filesystem::path& out) {
  const CommandResult analyzed = run_icosa(
      {"policy", "analyze", policy, "--time", "5", "--episode-only", "--out", out.string()});
  ASSERT_EQ(analyzed.exit_code, 0) << describe(analyzed);
  EXPECT_FALSE(contains(analyzed.err, "one muscle disabled")) << analyzed.err;
  EXPECT_FALSE(contains(analyzed.err, "robustness")) << analyzed.err;
  EXPECT_EQ(read_text(out / "timeline.csv"), read_text(full / "timeline.csv"));
  const CsvTable muscles(read_text(out / "muscles.csv"));
  const CsvTable full_muscles(read_text(full / "muscles.csv"));
  ASSERT_EQ(muscles.rows().size(), full_muscles.rows().size());
  for (std::size_t m = 0; m < muscles.rows().size(); ++m) {
    for (const char* column :
         {"signal_min_m", "mean_length_m", "max_tension_n", "mean_motor_power_w"}) {
      EXPECT_EQ(muscles.rows()[m].text(column), full_muscles.rows()[m].text(column)) << column;
    }
    for (const char* column :
         {"motor_stopped_distance_m", "motor_stopped_infeasible", "cable_cut_distance_m"}) {
      EXPECT_EQ(muscles.rows()[m].text(column), "") << column << " not played";
    }
  }
  EXPECT_EQ(lines_of(read_text(out / "robustness.csv")),
            std::vector<std::string>{lines_of(read_text(full / "robustness.csv"))[0]})
      << "the header alone";
  auto full_summary = nlohmann::json::parse(read_text(full / "summary.json"));
  ASSERT_TRUE(full_summary.contains("robustness"));
  full_summary.erase("robustness");
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "summary.json")), full_summary)
      << "the same summary, but for the robustness figures";
}

TEST(CliPolicy, AnalyzeWritesItsFilesAndPlaysTheEpisodeOfIcosaSim) {
  TemporaryDirectory dir;
  const std::string policy = learned_policy(dir.path());
  const auto out = dir.path() / "analysis";
  const CommandResult analyzed =
      run_icosa({"policy", "analyze", policy, "--time", "5", "--runs", "2", "--out", out.string()},
                {}, std::chrono::seconds(120));
  ASSERT_EQ(analyzed.exit_code, 0) << describe(analyzed);
  EXPECT_TRUE(contains(analyzed.err, "one muscle disabled")) << analyzed.err;
  for (const char* name :
       {"muscles.csv", "timeline.csv", "robustness.csv", "summary.json", "analysis.gp"}) {
    EXPECT_TRUE(std::filesystem::exists(out / name)) << name;
  }
  const auto muscles = lines_of(read_text(out / "muscles.csv"));
  ASSERT_EQ(muscles.size(), 25u) << "a header and 24 muscles";
  EXPECT_EQ(muscles[0].rfind("muscle,signal_min_m,signal_max_m", 0), 0u) << muscles[0];
  EXPECT_EQ(lines_of(read_text(out / "timeline.csv")).size(), 102u) << "0-5 s every 0.05 s";
  const auto robustness = lines_of(read_text(out / "robustness.csv"));
  ASSERT_EQ(robustness.size(), 7u);
  EXPECT_EQ(robustness[2].rfind("noise 10%,10,0,0,2,", 0), 0u) << robustness[2];

  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  const auto sim_out = dir.path() / "sim";
  ASSERT_EQ(
      run_icosa({"sim", "--policy", policy, "--time", "5", "--out", sim_out.string()}).exit_code,
      0);
  const auto final_state = nlohmann::json::parse(read_text(sim_out / "final.json"));
  EXPECT_EQ(summary.at("distance_m").get<double>(),
            final_state.at("robots").at(0).at("distance_m").get<double>());
  EXPECT_GT(summary.at("max_tension_n").get<double>(), summary.at("mean_tension_n").get<double>());
  expect_episode_only_plays_the_same_episode(policy, out, dir.path() / "episode_only");
}

TEST(CliPolicy, ErrorsAreOneLine) {
  TemporaryDirectory dir;
  expect_user_error(run_icosa({"policy", "analyze", (dir.path() / "none.yaml").string()}),
                    {"none.yaml"});
  const std::string two =
      write_file(dir.path() / "two.yaml",
                 "robots: [{model: superball-openloop}, {model: superball-openloop}]\n");
  const std::string policy = learned_policy(dir.path());
  expect_user_error(run_icosa({"policy", "analyze", policy, "--world", two}), {two, "one robot"});
}

TEST(CliPolicy, Help) {
  const CommandResult help = run_icosa({"policy", "analyze", "--help"});
  EXPECT_EQ(help.exit_code, 0) << describe(help);
  for (const char* part :
       {"--world", "--time", "--runs", "--episode-only", "Figure 4.9", "incline"}) {
    EXPECT_TRUE(contains(help.out, part)) << part;
  }
}

std::string shipped(const char* name) {
  return std::string(ICOSA_SOURCE_DIR) + "/config/policies/" + name;
}

TEST(CliPolicy, TrialsWriteOneRowPerTrialAndTheirPaths) {
  TemporaryDirectory dir;
  const auto out = dir.path() / "trials";
  const CommandResult ran = run_icosa({"policy", "trials", shipped("flop_roll.yaml"), "--group",
                                       "impulses", "--group", "targets", "--out", out.string()},
                                      {}, std::chrono::seconds(120));
  ASSERT_EQ(ran.exit_code, 0) << describe(ran);
  const std::string csv = read_text(out / "trials.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << "a header and three trials:\n" << csv;
  EXPECT_TRUE(contains(csv, "two sideways pushes"));
  EXPECT_TRUE(contains(csv, "three targets"));
  const std::string paths = read_text(out / "paths.csv");
  EXPECT_EQ(std::count(paths.begin(), paths.end(), '\n'), 1 + 3 * 241) << "every 0.25 s of 60 s";
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_EQ(summary.at("gained_m_per_min").at("impulses").at("trials").get<int>(), 2);
  EXPECT_TRUE(contains(ran.out, "results in"));
}

TEST(CliPolicy, TrialsOnAChangedRobot) {
  TemporaryDirectory dir;
  const auto run_on = [&](const std::string& overrides, const std::string& name) {
    return run_icosa({"policy", "trials", shipped("flop_roll.yaml"), "--group", "targets",
                      "--model-overrides", overrides, "--out", (dir.path() / name).string()},
                     {}, std::chrono::seconds(120));
  };
  expect_user_error(run_on("{contact: {friction_at: rolling}}", "bad"),
                    {"--model-overrides", "friction_at must be axis or surface"});
  const CommandResult as_is = run_on("{}", "as_is"),
                      slow = run_on("{motor: {speed_m_s: 0.05}}", "slow");
  ASSERT_EQ(slow.exit_code, 0) << describe(slow);
  const auto gained = [&](const std::string& name) {
    return nlohmann::json::parse(read_text(dir.path() / name / "summary.json"))
        .at("gained_m_per_min")
        .at("targets")
        .at("mean")
        .get<double>();
  };
  EXPECT_LT(gained("slow"), 0.5 * gained("as_is")) << "a quarter of the motor speed rolls slower";
}

TEST(CliPolicy, FlopAndRollNeedsAGoalAndOpenLoopRefusesOne) {
  expect_user_error(run_icosa({"sim", "--policy", shipped("flop_roll.yaml"), "--time", "1"}),
                    {"flop_roll.yaml", "--goal"});
  expect_user_error(
      run_icosa({"sim", "--policy", shipped("openloop_roll.yaml"), "--goal", "3,4", "--time", "1"}),
      {"openloop_roll.yaml", "--goal"});
  expect_user_error(
      run_icosa({"sim", "--policy", shipped("flop_roll.yaml"), "--goal", "3;4", "--time", "1"}),
      {"--goal '3;4'", "X,Y"});
  expect_user_error(run_icosa({"policy", "trials", shipped("openloop_roll.yaml")}),
                    {"openloop_roll.yaml", "kind"});
}

TEST(CliPolicy, SimRollsAFlopRollPolicyToItsGoalAndStops) {
  TemporaryDirectory dir;
  const CommandResult ran =
      run_icosa({"sim", "--policy", shipped("flop_roll.yaml"), "--goal", "-3,2", "--goal", "-3,-2",
                 "--tolerance", "0.6", "--time", "60", "--out", dir.path().string()});
  ASSERT_EQ(ran.exit_code, 0) << describe(ran);
  const auto robot = nlohmann::json::parse(read_text(dir.path() / "final.json")).at("robots").at(0);
  EXPECT_EQ(robot.at("waypoints_passed").get<int>(), 2) << robot.dump();
  EXPECT_TRUE(robot.at("reached").get<bool>());
  EXPECT_NEAR(robot.at("distance_to_goal_m").at("start").get<double>(), std::hypot(3.0, 2.0), 0.05);
  EXPECT_LT(robot.at("distance_to_goal_m").at("end").get<double>(), 1.2)
      << "it stopped within 0.6 m, and stays about there";
}

}  // namespace
}  // namespace icosa::cli_testing
