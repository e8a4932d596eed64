// The flop-and-roll component drives a world robot to its goal over real Fast DDS, from what
// robot_state carries (a state_estimator copying ground truth); with the world in lockstep the
// run is the headless run to the digit.
#include "components/locomotion/flop_roll_locomotion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "components/runtime/container.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_playback.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_policy.hpp"
#include "sim/world/world.hpp"
#include "sim/world/world_file.hpp"
#include "tests/components/container_fixture.hpp"
#include "tests/components/runtime/probe_component.hpp"
#include "tests/support/test_support.hpp"

namespace icosa::testing {
namespace {

namespace fs = std::filesystem;

const std::string kPolicy = std::string(ICOSA_SOURCE_DIR) + "/config/policies/flop_roll.yaml";

struct Files {
  fs::path dir, world, summary;
};

Files write_files(const std::string& name) {
  Files f;
  f.dir = fs::temp_directory_path() /
          ("icosa_flop_roll_locomotion_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(f.dir);
  fs::create_directories(f.dir);
  f.world = f.dir / "world.yaml";
  std::ofstream(f.world) << "robots:\n  - {model: superball-openloop, position_m: [0, 0, 0.7], "
                            "face: equilateral}\n";
  f.summary = f.dir / "summary.json";
  return f;
}

std::string mission(const Files& f, double duration_s, const std::string& roller_params) {
  return "clock: wall\ncomponents:\n  - type: world\n    params: {world_file: " + f.world.string() +
         ", robot_ids: [3], real_time_factor: 0, duration_s: " + std::to_string(duration_s) +
         ", lockstep_robot_ids: [3]}\n  - type: flop_roll_locomotion\n    params: {policy_file: " +
         kPolicy + ", robot_id: 3, summary_file: " + f.summary.string() + roller_params +
         "}\n  - type: state_estimator\n    params: {robot_ids: [3], source: ground_truth}\n";
}

nlohmann::json run(const Files& f, double duration_s, const std::string& roller_params,
                   const std::function<void(components::runtime::Container&)>& while_running = {}) {
  components::runtime::Container container(container_config(mission(f, duration_s, roller_params)),
                                           builtin_registry());
  container.configure();
  container.activate();
  if (while_running) while_running(container);
  const auto& roller =
      static_cast<const components::locomotion::FlopRollLocomotion&>(*container.components()[1]);
  EXPECT_TRUE(wait_until([&] { return roller.last_state_time_s() >= duration_s - 1e-9; },
                         std::chrono::seconds(240)))
      << "the robot's state reached " << roller.last_state_time_s() << " s";
  container.shutdown();
  std::ifstream in(f.summary);
  return nlohmann::json::parse(in);
}

TEST(FlopRollLocomotion, InLockstepTheRunOverDdsIsTheHeadlessRun) {
  const Files f = write_files("lockstep");
  constexpr double kDuration = 6.0;
  const auto summary = run(f, kDuration, ", goal_m: [-20, 8], tolerance_m: 0");
  EXPECT_EQ(summary.at("robot_id"), 3);
  EXPECT_DOUBLE_EQ(summary.at("end_time_s").get<double>(), kDuration);
  EXPECT_GE(summary.at("commands").get<long>(), 60) << "one per 0.1 s (and any resent)";

  sim::world::World headless(sim::world::load_world(f.world));
  const auto policy = coordination::locomotion::flop_roll::load_flop_roll_policy(kPolicy);
  const auto pool = std::make_shared<coordination::locomotion::flop_roll::PooledFlopPolicy>(
      headless.spec().robots[0].model, policy.lengths);
  const auto played = coordination::locomotion::flop_roll::play_flop_roll(
      headless, {{pool, {{{{-20, 8, 0}, std::nullopt}}, 0.0}, 0xFFFFFFu, nullptr}},
      sim::world::steps_of(headless, kDuration), policy.control_period_s);
  const auto& distance = summary.at("distance_to_goal_m");
  EXPECT_EQ(distance.at("start").get<double>(), played[0].start_distance_to_goal_m);
  EXPECT_EQ(distance.at("end").get<double>(), played[0].end_distance_to_goal_m)
      << "to the last digit";
  EXPECT_EQ(summary.at("faces_entered").get<std::size_t>(), played[0].faces_entered);
  EXPECT_GT(played[0].outcome.score_m, 1.0) << "the robot must roll for this test to mean much";
  fs::remove_all(f.dir);
}

TEST(FlopRollLocomotion, AGoalOverDdsIsReachedAndTheRobotStops) {
  const Files f = write_files("goal");
  auto goals = components::runtime::make_component<Probe<msg::Goal>>(
      test_context("goals"), components::runtime::topics::goal,
      components::runtime::SubscriptionOptions{}, false);
  goals->configure();
  goals->activate();
  auto& out = static_cast<Probe<msg::Goal>&>(*goals);
  const auto summary = run(f, 40.0, "", [&](components::runtime::Container&) {
    ASSERT_TRUE(wait_until([&] { return out.matched_readers() >= 1; }));
    msg::Goal goal;
    goal.robot_id(3);
    goal.target_m().x(2.0);
    goal.target_m().y(-3.0);
    goal.tolerance_m(0.6);
    ASSERT_TRUE(out.publish(goal));
  });
  ASSERT_TRUE(summary.contains("distance_to_goal_m")) << summary.dump();
  EXPECT_TRUE(summary.at("reached").get<bool>()) << summary.dump();
  EXPECT_LE(summary.at("distance_to_goal_m").at("end").get<double>(), 1.2)
      << "within the tolerance when it stopped, and it stays near";
  EXPECT_GT(summary.at("distance_to_goal_m").at("start").get<double>(), 3.0);
  EXPECT_LT(summary.at("reached_time_s").get<double>(), 40.0);
  fs::remove_all(f.dir);
}

// Issue 22: a goal or path with a NaN (from any program) replaced the robot's route. Both are
// dropped now, counted and reported; the robot keeps its route and its commands go on.
TEST(FlopRollLocomotion, NonFiniteGoalsAndPathsAreDroppedAndTheRouteStays) {
  const Files f = write_files("untrusted");
  auto goals = components::runtime::make_component<Probe<msg::Goal>>(
      test_context("goals"), components::runtime::topics::goal,
      components::runtime::SubscriptionOptions{}, false);
  auto paths = components::runtime::make_component<Probe<msg::Path>>(
      test_context("paths"), components::runtime::topics::path,
      components::runtime::SubscriptionOptions{}, false);
  for (auto* c : {goals.get(), paths.get()}) {
    c->configure();
    c->activate();
  }
  auto& goal_out = static_cast<Probe<msg::Goal>&>(*goals);
  auto& path_out = static_cast<Probe<msg::Path>&>(*paths);
  const auto summary =
      run(f, 3.0, ", goal_m: [2, -3], tolerance_m: 0.6",
          [&](components::runtime::Container& container) {
            ASSERT_TRUE(wait_until([&] {
              return goal_out.matched_readers() >= 1 && path_out.matched_readers() >= 1;
            }));
            msg::Goal goal;
            goal.robot_id(3);
            goal.target_m().x(std::nan(""));
            goal.target_m().y(1.0);
            goal.tolerance_m(0.6);
            ASSERT_TRUE(goal_out.publish(goal));
            msg::Path path;
            path.robot_id(3);
            for (const double x : {1.0, HUGE_VAL}) {
              msg::Vector3 w;
              w.x(x);
              w.y(1.0);
              path.waypoints_m().push_back(w);
            }
            ASSERT_TRUE(path_out.publish(path));
            const auto& roller = static_cast<const components::locomotion::FlopRollLocomotion&>(
                *container.components()[1]);
            ASSERT_TRUE(wait_until([&] { return roller.dropped_samples() == 2; }))
                << roller.dropped_samples();
          });
  EXPECT_EQ(summary.at("goal_m"), nlohmann::json::parse("[2.0, -3.0]")) << summary.dump();
  EXPECT_EQ(summary.at("tolerance_m").get<double>(), 0.6);
  EXPECT_TRUE(std::isfinite(summary.at("distance_to_goal_m").at("end").get<double>()));
  EXPECT_GE(summary.at("commands").get<long>(), 30) << "one per 0.1 s over 3 s";
  fs::remove_all(f.dir);
}

// Issue 22: control_period_s 1e-10 made the control period 0 ns, and the first robot_state
// divided by it (SIGFPE). The policy file is refused, naming file, line and field.
TEST(FlopRollLocomotion, ATinyControlPeriodIsAConfigErrorNamingTheField) {
  const Files f = write_files("tiny_period");
  std::ifstream in(kPolicy);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "control_period_s: 0.10000000000000001";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), "control_period_s: 1e-10");
  const fs::path policy = f.dir / "tiny.yaml";
  std::ofstream(policy) << text;
  components::runtime::Container container(
      container_config("clock: wall\ncomponents:\n  - type: flop_roll_locomotion\n"
                       "    params: {policy_file: " +
                       policy.string() + "}\n"),
      builtin_registry());
  try {
    container.configure();
    ADD_FAILURE() << "a control period of 1e-10 s was accepted";
  } catch (const sim::config::ConfigError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find(policy.string()), std::string::npos) << what;
    EXPECT_NE(what.find("control_period_s"), std::string::npos) << what;
    EXPECT_NE(what.find("0.0001"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
  fs::remove_all(f.dir);
}

TEST(FlopRollLocomotion, BadParametersNameTheirField) {
  expect_configure_error("clock: wall\ncomponents:\n  - type: flop_roll_locomotion\n",
                         "policy_file", "configured without a policy");
  expect_configure_error(
      "clock: wall\ncomponents:\n  - type: flop_roll_locomotion\n"
      "    params: {policy_file: " +
          kPolicy + ", goal_m: [1, 2, 3]}\n",
      "goal_m", "configured with a 3-d goal");
}

}  // namespace
}  // namespace icosa::testing
