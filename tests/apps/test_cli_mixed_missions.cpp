// Missions with robots from elsewhere: a C robot on Cyclone DDS joins the POI mission and is
// assigned, routed and counted; a second publisher of one robot's state is reported as a
// conflict; a mission split over two world processes (one clock source) coordinates the
// robots of both; external robots need the wall clock.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

using icosa::testing::ChildProcess;
using icosa::testing::CommandResult;
using icosa::testing::read_text;

const std::string kCycloneRobot = ICOSA_CYCLONE_ROBOT;

nlohmann::json robot_entry(const nlohmann::json& summary, int id) {
  for (const auto& robot : summary.at("robots")) {
    if (robot.at("robot_id").get<int>() == id) return robot;
  }
  return nullptr;
}

TEST(CliMixedMission, ACycloneRobotIsAssignedRoutedAndCounted) {
  TemporaryDirectory dir;
  const auto summary = dir.path() / "summary.json";
  const std::string file = shipped_mission(
      "poi_mission_cyclone", dir.path(), summary,
      {{"duration_s: 90", "duration_s: 35"},
       {"runs/poi_mission_cyclone/router.json", (dir.path() / "router.json").string()}});
  // 1 m/s: it reaches the POI it is given within the 35 s.
  ChildProcess robot({kCycloneRobot, "--robot-id", "10", "--start", "15,15.5", "--speed", "1",
                      "--duration", "60"});
  const CommandResult ran =
      run_icosa({"run", file, "--duration", "80"}, {}, std::chrono::seconds(100));
  robot.send_signal(SIGTERM);
  EXPECT_EQ(robot.wait(), 0) << robot.stderr_text();
  ASSERT_EQ(ran.exit_code, 0) << describe(ran);
  EXPECT_TRUE(contains(robot.stdout_text(), "goal (")) << robot.stdout_text();

  const auto seen = nlohmann::json::parse(read_text(summary));
  const auto cyclone = robot_entry(seen, 10);
  ASSERT_FALSE(cyclone.is_null()) << seen.dump(1);
  EXPECT_FALSE(cyclone.at("assignments").empty()) << "the coordinator assigned it a POI";
  EXPECT_GE(cyclone.at("paths").get<int>(), 1) << "the router planned for it";
  EXPECT_GT(cyclone.at("distance_m").get<double>(), 5.0) << "it followed its goals";
  EXPECT_FALSE(cyclone.at("reached_assigned").empty()) << cyclone.dump(1);
  // And the score counts it: a POI first observed by robot 10 (within beta of its end).
  EXPECT_GE(seen.at("pois_ever_observed").get<int>(), 1);
  EXPECT_FALSE(robot_entry(seen, 0).is_null());
  EXPECT_FALSE(robot_entry(seen, 1).is_null());
}

TEST(CliMixedMission, ASecondPublisherOfARobotsStateIsAConflict) {
  TemporaryDirectory dir;
  const std::string file = write_file(dir.path() / "world.yaml",
                                      "clock: wall\n"
                                      "components:\n"
                                      "  - type: world\n"
                                      "    name: world\n"
                                      "    params: {world_file: " +
                                          source("config/worlds/poi_field.yaml") +
                                          ", simulate: [0, 1], state_rate_hz: 10}\n");
  BackgroundContainer world(file, 30.0);
  ASSERT_TRUE(world.wait_until_running()) << world.describe();
  // Another robot claims id 1.
  ChildProcess impostor({kCycloneRobot, "--robot-id", "1", "--start", "5,5", "--duration", "20"});
  const bool reported = icosa::testing::wait_until(
      [&] { return contains(world.stderr_text(), "robot id conflict"); }, std::chrono::seconds(15));
  impostor.send_signal(SIGTERM);
  impostor.wait();
  const CommandResult nodes = run_icosa({"node", "list", "--wait", "1"});
  EXPECT_EQ(world.stop(SIGINT), 0);
  ASSERT_TRUE(reported) << world.describe();
  EXPECT_TRUE(contains(world.stderr_text(), "simulates robot 1")) << world.describe();
  EXPECT_TRUE(contains(world.stderr_text(), "simulates robots 0, 1")) << world.describe();
  EXPECT_TRUE(contains(nodes.out, "error: robot id conflict")) << nodes.out;
}

TEST(CliMixedMission, TwoWorldProcessesMakeOneMission) {
  TemporaryDirectory dir;
  const auto summary = dir.path() / "summary.json";
  const std::string a = shipped_mission(
      "poi_mission_split/world_a", dir.path(), "",
      {{"duration_s: 120", "duration_s: 20"},
       {"runs/poi_mission_split/summary.json", summary.string()},
       {"runs/poi_mission_split/router.json", (dir.path() / "router.json").string()}});
  const std::filesystem::path b_dir = dir.path() / "b";
  std::filesystem::create_directories(b_dir);
  const std::string b = shipped_mission("poi_mission_split/world_b", b_dir, "",
                                        {{"duration_s: 120", "duration_s: 20"}});
  BackgroundContainer second(b, 90.0);
  const CommandResult first =
      run_icosa({"run", a, "--duration", "80"}, {}, std::chrono::seconds(100));
  ASSERT_EQ(first.exit_code, 0) << describe(first);
  // The follower ends when the clock it follows reaches its duration.
  ASSERT_TRUE(icosa::testing::wait_until(
      [&] { return contains(second.stdout_text(), "the world's duration ended"); },
      std::chrono::seconds(20)))
      << second.describe();
  const auto seen = nlohmann::json::parse(read_text(summary));
  ASSERT_EQ(seen.at("robots").size(), 6u) << seen.dump(1);
  for (int id = 0; id < 6; ++id) {
    const auto robot = robot_entry(seen, id);
    ASSERT_FALSE(robot.is_null()) << id;
    EXPECT_FALSE(robot.at("assignments").empty()) << "robot " << id << " was coordinated";
    EXPECT_GE(robot.at("paths").get<int>(), 1) << "robot " << id << " was routed";
  }
  double far = 0.0;
  for (int id = 3; id < 6; ++id)
    far = std::max(far, robot_entry(seen, id).at("distance_m").get<double>());
  EXPECT_GT(far, 3.0) << "the second world's robots roll";
  EXPECT_TRUE(contains(second.stderr_text(), "follows the mission's clock")) << second.describe();
}

TEST(CliMixedMission, ExternalRobotsNeedTheWallClock) {
  TemporaryDirectory dir;
  const std::string file =
      write_file(dir.path() / "fast.yaml",
                 "clock: wall\n"
                 "components:\n"
                 "  - type: world\n"
                 "    params: {external_robot_ids: [10], real_time_factor: 0}\n");
  const CommandResult ran = run_icosa({"run", file, "--duration", "5"});
  expect_user_error(ran, {"real_time_factor", "external robots"});
}

}  // namespace
}  // namespace icosa::cli_testing
