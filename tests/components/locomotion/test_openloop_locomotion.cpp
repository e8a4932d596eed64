// The open-loop locomotion component plays a policy on the world component over real Fast
// DDS; with the world in lockstep the robot rolls exactly as the headless playback has it.
#include "components/locomotion/openloop_locomotion.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "components/runtime/container.hpp"
#include "components/world/world_component.hpp"
#include "coordination/locomotion/openloop/openloop_playback.hpp"
#include "coordination/locomotion/openloop/openloop_policy.hpp"
#include "sim/world/world.hpp"
#include "sim/world/world_file.hpp"
#include "tests/components/container_fixture.hpp"
#include "tests/support/test_support.hpp"

namespace icosa::testing {
namespace {

namespace fs = std::filesystem;

struct Files {
  fs::path dir, policy, world, summary;
};

Files write_files(const std::string& name) {
  Files f;
  f.dir = fs::temp_directory_path() / ("icosa_openloop_locomotion_" + name);
  fs::remove_all(f.dir);
  fs::create_directories(f.dir);
  coordination::locomotion::openloop::OpenLoopPolicy policy;
  policy.model = "superball-openloop";
  policy.period_s = 2.0;
  for (std::size_t m = 0; m < 24; ++m) {
    const double a = 0.72 + 0.017 * static_cast<double>(m % 9);
    const double b = 1.08 - 0.013 * static_cast<double>(m % 4);
    policy.signals.push_back(
        coordination::locomotion::openloop::PeriodicSignal{2.0, {a, b, 0.95, a, b}, 0.0});
  }
  f.policy = f.dir / "policy.yaml";
  std::ofstream(f.policy) << coordination::locomotion::openloop::policy_text(policy);
  f.world = f.dir / "world.yaml";
  std::ofstream(f.world) << "robots:\n  - {model: superball-openloop, position_m: [0, 0, 0.7], "
                            "face: equilateral}\n";
  f.summary = f.dir / "summary.json";
  return f;
}

std::string mission(const Files& f, double duration_s, bool with_roller) {
  std::string yaml =
      "clock: wall\ncomponents:\n  - type: world\n    params: {world_file: " + f.world.string() +
      ", robot_ids: [3], real_time_factor: 0, duration_s: " + std::to_string(duration_s) +
      ", lockstep_robot_ids: [3]}\n";
  if (with_roller) {
    yaml += "  - type: openloop_locomotion\n    params: {policy_file: " + f.policy.string() +
            ", robot_id: 3, summary_file: " + f.summary.string() + "}\n";
    yaml += "  - type: state_estimator\n    params: {robot_ids: [3], source: ground_truth}\n";
  }
  return yaml;
}

TEST(OpenLoopLocomotion, InLockstepTheRunOverDdsIsTheHeadlessRun) {
  const Files f = write_files("lockstep");
  constexpr double kDuration = 4.0;
  components::runtime::Container container(container_config(mission(f, kDuration, true)),
                                           builtin_registry());
  container.configure();
  container.activate();
  const auto& roller =
      static_cast<const components::locomotion::OpenLoopLocomotion&>(*container.components()[1]);
  ASSERT_TRUE(wait_until([&] { return roller.last_state_time_s() >= kDuration - 1e-9; },
                         std::chrono::seconds(120)))
      << "the robot's state reached " << roller.last_state_time_s() << " s";
  container.shutdown();

  std::ifstream in(f.summary);
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary.at("robot_id"), 3);
  EXPECT_EQ(summary.at("start_time_s").get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(summary.at("end_time_s").get<double>(), kDuration);
  EXPECT_GE(summary.at("commands").get<long>(), 40) << "one per 0.1 s (and any resent)";

  sim::world::World headless(sim::world::load_world(f.world));
  const auto policy = coordination::locomotion::openloop::load_openloop_policy(f.policy);
  const auto played = coordination::locomotion::openloop::play_open_loop(
      headless,
      {coordination::locomotion::openloop::OpenLoopPlayer(policy.signals, policy.control_period_s)},
      sim::world::steps_of(headless, kDuration));
  const double over_dds = summary.at("distance_m").get<double>();
  EXPECT_EQ(over_dds, played[0].distance_m) << "to the last digit";
  EXPECT_GT(played[0].distance_m, 0.01) << "the robot must move for this test to mean much";
  fs::remove_all(f.dir);
}

TEST(OpenLoopLocomotion, ALockstepWorldWaitsForItsController) {
  const Files f = write_files("waits");
  components::runtime::Container container(container_config(mission(f, 2.0, false)),
                                           builtin_registry());
  container.configure();
  container.activate();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto& world =
      static_cast<const components::world::WorldComponent&>(*container.components()[0]);
  EXPECT_EQ(world.sim_time_s(), 0.0) << "no command for t = 0 yet";
  container.shutdown();
  fs::remove_all(f.dir);
}

TEST(OpenLoopLocomotion, BadParametersNameTheirField) {
  const Files f = write_files("errors");
  expect_configure_error("clock: wall\ncomponents:\n  - type: openloop_locomotion\n", "policy_file",
                         "configured without a policy");
  expect_configure_error(
      "clock: wall\ncomponents:\n  - type: world\n    params: {robot_ids: [3], "
      "lockstep_robot_ids: [4]}\n",
      "lockstep_robot_ids", "locked to a robot the world does not have");
  fs::remove_all(f.dir);
}

// Issue 22: period_s and control_period_s of 1e-10 s (0 ns) were accepted; a controller
// divides sim time by them. Refused, naming file, line and field, on one line.
TEST(OpenLoopLocomotion, TinyPeriodsAreConfigErrorsNamingTheField) {
  const Files f = write_files("tiny_periods");
  std::ifstream in(f.policy);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::string key : {"period_s: ", "control_period_s: "}) {
    std::string bad = text;
    const std::size_t at = bad.find("\n" + key);
    ASSERT_NE(at, std::string::npos) << key;
    const std::size_t end = bad.find('\n', at + 1);
    bad.replace(at + 1, end - at - 1, key + "1e-10");
    const fs::path policy = f.dir / "tiny.yaml";
    std::ofstream(policy) << bad;
    components::runtime::Container container(
        container_config("clock: wall\ncomponents:\n  - type: openloop_locomotion\n"
                         "    params: {policy_file: " +
                         policy.string() + "}\n"),
        builtin_registry());
    try {
      container.configure();
      ADD_FAILURE() << key << "1e-10 was accepted";
    } catch (const sim::config::ConfigError& error) {
      const std::string what = error.what();
      EXPECT_NE(what.find(policy.string()), std::string::npos) << what;
      EXPECT_NE(what.find("'" + key.substr(0, key.size() - 2) + "'"), std::string::npos) << what;
      EXPECT_NE(what.find("0.0001"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
    }
  }
  fs::remove_all(f.dir);
}

}  // namespace
}  // namespace icosa::testing
