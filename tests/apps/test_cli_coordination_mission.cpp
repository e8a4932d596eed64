// The coordination mission end to end: `icosa learn coordinate` learns a HELM+D policy,
// `icosa run config/missions/coordination.yaml` hosts the rolling world, the POI source and
// the HELM coordinator on DDS, and the robots spread over the four corner POIs: each POI
// ends with its own robot within beta (what `icosa topic echo` shows).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

using icosa::testing::read_text;

// The shipped mission with the test's policy, run as fast as possible.
std::string mission_with(const std::filesystem::path& policy) {
  std::string text =
      read_text(std::string(ICOSA_SOURCE_DIR) + "/config/missions/coordination.yaml");
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  };
  replace("policy_file: ../../runs/coordination/helm_policy_helm-D.json",
          "policy_file: " + policy.string());
  replace("real_time_factor: 5", "real_time_factor: 0");
  return text;
}

TEST(CliCoordinationMission, RobotsSpreadOverThePois) {
  TemporaryDirectory dir;
  const auto learned =
      run_icosa({"learn", "coordinate",
                 std::string(ICOSA_SOURCE_DIR) + "/config/experiments/coordination_policy.yaml",
                 "--out", dir.path().string(), "--no-plots"});
  ASSERT_EQ(learned.exit_code, 0) << describe(learned);
  const auto policy = dir.path() / "helm_policy_helm-D.json";
  ASSERT_TRUE(std::filesystem::exists(policy));
  const auto mission = dir.path() / "mission.yaml";
  std::ofstream(mission) << mission_with(policy);

  BackgroundContainer container(mission.string());
  ASSERT_TRUE(container.wait_until_running()) << container.describe();
  std::this_thread::sleep_for(3s);  // sim time runs far ahead: the robots have arrived
  const auto echoed =
      run_icosa({"topic", "echo", "robot_state", "--json", "--count", "16", "--timeout", "10"});
  ASSERT_EQ(echoed.exit_code, 0) << describe(echoed) << container.describe();

  std::map<int, std::pair<double, double>> last;  // robot -> position
  for (const std::string& line : lines_of(echoed.out)) {
    const auto sample = nlohmann::json::parse(line);
    const auto& p = sample["body_pose"]["position_m"];
    last[sample["robot_id"].get<int>()] = {p["x"].get<double>(), p["y"].get<double>()};
  }
  ASSERT_EQ(last.size(), 4u) << echoed.out;
  // The corner layout of the mission's 50 x 50 field (poi_source, layout corners, seed 1):
  // each robot near a corner, and every corner taken by one robot.
  std::set<int> corners;
  for (const auto& [robot, position] : last) {
    const auto [x, y] = position;
    const int corner = (x > 25 ? 1 : 0) + (y > 25 ? 2 : 0);
    const double cx = corner & 1 ? 50.0 : 0.0, cy = corner & 2 ? 50.0 : 0.0;
    EXPECT_LT(std::hypot(x - cx, y - cy), 15.0) << "robot " << robot << " not at a corner";
    corners.insert(corner);
  }
  EXPECT_EQ(corners.size(), 4u) << "one robot per corner POI";
  EXPECT_EQ(container.stop(SIGINT), 0) << container.describe();
}

}  // namespace
}  // namespace icosa::cli_testing
