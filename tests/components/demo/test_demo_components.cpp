// The demo components behave as documented: motors slew toward commanded
// targets at their speed and stop there; the monitor counts what flowed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "components/runtime/container.hpp"
#include "components/runtime/message_time.hpp"
#include "tests/components/container_fixture.hpp"
#include "tests/components/runtime/probe_component.hpp"

namespace icosa::testing {
namespace {

TEST(DemoRobot, MotorsSlewToCommandedTargetsAtMotorSpeed) {
  runtime::Container container(container_config(R"(
components:
  - type: demo_robot
    params: {robot_ids: [4], rate_hz: 50, motor_speed_m_s: 0.5, initial_rest_length_m: 0.8}
)"),
                               builtin_registry());
  container.configure();
  container.activate();
  auto commander = runtime::make_component<Probe<msg::MuscleCommand>>(
      test_context("commander"), runtime::topics::muscle_command, runtime::SubscriptionOptions{},
      false);
  auto watcher = runtime::make_component<Probe<msg::MuscleState>>(
      test_context("watcher"), runtime::topics::muscle_state, runtime::SubscriptionOptions{4});
  for (auto* c : {commander.get(), watcher.get()}) {
    c->configure();
    c->activate();
  }
  auto& out = static_cast<Probe<msg::MuscleCommand>&>(*commander);
  auto& in = static_cast<Probe<msg::MuscleState>&>(*watcher);
  ASSERT_TRUE(wait_until([&] { return out.matched_readers() >= 1; }));
  msg::MuscleCommand command;
  command.robot_id(4);
  command.target_rest_lengths_m().fill(0.3);  // ignored: mask bit clear
  command.target_rest_lengths_m()[5] = 1.0;
  command.active_mask(1u << 5);
  ASSERT_TRUE(out.publish(command));
  ASSERT_TRUE(wait_until([&] {
    const auto states = in.received();
    return !states.empty() && states.back().rest_lengths_m()[5] == 1.0;
  }));
  const auto states = in.received();
  double previous = 0.8;
  double first_moving_s = -1.0;
  double reached_s = -1.0;
  for (const auto& state : states) {
    const double rest = state.rest_lengths_m()[5];
    const double t = runtime::to_seconds(runtime::from_message_time(state.stamp()));
    EXPECT_LE(rest - previous, 0.5 / 50 + 1e-12) << "faster than the motor";
    EXPECT_GE(rest, previous - 1e-12) << "moved away from the target";
    if (rest > 0.8 && first_moving_s < 0) first_moving_s = t;
    if (rest == 1.0 && reached_s < 0) reached_s = t;
    previous = rest;
    EXPECT_DOUBLE_EQ(state.rest_lengths_m()[0], 0.8);  // unmasked muscles keep their length
  }
  // 0.2 m at 0.5 m/s takes 0.4 s: 20 steps of 20 ms, the first of which moved.
  EXPECT_GE(reached_s - first_moving_s, 0.4 - 0.02 - 1e-3);
  for (const auto& state : states) {
    EXPECT_NEAR(state.tensions_n()[0], 3000.0 * (state.lengths_m()[0] - 0.8), 1e-9);
  }
}

TEST(FlowMonitor, CountsPerRobotAndWritesItsSummary) {
  const auto summary = std::filesystem::temp_directory_path() /
                       ("icosa_flow_" + std::to_string(::getpid()) + ".json");
  {
    runtime::Container container(container_config(R"(
components:
  - type: demo_robot
    params: {robot_ids: [1, 2], rate_hz: 100}
  - type: flow_monitor
    params: {report_period_s: 0, robot_id: 2, summary_file: )" +
                                                  summary.string() + "}\n"),
                                 builtin_registry());
    container.configure();
    container.activate();
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    container.shutdown();
  }
  std::ifstream in(summary);
  ASSERT_TRUE(in.good()) << summary;
  const auto json = nlohmann::json::parse(in);
  const auto& robot_state = json["topics"]["robot_state"];
  EXPECT_GT(robot_state["samples"].get<int>(), 10);
  EXPECT_TRUE(robot_state["per_robot"].contains("2"));
  EXPECT_FALSE(robot_state["per_robot"].contains("1")) << "the robot filter let robot 1 through";
  std::filesystem::remove(summary);
}

}  // namespace
}  // namespace icosa::testing
