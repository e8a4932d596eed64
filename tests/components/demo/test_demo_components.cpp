// The demo components behave as documented: motors slew toward commanded
// targets at their speed and stop there; the monitor counts what flowed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "components/runtime/container.hpp"
#include "components/runtime/message_time.hpp"
#include "tests/components/container_fixture.hpp"
#include "tests/components/runtime/probe_component.hpp"

namespace icosa::testing {
namespace {

TEST(DemoRobot, MotorsSlewToCommandedTargetsAtMotorSpeed) {
  components::runtime::Container container(container_config(R"(
components:
  - type: demo_robot
    params: {robot_ids: [4], rate_hz: 50, motor_speed_m_s: 0.5, initial_rest_length_m: 0.8}
)"),
                                           builtin_registry());
  container.configure();
  container.activate();
  auto commander = components::runtime::make_component<Probe<msg::MuscleCommand>>(
      test_context("commander"), components::runtime::topics::muscle_command,
      components::runtime::SubscriptionOptions{}, false);
  auto watcher = components::runtime::make_component<Probe<msg::MuscleState>>(
      test_context("watcher"), components::runtime::topics::muscle_state,
      components::runtime::SubscriptionOptions{4});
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
    const double t =
        components::runtime::to_seconds(components::runtime::from_message_time(state.stamp()));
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

// Issue 22: a NaN target (from any program) became the robot's rest length and went out on
// muscle_state. It is dropped; the robot keeps its targets and obeys the next good command.
TEST(DemoRobot, NonFiniteCommandsAreDropped) {
  components::runtime::Container container(container_config(R"(
components:
  - type: demo_robot
    name: robots
    params: {robot_ids: [4, 6], rate_hz: 50, motor_speed_m_s: 0.5, initial_rest_length_m: 0.8}
)"),
                                           builtin_registry());
  container.configure();
  container.activate();
  auto commander = components::runtime::make_component<Probe<msg::MuscleCommand>>(
      test_context("commander"), components::runtime::topics::muscle_command,
      components::runtime::SubscriptionOptions{}, false);
  auto watcher = components::runtime::make_component<Probe<msg::MuscleState>>(
      test_context("watcher"), components::runtime::topics::muscle_state);
  auto status = components::runtime::make_component<Probe<msg::ComponentStatus>>(
      test_context("status"), components::runtime::topics::component_status);
  for (auto* c : {commander.get(), watcher.get(), status.get()}) {
    c->configure();
    c->activate();
  }
  auto& out = static_cast<Probe<msg::MuscleCommand>&>(*commander);
  auto& in = static_cast<Probe<msg::MuscleState>&>(*watcher);
  ASSERT_TRUE(wait_until([&] { return out.matched_readers() >= 1; }));
  const auto command = [](std::uint32_t id, double target) {
    msg::MuscleCommand c;
    c.robot_id(id);
    c.target_rest_lengths_m()[5] = target;
    c.active_mask(1u << 5);
    return c;
  };
  ASSERT_TRUE(out.publish(command(4, std::nan(""))));
  ASSERT_TRUE(out.publish(command(4, -HUGE_VAL)));
  ASSERT_TRUE(out.publish(command(6, 1.0)));
  ASSERT_TRUE(out.publish(command(4, 0.9)));  // after the bad ones: they were read by then
  const auto latest = [&](std::uint32_t id) {
    const auto states = in.received();
    for (auto s = states.rbegin(); s != states.rend(); ++s) {
      if (s->robot_id() == id) return *s;
    }
    return msg::MuscleState{};
  };
  ASSERT_TRUE(wait_until([&] {
    return latest(4).robot_id() == 4 && std::abs(latest(4).rest_lengths_m()[5] - 0.9) < 1e-12 &&
           std::abs(latest(6).rest_lengths_m()[5] - 1.0) < 1e-12;
  }));
  std::vector<std::string> warnings;
  for (const auto& s : static_cast<Probe<msg::ComponentStatus>&>(*status).received()) {
    if (s.component_name() == "robots" && s.level() == msg::StatusLevel::STATUS_WARNING) {
      warnings.push_back(s.message().to_string());
    }
  }
  container.shutdown();
  for (const auto& state : in.received()) {
    for (const double rest : state.rest_lengths_m()) ASSERT_TRUE(std::isfinite(rest));
    for (const double tension : state.tensions_n()) ASSERT_TRUE(std::isfinite(tension));
  }
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings.back().find("robot 4"), std::string::npos) << warnings.back();
}

TEST(FlowMonitor, CountsPerRobotAndWritesItsSummary) {
  const auto summary = std::filesystem::temp_directory_path() /
                       ("icosa_flow_" + std::to_string(::getpid()) + ".json");
  {
    components::runtime::Container container(container_config(R"(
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
  const auto& ground_truth = json["topics"]["ground_truth"];
  EXPECT_GT(ground_truth["samples"].get<int>(), 10);
  EXPECT_TRUE(ground_truth["per_robot"].contains("2"));
  EXPECT_FALSE(ground_truth["per_robot"].contains("1")) << "the robot filter let robot 1 through";
  std::filesystem::remove(summary);
}

}  // namespace
}  // namespace icosa::testing
