// Missions with robots from elsewhere: a C robot on Cyclone DDS joins the POI mission by its
// end caps' sensor topics and is estimated, assigned, routed and counted; a second publisher
// of one robot's state is reported as a conflict; a mission split over two world processes
// (one clock source) coordinates the robots of both; external robots need the wall clock.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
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

double stamp_s(const nlohmann::json& sample) {
  return sample.at("stamp").at("sec").get<double>() +
         1e-9 * sample.at("stamp").at("nanosec").get<double>();
}

// `icosa topic echo --json` lines by stamp.
std::map<double, nlohmann::json> by_stamp(const std::string& echoed) {
  std::map<double, nlohmann::json> samples;
  for (const std::string& line : lines_of(echoed)) {
    auto sample = nlohmann::json::parse(line);
    samples.emplace(stamp_s(sample), std::move(sample));
  }
  return samples;
}

std::pair<double, double> xy(const nlohmann::json& sample) {
  const auto& p = sample.at("body_pose").at("position_m");
  return {p.at("x").get<double>(), p.at("y").get<double>()};
}

// The truth's horizontal position at t, between the two samples around it (-1e9 when t is not
// within 0.2 s of a sample on each side).
std::pair<double, double> truth_at(const std::map<double, nlohmann::json>& truth, double t) {
  const auto after = truth.lower_bound(t);
  if (after == truth.begin() || after == truth.end()) return {-1e9, -1e9};
  const auto before = std::prev(after);
  if (after->first - before->first > 0.2) return {-1e9, -1e9};
  const double u = (t - before->first) / (after->first - before->first);
  const auto [x0, y0] = xy(before->second);
  const auto [x1, y1] = xy(after->second);
  return {x0 + u * (x1 - x0), y0 + u * (y1 - y0)};
}

// What the cyclone_estimator published for robot 10, held against the robot's motion-capture
// ground_truth at the same instants.
void expect_estimated_from_sensors(const std::map<double, nlohmann::json>& estimates,
                                   const std::map<double, nlohmann::json>& truth) {
  ASSERT_GE(estimates.size(), 100u);
  int copied = 0, degraded = 0, on_switches = 0, compared = 0;
  double worst = 0.0;
  for (const auto& [t, estimate] : estimates) {
    copied += estimate.at("source").get<int>() != 0;
    on_switches += estimate.at("base_face_source").get<int>() == 1;
    // Health is judged from 2 s on (before, every end cap counts as silent).
    degraded += t > 3.0 && estimate.at("degraded_end_caps").get<int>() != 0;
    if (t < 0.5) continue;  // before the first sensor samples: the start only
    const auto [x, y] = truth_at(truth, t);
    if (x < -1e8) continue;
    const auto [ex, ey] = xy(estimate);
    worst = std::max(worst, std::hypot(ex - x, ey - y));
    ++compared;
  }
  EXPECT_EQ(copied, 0) << "robot_state is estimated (source 0), not the truth copied";
  EXPECT_EQ(degraded, 0) << "no end cap's sensors degraded";
  EXPECT_GE(on_switches, 10) << "base faces from the pressure switches";
  EXPECT_GE(compared, 100) << "estimates at instants of the truth";
  EXPECT_LT(worst, 1.0) << "the estimate follows the truth (m)";
}

// `icosa topic echo TOPIC` for robot 10: 25 s of it at 10 Hz, then it exits.
std::vector<std::string> echo_robot_10(const std::string& topic) {
  return {icosa_path(), "topic",   "echo", topic,       "--robot", "10",
          "--json",     "--count", "250",  "--timeout", "90"};
}

TEST(CliMixedMission, ACycloneRobotIsEstimatedAssignedRoutedAndCounted) {
  TemporaryDirectory dir;
  const auto summary = dir.path() / "summary.json";
  const std::string file = shipped_mission(
      "poi_mission_cyclone", dir.path(), summary,
      {{"duration_s: 90", "duration_s: 35"},
       {"runs/poi_mission_cyclone/router.json", (dir.path() / "router.json").string()}});
  // 1 m/s: it reaches the POI it is given within the 35 s. Its robot_state is what the
  // mission's cyclone_estimator makes of its end_cap_sensors; its ground_truth is for scoring.
  ChildProcess estimates(echo_robot_10("robot_state"));
  ChildProcess truth(echo_robot_10("ground_truth"));
  ChildProcess robot({kCycloneRobot, "--robot-id", "10", "--start", "15,15.5", "--speed", "1",
                      "--duration", "60"});
  const CommandResult ran =
      run_icosa({"run", file, "--duration", "80"}, {}, std::chrono::seconds(100));
  robot.send_signal(SIGTERM);
  EXPECT_EQ(robot.wait(), 0) << robot.stderr_text();
  ASSERT_EQ(ran.exit_code, 0) << describe(ran);
  EXPECT_TRUE(contains(robot.stdout_text(), "goal (")) << robot.stdout_text();
  ASSERT_EQ(estimates.wait(), 0) << estimates.stderr_text();
  ASSERT_EQ(truth.wait(), 0) << truth.stderr_text();
  expect_estimated_from_sensors(by_stamp(estimates.stdout_text()), by_stamp(truth.stdout_text()));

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
