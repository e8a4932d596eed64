#include "coordination/locomotion/flop_roll/flop_roll_trials_report.hpp"

#include <gtest/gtest.h>

namespace icosa::coordination::locomotion::flop_roll {
namespace {

FlopRollTrial trial(const std::string& group, double time_s) {
  FlopRollTrial t;
  t.group = group;
  t.name = group + " trial";
  t.time_s = time_s;
  return t;
}

FlopRollTrialResult gained(double metres) {
  FlopRollTrialResult r;
  r.result.start_distance_to_goal_m = 100.0;
  r.result.end_distance_to_goal_m = 100.0 - metres;
  return r;
}

TEST(FlopRollTrialsReport, GainPerMinuteByGroup) {
  const std::vector<FlopRollTrial> trials = {trial("noise", 60.0), trial("directions", 30.0),
                                             trial("noise", 60.0)};
  const std::vector<FlopRollTrialResult> results = {gained(10.0), gained(5.0), gained(20.0)};
  const auto gains = gained_per_minute(trials, results);
  ASSERT_EQ(gains.size(), 2u);
  EXPECT_EQ(gains[0].group, "directions");  // by name
  EXPECT_DOUBLE_EQ(gains[0].mean_m_per_min, 10.0);
  EXPECT_EQ(gains[1].trials, 2u);
  EXPECT_DOUBLE_EQ(gains[1].mean_m_per_min, 15.0);
  EXPECT_DOUBLE_EQ(gains[1].min_m_per_min, 10.0);
  EXPECT_DOUBLE_EQ(gains[1].max_m_per_min, 20.0);
  const auto summary = trials_summary("p.yaml", trials, results);
  EXPECT_EQ(summary["gained_m_per_min"]["noise"]["trials"], 2);
  EXPECT_FALSE(summary.contains("physical"));  // no trial checked physics
}

// Energy per metre is the group's sums over its sum of distances (start to end), not a mean of
// ratios; the range is the batteries' capacity over it.
TEST(FlopRollTrialsReport, EnergyPerMetreAndRangeOfAGroup) {
  const std::vector<FlopRollTrial> trials = {trial("directions_far", 60.0),
                                             trial("directions_far", 60.0), trial("noise", 60.0)};
  std::vector<FlopRollTrialResult> results(3);
  const double metres[3] = {10.0, 30.0, 5.0}, electrical[3] = {2000.0, 2000.0, 9e9};
  for (int i = 0; i < 3; ++i) {
    results[i].result.outcome.distance_m = metres[i];
    results[i].electrical_j = electrical[i];
    results[i].motor_work_j = 0.25 * electrical[i];
    results[i].battery_capacity_j = 3.024e6;
  }
  const auto energy = energy_of(trials, results, "directions_far");
  ASSERT_TRUE(energy.has_value());
  EXPECT_DOUBLE_EQ(energy->electrical_j_per_m, 4000.0 / 40.0);
  EXPECT_DOUBLE_EQ(energy->motor_work_j_per_m, 1000.0 / 40.0);
  EXPECT_DOUBLE_EQ(energy->range_km, 3.024e6 / 100.0 / 1000.0);
  EXPECT_FALSE(energy_of(trials, results, "targets").has_value()) << "a group that did not run";
  EXPECT_DOUBLE_EQ(trials_summary("p.yaml", trials, results)["energy"]["directions_far"]["range_km"]
                       .get<double>(),
                   30.24);
}

// A path trial's cross-track error runs over its samples until it reached the last waypoint.
TEST(FlopRollTrialsReport, PathFollowingUntilTheLastWaypoint) {
  FlopRollTrial path = trial("path", 60.0);
  path.world.robots.push_back(sim::world::RobotPlacement{});  // starts at the origin
  path.route = FlopRollRoute{{{{10, 0, 0}, std::nullopt}, {{10, 10, 0}, std::nullopt}}, 1.0};
  FlopRollTrialResult r = gained(0.0);
  r.path = {
      {0.0, 0.0, 0.0, 0.5}, {1.0, 5.0, 1.0, 0.5}, {2.0, 10.0, 9.5, 0.5}, {3.0, 30.0, 9.5, 0.5}};
  r.result.reached = true;
  r.result.reached_time_s = 2.0;
  r.result.waypoints_passed = 2;
  const auto paths = path_following({trial("noise", 60.0), path}, {gained(1.0), r});
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].cross_track.samples, 3u) << "the sample after it reached is left out";
  EXPECT_DOUBLE_EQ(paths[0].cross_track.max_m, 1.0);
  EXPECT_DOUBLE_EQ(paths[0].cross_track.mean_m, 1.0 / 3.0);
  EXPECT_EQ(paths[0].waypoints, 2u);
  const auto summary = trials_summary("p.yaml", {path}, {r});
  EXPECT_EQ(summary["path_following"]["path trial"]["waypoints_passed"], 2);
}

TEST(FlopRollTrialsReport, DrawsOnlyTheGroupsThatRan) {
  const std::string script = trials_plot_script({trial("targets", 60.0)});
  EXPECT_NE(script.find("set output 'targets.png'"), std::string::npos);
  EXPECT_EQ(script.find("directions.png"), std::string::npos);
}

}  // namespace
}  // namespace icosa::coordination::locomotion::flop_roll
