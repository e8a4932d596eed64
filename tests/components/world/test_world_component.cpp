// The world component puts the Simbody world on DDS: what arrives over DDS is
// exactly what the headless world computes, and muscle commands drive motors.
#include "components/world/world_component.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "components/runtime/container.hpp"
#include "components/runtime/message_time.hpp"
#include "sim/world/placement.hpp"
#include "tests/components/container_fixture.hpp"
#include "tests/components/runtime/probe_component.hpp"

namespace icosa::testing {
namespace {

using runtime::seconds_of;

TEST(WorldComponent, StateOverDdsMatchesTheHeadlessWorld) {
  auto watcher = runtime::make_component<Probe<msg::RobotState>>(
      test_context("watcher"), runtime::topics::robot_state, runtime::SubscriptionOptions{7});
  watcher->configure();
  watcher->activate();
  runtime::Container container(container_config(R"(
components:
  - type: world
    params: {robot_ids: [7], real_time_factor: 0, state_rate_hz: 50, duration_s: 1.0}
)"),
                               builtin_registry());
  container.configure();
  container.activate();
  auto& seen = static_cast<Probe<msg::RobotState>&>(*watcher);
  ASSERT_TRUE(wait_until(
      [&] {
        const auto samples = seen.received();
        return !samples.empty() && seconds_of(samples.back().stamp()) >= 1.0 - 1e-9;
      },
      std::chrono::seconds(60)));
  container.shutdown();

  auto samples = seen.received();
  ASSERT_GE(samples.size(), 10u) << "most of the 50 samples arrive";
  std::sort(samples.begin(), samples.end(), [](const auto& a, const auto& b) {
    return seconds_of(a.stamp()) < seconds_of(b.stamp());
  });
  sim::World headless(components::default_world_spec());
  for (const auto& sample : samples) {
    const double t = seconds_of(sample.stamp());
    while (headless.time_s() < t - 1e-9) headless.step();
    const sim::RobotReading expected = headless.read(0);
    EXPECT_EQ(sample.robot_id(), 7u);
    for (int n = 0; n < 12; ++n) {
      EXPECT_DOUBLE_EQ(sample.rod_end_positions_m()[n].x(), expected.nodes_m[n].x) << t;
      EXPECT_DOUBLE_EQ(sample.rod_end_positions_m()[n].z(), expected.nodes_m[n].z) << t;
      EXPECT_EQ(sample.rod_end_in_contact()[n], static_cast<bool>(expected.node_in_contact[n]));
    }
    EXPECT_DOUBLE_EQ(sample.body_pose().position_m().z(), expected.centre_of_mass_m.z);
    EXPECT_DOUBLE_EQ(sample.body_pose().orientation().w(), expected.orientation[0]);
    EXPECT_DOUBLE_EQ(sample.body_pose().orientation().z(), expected.orientation[3]);
    EXPECT_DOUBLE_EQ(sample.body_velocity().angular_rad_s().x(), expected.angular_velocity_rad_s.x);
    EXPECT_EQ(sample.base_face(), expected.base_face);
  }
}

TEST(WorldComponent, MuscleCommandsOverDdsDriveTheMotors) {
  auto commander = runtime::make_component<Probe<msg::MuscleCommand>>(
      test_context("commander"), runtime::topics::muscle_command, runtime::SubscriptionOptions{},
      false);
  auto watcher = runtime::make_component<Probe<msg::MuscleState>>(
      test_context("watcher"), runtime::topics::muscle_state, runtime::SubscriptionOptions{3});
  for (auto* c : {commander.get(), watcher.get()}) {
    c->configure();
    c->activate();
  }
  runtime::Container container(container_config(R"(
components:
  - type: world
    params: {robot_ids: [3], real_time_factor: 4, state_rate_hz: 100}
)"),
                               builtin_registry());
  container.configure();
  auto& out = static_cast<Probe<msg::MuscleCommand>&>(*commander);
  ASSERT_TRUE(wait_until([&] { return out.matched_readers() >= 1; }));
  container.activate();
  msg::MuscleCommand command;
  command.robot_id(3);
  command.target_rest_lengths_m()[2] = 0.8;
  command.target_rest_lengths_m()[9] = 0.6;  // mask bit clear: ignored
  command.active_mask(1u << 2);
  ASSERT_TRUE(out.publish(command));
  auto& in = static_cast<Probe<msg::MuscleState>&>(*watcher);
  ASSERT_TRUE(wait_until(
      [&] {
        const auto samples = in.received();
        return !samples.empty() && std::abs(samples.back().rest_lengths_m()[2] - 0.8) < 1e-9;
      },
      std::chrono::seconds(30)));
  container.shutdown();
  const auto samples = in.received();
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double dt = seconds_of(samples[i].stamp()) - seconds_of(samples[i - 1].stamp());
    const double change = samples[i - 1].rest_lengths_m()[2] - samples[i].rest_lengths_m()[2];
    EXPECT_LE(change, 0.3 * dt + 1e-9) << "faster than the 0.3 m/s motor";
    EXPECT_GE(change, -1e-9) << "moved away from the target";
    EXPECT_DOUBLE_EQ(samples[i].rest_lengths_m()[9], 0.9) << "unmasked muscle moved";
  }
}

}  // namespace
}  // namespace icosa::testing
