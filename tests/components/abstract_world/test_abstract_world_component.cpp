// The rolling world component puts sim::abstract::AbstractWorld on DDS: the
// ground_truth that arrives is what the headless world computes, and goals
// sent over DDS steer the robots there.
#include "components/abstract_world/abstract_world_component.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "components/runtime/container.hpp"
#include "components/runtime/message_time.hpp"
#include "tests/components/container_fixture.hpp"
#include "tests/components/runtime/probe_component.hpp"

namespace icosa::testing {
namespace {

using components::runtime::seconds_of;

components::runtime::Parameters params_of(const std::string& yaml) {
  return components::runtime::Parameters(sim::config::YamlField::load_string(yaml, "params.yaml"));
}

TEST(AbstractWorldComponent, StateOverDdsMatchesTheHeadlessWorld) {
  auto watcher = components::runtime::make_component<Probe<msg::GroundTruth>>(
      test_context("watcher"), components::runtime::topics::ground_truth);
  auto clock_watcher = components::runtime::make_component<Probe<msg::Clock>>(
      test_context("clock"), components::runtime::topics::clock);
  for (auto* c : {watcher.get(), clock_watcher.get()}) {
    c->configure();
    c->activate();
  }
  // Rolling straight from random places: every robot meets a wall and stays there.
  const std::string params =
      "{robot_ids: [4, 5, 6], width_m: 20, height_m: 12, placement: random, seed: 5, "
      "speed_m_s: 2, step_s: 0.1, idle: roll, real_time_factor: 0, state_rate_hz: 5, "
      "duration_s: 12}";
  components::runtime::Container container(
      container_config("components:\n  - type: abstract_world\n"
                       "    params: " +
                       params + "\n"),
      builtin_registry());
  container.configure();
  container.activate();
  auto& seen = static_cast<Probe<msg::GroundTruth>&>(*watcher);
  ASSERT_TRUE(wait_until(
      [&] {
        const auto samples = seen.received();
        return !samples.empty() && seconds_of(samples.back().stamp()) >= 12.0 - 1e-9;
      },
      std::chrono::seconds(30)));
  container.shutdown();

  auto samples = seen.received();
  ASSERT_GE(samples.size(), 3u * 30) << "most of the 3 x 61 samples arrive";
  std::stable_sort(samples.begin(), samples.end(), [](const auto& a, const auto& b) {
    return seconds_of(a.stamp()) < seconds_of(b.stamp());
  });
  auto spec_params = params_of(params);
  sim::abstract::AbstractWorld headless(
      components::abstract_world::read_abstract_world_spec(spec_params));
  const std::map<std::uint32_t, std::size_t> index{{4, 0}, {5, 1}, {6, 2}};
  bool some_at_wall = false;
  for (const auto& sample : samples) {
    const double t = seconds_of(sample.stamp());
    while (headless.time_s() < t - 1e-9) headless.step();
    ASSERT_NEAR(headless.time_s(), t, 1e-9) << "stamps are multiples of the step";
    ASSERT_EQ(index.count(sample.robot_id()), 1u);
    const std::size_t r = index.at(sample.robot_id());
    const auto& expected = headless.robots()[r];
    EXPECT_DOUBLE_EQ(sample.body_pose().position_m().x(), expected.x_m) << t;
    EXPECT_DOUBLE_EQ(sample.body_pose().position_m().y(), expected.y_m) << t;
    EXPECT_DOUBLE_EQ(sample.body_pose().position_m().z(), 0.75);
    const auto& q = sample.body_pose().orientation();
    EXPECT_NEAR(q.w(), std::cos(expected.heading_rad / 2), 1e-12);
    EXPECT_NEAR(q.z(), std::sin(expected.heading_rad / 2), 1e-12);
    EXPECT_EQ(q.x(), 0.0);
    EXPECT_EQ(q.y(), 0.0);
    if (t > 0) {
      EXPECT_DOUBLE_EQ(sample.body_velocity().linear_m_s().x(), headless.velocity_x_m_s(r));
      EXPECT_DOUBLE_EQ(sample.body_velocity().linear_m_s().y(), headless.velocity_y_m_s(r));
    }
    for (int n = 0; n < 12; ++n) {
      EXPECT_EQ(sample.rod_end_positions_m()[n].x(), 0.0);
      EXPECT_FALSE(sample.rod_end_in_contact()[n]);
    }
    EXPECT_EQ(sample.base_face(), -1);
    const bool at_wall =
        expected.x_m == 0.0 || expected.x_m == 20.0 || expected.y_m == 0.0 || expected.y_m == 12.0;
    some_at_wall = some_at_wall || at_wall;
  }
  EXPECT_TRUE(some_at_wall) << "the run should reach a wall (it tests the clamp)";
  const auto clocks = static_cast<Probe<msg::Clock>&>(*clock_watcher).received();
  ASSERT_FALSE(clocks.empty());
  EXPECT_NEAR(seconds_of(clocks.back().sim_time()), 12.0, 1e-9);
}

TEST(AbstractWorldComponent, GoalsOverDdsSteerRobotsThere) {
  auto goals = components::runtime::make_component<Probe<msg::Goal>>(
      test_context("goals"), components::runtime::topics::goal,
      components::runtime::SubscriptionOptions{}, false);
  auto watcher = components::runtime::make_component<Probe<msg::GroundTruth>>(
      test_context("watcher"), components::runtime::topics::ground_truth);
  for (auto* c : {goals.get(), watcher.get()}) {
    c->configure();
    c->activate();
  }
  components::runtime::Container container(container_config(R"(
components:
  - type: abstract_world
    params:
      robot_ids: [1, 2]
      placement: explicit
      start_positions_m: [10, 10, 40, 40]
      start_headings_rad: [0, 3.14159]
      real_time_factor: 100
      state_rate_hz: 10
)"),
                                           builtin_registry());
  container.configure();
  auto& out = static_cast<Probe<msg::Goal>&>(*goals);
  ASSERT_TRUE(wait_until([&] { return out.matched_readers() >= 1; }));
  container.activate();
  const double targets[2][2] = {{30, 20}, {5, 45}};
  for (std::uint32_t id : {1u, 2u, 9u}) {  // 9: nobody's robot, ignored
    msg::Goal goal;
    goal.robot_id(id);
    goal.target_m().x(id == 9 ? 0.0 : targets[id - 1][0]);
    goal.target_m().y(id == 9 ? 0.0 : targets[id - 1][1]);
    goal.tolerance_m(1.5);
    ASSERT_TRUE(out.publish(goal));
  }
  auto& in = static_cast<Probe<msg::GroundTruth>&>(*watcher);
  auto latest = [&](std::uint32_t id) {
    const auto samples = in.received();
    for (auto it = samples.rbegin(); it != samples.rend(); ++it) {
      if (it->robot_id() == id) return *it;
    }
    return msg::GroundTruth{};
  };
  auto gap = [&](std::uint32_t id) {
    const auto state = latest(id);
    return std::hypot(state.body_pose().position_m().x() - targets[id - 1][0],
                      state.body_pose().position_m().y() - targets[id - 1][1]);
  };
  auto stopped = [&](std::uint32_t id) {
    const auto state = latest(id);
    return state.robot_id() == id && state.body_velocity().linear_m_s().x() == 0.0 &&
           state.body_velocity().linear_m_s().y() == 0.0 && seconds_of(state.stamp()) > 1.0;
  };
  ASSERT_TRUE(wait_until([&] { return stopped(1) && stopped(2) && gap(1) <= 1.5 && gap(2) <= 1.5; },
                         std::chrono::seconds(30)))
      << "robot 1 is " << gap(1) << " m and robot 2 " << gap(2) << " m from its goal";
  const auto parked = latest(1);
  const double parked_s = seconds_of(parked.stamp());
  ASSERT_TRUE(wait_until([&] { return seconds_of(latest(1).stamp()) > parked_s + 5.0; }));
  container.shutdown();
  EXPECT_EQ(latest(1).body_pose().position_m().x(), parked.body_pose().position_m().x())
      << "a robot inside its tolerance stays stopped";
  // The ignored goal for robot 9 moved nobody off their way: robot 2 went
  // from (40, 40) toward (5, 45), never toward (0, 0).
  for (const auto& sample : in.received()) {
    if (sample.robot_id() == 2) {
      EXPECT_GE(sample.body_pose().position_m().y(), 39.0);
    }
  }
}

// Issue 22: a goal with a NaN target (from any program) was steered toward, and the robot's
// own position became NaN. It is dropped, counted and reported; the robot keeps its last
// goal (none: it holds still), the others go on, and its next good goal is followed.
TEST(AbstractWorldComponent, NonFiniteGoalsAreDroppedAndTheRobotKeepsItsOwn) {
  auto goals = components::runtime::make_component<Probe<msg::Goal>>(
      test_context("goals"), components::runtime::topics::goal,
      components::runtime::SubscriptionOptions{}, false);
  auto watcher = components::runtime::make_component<Probe<msg::GroundTruth>>(
      test_context("watcher"), components::runtime::topics::ground_truth);
  auto status = components::runtime::make_component<Probe<msg::ComponentStatus>>(
      test_context("status"), components::runtime::topics::component_status);
  for (auto* c : {goals.get(), watcher.get(), status.get()}) {
    c->configure();
    c->activate();
  }
  components::runtime::Container container(container_config(R"(
components:
  - type: abstract_world
    name: world
    params:
      robot_ids: [1, 2]
      placement: explicit
      start_positions_m: [10, 10, 40, 40]
      real_time_factor: 100
      state_rate_hz: 10
)"),
                                           builtin_registry());
  container.configure();
  auto& out = static_cast<Probe<msg::Goal>&>(*goals);
  ASSERT_TRUE(wait_until([&] { return out.matched_readers() >= 1; }));
  container.activate();
  const auto& world = dynamic_cast<const components::abstract_world::AbstractWorldComponent&>(
      *container.components()[0]);
  const auto goal = [](std::uint32_t id, double x, double y, double tolerance) {
    msg::Goal g;
    g.robot_id(id);
    g.target_m().x(x);
    g.target_m().y(y);
    g.tolerance_m(tolerance);
    return g;
  };
  ASSERT_TRUE(out.publish(goal(1, std::nan(""), 20, 1.5)));
  ASSERT_TRUE(out.publish(goal(1, 30, 20, std::nan(""))));
  ASSERT_TRUE(out.publish(goal(2, 35, 45, 1.5)));
  auto& in = static_cast<Probe<msg::GroundTruth>&>(*watcher);
  auto latest = [&](std::uint32_t id) {
    const auto samples = in.received();
    for (auto it = samples.rbegin(); it != samples.rend(); ++it) {
      if (it->robot_id() == id) return *it;
    }
    return msg::GroundTruth{};
  };
  const auto gap = [&](std::uint32_t id, double x, double y) {
    const auto state = latest(id);
    return std::hypot(state.body_pose().position_m().x() - x,
                      state.body_pose().position_m().y() - y);
  };
  ASSERT_TRUE(wait_until([&] { return latest(2).robot_id() == 2 && gap(2, 35, 45) <= 1.5; },
                         std::chrono::seconds(30)));
  EXPECT_EQ(world.dropped_goals(), 2);
  EXPECT_EQ(latest(1).body_pose().position_m().x(), 10.0) << "robot 1 held still";
  EXPECT_EQ(latest(1).body_pose().position_m().y(), 10.0);
  // Its next good goal is followed.
  ASSERT_TRUE(out.publish(goal(1, 14, 13, 1.0)));
  ASSERT_TRUE(wait_until([&] { return latest(1).robot_id() == 1 && gap(1, 14, 13) <= 1.0; },
                         std::chrono::seconds(30)));
  std::vector<std::string> warnings;
  for (const auto& s : static_cast<Probe<msg::ComponentStatus>&>(*status).received()) {
    if (s.component_name() == "world" && s.level() == msg::StatusLevel::STATUS_WARNING) {
      warnings.push_back(s.message().to_string());
    }
  }
  container.shutdown();
  for (const auto& sample : in.received()) {
    ASSERT_TRUE(std::isfinite(sample.body_pose().position_m().x()));
    ASSERT_TRUE(std::isfinite(sample.body_pose().position_m().y()));
    ASSERT_TRUE(std::isfinite(sample.body_pose().orientation().z()));
  }
  ASSERT_EQ(warnings.size(), 1u) << "once per robot";
  EXPECT_NE(warnings[0].find("robot 1"), std::string::npos) << warnings[0];
}

TEST(AbstractWorldComponent, BadParametersNameTheField) {
  const char* cases[][2] = {
      {"{placement: spiral}", "placement"},
      {"{placement: explicit, robot_count: 2, start_positions_m: [1, 2, 3]}", "start_positions_m"},
      {"{placement: explicit, robot_count: 1, start_positions_m: [60, 2]}", "outside the field"},
      {"{robot_count: 2, robot_ids: [1, 1]}", "listed twice"},
      {"{idle: wander}", "idle"},
      {"{start_positions_m: [1, 2]}", "only read with placement: explicit"},
  };
  for (const auto& [params, expected] : cases) {
    components::runtime::Container container(
        container_config(std::string("components:\n  - type: abstract_world\n    params: ") +
                         params + "\n"),
        builtin_registry());
    try {
      container.configure();
      ADD_FAILURE() << params << " was accepted";
    } catch (const sim::config::ConfigError& error) {
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos)
          << params << ": " << error.what();
    }
  }
}

TEST(AbstractWorldComponent, CentrePlacementSpreadsRobotsOnACircle) {
  auto params = params_of("{robot_count: 4, spread_m: 3, width_m: 40, height_m: 20}");
  const auto spec = components::abstract_world::read_abstract_world_spec(params);
  ASSERT_EQ(spec.robots.size(), 4u);
  for (const auto& robot : spec.robots) {
    EXPECT_NEAR(std::hypot(robot.x_m - 20, robot.y_m - 10), 3.0, 1e-12);
    EXPECT_NEAR(std::atan2(robot.y_m - 10, robot.x_m - 20), robot.heading_rad, 1e-12)
        << "faces outward";
  }
  EXPECT_NEAR(spec.robots[1].x_m, 20.0, 1e-12);
  EXPECT_NEAR(spec.robots[1].y_m, 13.0, 1e-12);
}

}  // namespace
}  // namespace icosa::testing
