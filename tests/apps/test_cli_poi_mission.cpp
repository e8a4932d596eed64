// `icosa run config/missions/poi_mission.yaml` with three of its robots for 60 s of sim time:
// every part a component on one DDS domain (HELM coordinator, OMPL router, flop-and-roll
// locomotion per robot, Simbody world, mission scorer); the robots roll to the POIs they are
// assigned, around the obstacles, and the run ends with the world.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

using icosa::testing::CommandResult;
using icosa::testing::read_text;

// config/worlds/poi_field.yaml with robots 0, 2 and 4 of its ring (spread around the centre).
std::string three_robot_world(const std::filesystem::path& dir) {
  const std::string world = read_text(source("config/worlds/poi_field.yaml"));
  std::string out;
  int robot = 0;
  std::size_t from = 0;
  while (from < world.size()) {
    const std::size_t end = world.find('\n', from);
    const std::string line = world.substr(from, end == std::string::npos ? end : end - from + 1);
    from = end == std::string::npos ? world.size() : end + 1;
    if (line.find("model: superball-openloop") != std::string::npos && robot++ % 2 != 0) continue;
    out += line;
  }
  return write_file(dir / "three_robots.yaml", out);
}

TEST(CliPoiMission, ThreeRobotsRollToTheirAssignedPoisAroundTheObstacles) {
  TemporaryDirectory dir;
  const auto summary = dir.path() / "summary.json";
  const std::string world = three_robot_world(dir.path());
  const std::string shipped_world = "world_file: " + source("config/worlds/poi_field.yaml");
  const std::string policy = source("config/policies/flop_roll.yaml");
  std::vector<std::pair<std::string, std::string>> edits;
  for (int k = 0; k < 3; ++k) edits.push_back({shipped_world, "world_file: " + world});
  // The world's, its lockstep's, the estimator's and the coordinator's.
  for (int k = 0; k < 4; ++k)
    edits.push_back({"robot_ids: [0, 1, 2, 3, 4, 5]", "robot_ids: [0, 1, 2]"});
  for (int r = 3; r < 6; ++r) {
    edits.push_back({"  - type: flop_roll_locomotion\n    name: roller" + std::to_string(r) +
                         "\n    params: {policy_file: " + policy +
                         ", robot_id: " + std::to_string(r) + ", follow: goal}\n",
                     ""});
  }
  edits.push_back({"duration_s: 120", "duration_s: 60"});
  edits.push_back({"runs/poi_mission/router.json", (dir.path() / "router.json").string()});
  const std::string file = shipped_mission("poi_mission", dir.path(), summary, edits);

  const CommandResult ran =
      run_icosa({"run", file, "--duration", "200"}, {}, std::chrono::seconds(240));
  ASSERT_EQ(ran.exit_code, 0) << describe(ran);
  EXPECT_TRUE(contains(ran.out, "the world's duration ended")) << describe(ran);

  const auto seen = nlohmann::json::parse(read_text(summary));
  EXPECT_GE(seen.at("end_time_s").get<double>(), 59.0);
  EXPECT_EQ(seen.at("pois_total").get<int>(), 8);
  ASSERT_EQ(seen.at("robots").size(), 3u);
  const double beta = seen.at("observation_radius_m").get<double>();
  const std::vector<std::pair<double, double>> pois = {{4, 4},  {26, 4},  {4, 26}, {26, 26},
                                                       {15, 3}, {15, 27}, {3, 15}, {27, 15}};
  int observing_their_poi = 0, reached_assigned = 0;
  for (const auto& robot : seen.at("robots")) {
    ASSERT_FALSE(robot.at("assignments").empty()) << robot.dump();
    EXPECT_GE(robot.at("paths").get<int>(), 1) << robot.dump();
    EXPECT_GT(robot.at("distance_m").get<double>(), 5.0) << "every robot rolls: " << robot.dump();
    reached_assigned += robot.at("reached_assigned").empty() ? 0 : 1;
    const int poi = robot.at("assignments").back().get<int>();
    const auto [x, y] = pois.at(static_cast<std::size_t>(poi));
    if (std::hypot(robot.at("end_m")[0].get<double>() - x, robot.at("end_m")[1].get<double>() - y) <
        beta) {
      ++observing_their_poi;
    }
  }
  // The robots reach POIs they are assigned (the coordinator may switch one late, so not
  // every robot ends on its last one).
  EXPECT_GE(reached_assigned, 2) << seen.dump(1);
  EXPECT_GE(observing_their_poi, 1) << seen.dump(1);
  EXPECT_GE(seen.at("pois_ever_observed").get<int>(), 2);
  // The scorer's timeline is what it published on mission_score, once per sim second.
  EXPECT_GE(seen.at("timeline").size(), 59u);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "summary.gp"));
  const auto router = nlohmann::json::parse(read_text(dir.path() / "router.json"));
  EXPECT_EQ(router.at("obstacles").get<int>(), 6);
  for (const auto& robot : router.at("robots")) EXPECT_EQ(robot.at("no_path").get<int>(), 0);
}

}  // namespace
}  // namespace icosa::cli_testing
