// The world component puts the Simbody world on DDS: what arrives over DDS is
// exactly what the headless world computes, and muscle commands drive motors.
#include "components/world/world_component.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "components/runtime/container.hpp"
#include "components/runtime/message_time.hpp"
#include "sim/world/placement.hpp"
#include "tests/components/container_fixture.hpp"
#include "tests/components/runtime/probe_component.hpp"

namespace icosa::testing {
namespace {

using components::runtime::seconds_of;

TEST(WorldComponent, StateOverDdsMatchesTheHeadlessWorld) {
  auto watcher = components::runtime::make_component<Probe<msg::GroundTruth>>(
      test_context("watcher"), components::runtime::topics::ground_truth,
      components::runtime::SubscriptionOptions{7});
  watcher->configure();
  watcher->activate();
  components::runtime::Container container(container_config(R"(
components:
  - type: world
    params: {robot_ids: [7], real_time_factor: 0, state_rate_hz: 50, duration_s: 1.0}
)"),
                                           builtin_registry());
  container.configure();
  container.activate();
  auto& seen = static_cast<Probe<msg::GroundTruth>&>(*watcher);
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
  sim::world::World headless(components::world::default_world_spec());
  for (const auto& sample : samples) {
    const double t = seconds_of(sample.stamp());
    while (headless.time_s() < t - 1e-9) headless.step();
    const sim::world::RobotReading expected = headless.read(0);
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
  auto commander = components::runtime::make_component<Probe<msg::MuscleCommand>>(
      test_context("commander"), components::runtime::topics::muscle_command,
      components::runtime::SubscriptionOptions{}, false);
  auto watcher = components::runtime::make_component<Probe<msg::MuscleState>>(
      test_context("watcher"), components::runtime::topics::muscle_state,
      components::runtime::SubscriptionOptions{3});
  for (auto* c : {commander.get(), watcher.get()}) {
    c->configure();
    c->activate();
  }
  components::runtime::Container container(container_config(R"(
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

// A world in a container beside three probes, ready to be commanded: a commander on
// muscle_command, a watcher on muscle_state (`watched`: its robot filter) and one on
// component_status. `params`: the world's parameters, a YAML flow map.
struct CommandedWorld {
  CommandedWorld(const std::string& params, components::runtime::SubscriptionOptions watched)
      : commander(components::runtime::make_component<Probe<msg::MuscleCommand>>(
            test_context("commander"), components::runtime::topics::muscle_command,
            components::runtime::SubscriptionOptions{}, false)),
        watcher(components::runtime::make_component<Probe<msg::MuscleState>>(
            test_context("watcher"), components::runtime::topics::muscle_state, watched)),
        status(components::runtime::make_component<Probe<msg::ComponentStatus>>(
            test_context("status"), components::runtime::topics::component_status)),
        container(container_config("components:\n  - type: world\n    name: world\n    params: " +
                                   params + "\n"),
                  builtin_registry()) {
    for (auto* c : {commander.get(), watcher.get(), status.get()}) {
      c->configure();
      c->activate();
    }
    container.configure();
    EXPECT_TRUE(wait_until([&] { return out().matched_readers() >= 1; }));
    container.activate();
  }
  Probe<msg::MuscleCommand>& out() { return static_cast<Probe<msg::MuscleCommand>&>(*commander); }
  Probe<msg::MuscleState>& in() { return static_cast<Probe<msg::MuscleState>&>(*watcher); }
  // The world's status messages at `level`, every sample's.
  std::vector<std::string> said(msg::StatusLevel level) {
    std::vector<std::string> out;
    for (const auto& s : static_cast<Probe<msg::ComponentStatus>&>(*status).received()) {
      if (s.component_name() == "world" && s.level() == level) {
        out.push_back(s.message().to_string());
      }
    }
    return out;
  }

  components::runtime::ComponentPtr commander, watcher, status;
  components::runtime::Container container;
};

// Issue 22: one NaN muscle_command (from any program) used to stop the whole world for every
// robot (std::clamp let it through, every later step threw "unstable"). It is dropped at the
// edge, counted and reported once per robot; the world steps on, every robot still obeys.
TEST(WorldComponent, NonFiniteMuscleCommandsAreDroppedAndTheWorldStepsOn) {
  const std::filesystem::path world_file =
      std::filesystem::temp_directory_path() /
      ("icosa_two_robots_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(world_file) << "robots:\n  - {model: superball, position_m: [0, 0, 0.7]}\n"
                               "  - {model: superball, position_m: [5, 0, 0.7]}\n";
  CommandedWorld rig("{world_file: '" + world_file.string() +
                         "', robot_ids: [3, 5], real_time_factor: 0, state_rate_hz: 50}",
                     components::runtime::SubscriptionOptions{});
  auto& container = rig.container;
  auto& out = rig.out();
  const auto& world =
      dynamic_cast<const components::world::WorldComponent&>(*container.components()[0]);
  const auto command = [](std::uint32_t id, double target, double other) {
    msg::MuscleCommand c;
    c.robot_id(id);
    c.target_rest_lengths_m()[2] = target;
    c.target_rest_lengths_m()[9] = other;  // mask bit clear, but part of the sample
    c.active_mask(1u << 2);
    return c;
  };
  // Robot 3: a NaN target, then an infinite one where its bit is clear; robot 5: a good one.
  ASSERT_TRUE(out.publish(command(3, std::nan(""), 0.9)));
  ASSERT_TRUE(out.publish(command(3, 0.8, HUGE_VAL)));
  ASSERT_TRUE(out.publish(command(5, 0.8, 0.9)));
  auto& in = rig.in();
  const auto latest = [&](std::uint32_t id) {
    const auto samples = in.received();
    for (auto s = samples.rbegin(); s != samples.rend(); ++s) {
      if (s->robot_id() == id) return *s;
    }
    return msg::MuscleState{};
  };
  // Robot 5 reaches its target and the world's time goes on well past the bad commands.
  ASSERT_TRUE(wait_until(
      [&] {
        const auto five = latest(5);
        return five.robot_id() == 5 && std::abs(five.rest_lengths_m()[2] - 0.8) < 1e-9 &&
               seconds_of(latest(3).stamp()) > 1.0;
      },
      std::chrono::seconds(60)))
      << "the world stopped at " << world.sim_time_s() << " s";
  EXPECT_EQ(world.dropped_commands(), 2);
  EXPECT_DOUBLE_EQ(latest(3).rest_lengths_m()[2], 0.9) << "robot 3 kept its target";
  for (const auto& sample : in.received()) {
    for (const double l : sample.rest_lengths_m()) ASSERT_TRUE(std::isfinite(l));
  }
  // Robot 3 still obeys a good command.
  ASSERT_TRUE(out.publish(command(3, 0.8, 0.9)));
  ASSERT_TRUE(wait_until([&] { return std::abs(latest(3).rest_lengths_m()[2] - 0.8) < 1e-9; },
                         std::chrono::seconds(60)));
  // One warning, naming the robot and what was wrong.
  const std::vector<std::string> warnings = rig.said(msg::StatusLevel::STATUS_WARNING);
  container.shutdown();
  std::filesystem::remove(world_file);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("robot 3"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("finite"), std::string::npos) << warnings[0];
}

// Issue 25: a policy made for another model drove a robot's muscles without a word. A command
// says its model; the world drops one for a robot of another model, with one error naming both.
TEST(WorldComponent, ACommandMadeForAnotherModelIsDroppedWithAnError) {
  CommandedWorld rig("{robot_ids: [3], real_time_factor: 0, state_rate_hz: 50}",
                     components::runtime::SubscriptionOptions{3});
  auto& out = rig.out();
  const auto command = [](const std::string& model) {
    msg::MuscleCommand c;
    c.robot_id(3);
    c.target_rest_lengths_m()[2] = 0.8;
    c.active_mask(1u << 2);
    c.model(model);
    return c;
  };
  // The distinct error messages (the status is a state: later samples repeat it).
  const auto errors = [&] {
    std::vector<std::string> out;
    for (const std::string& message : rig.said(msg::StatusLevel::STATUS_ERROR)) {
      if (std::find(out.begin(), out.end(), message) == out.end()) out.push_back(message);
    }
    return out;
  };
  const auto latest = [&] {
    const auto samples = rig.in().received();
    return samples.empty() ? msg::MuscleState{} : samples.back();
  };
  ASSERT_TRUE(out.publish(command("superball-openloop")));
  ASSERT_TRUE(out.publish(command("superball-openloop")));
  ASSERT_TRUE(wait_until([&] { return !errors().empty() && seconds_of(latest().stamp()) > 1.0; },
                         std::chrono::seconds(60)));
  EXPECT_DOUBLE_EQ(latest().rest_lengths_m()[2], 0.9) << "the robot kept its target";
  ASSERT_TRUE(out.publish(command("superball")));  // its own model (empty would do as well)
  ASSERT_TRUE(wait_until([&] { return std::abs(latest().rest_lengths_m()[2] - 0.8) < 1e-9; },
                         std::chrono::seconds(60)));
  rig.container.shutdown();
  const auto said = errors();
  ASSERT_EQ(said.size(), 1u) << "one error per robot";
  EXPECT_NE(said[0].find("robot 3"), std::string::npos) << said[0];
  EXPECT_NE(said[0].find("made for model superball-openloop, the robot is superball"),
            std::string::npos)
      << said[0];
}

}  // namespace
}  // namespace icosa::testing
