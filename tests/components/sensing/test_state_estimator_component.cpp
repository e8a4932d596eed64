// The state estimator component over real Fast DDS: it copies ground truth when told to, and
// otherwise estimates a resting robot from the world's end-cap sensors alone (base face,
// orientation, position), and names a dead sensor in its health.
#include "components/sensing/state_estimator_component.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>

#include "components/runtime/message_time.hpp"
#include "components/world/world_component.hpp"
#include "tests/components/container_fixture.hpp"
#include "tests/components/runtime/probe_component.hpp"

namespace icosa::testing {
namespace {

namespace fs = std::filesystem;
using components::runtime::seconds_of;

constexpr double kDurationS = 3.0;

// A folder with a world file: robot 0 resting on hull face `face`, `sensors` as given.
struct WorldFolder {
  explicit WorldFolder(const std::string& name, int face, const std::string& sensors = "") {
    dir = fs::temp_directory_path() / ("icosa_estimator_" + name + "_" + std::to_string(getpid()));
    fs::create_directories(dir);
    world = dir / "world.yaml";
    std::ofstream(world) << "robots:\n  - {model: superball, position_m: [2, -1, 0.7], face: "
                         << face << "}\n"
                         << sensors;
  }
  ~WorldFolder() { fs::remove_all(dir); }
  fs::path dir, world;
};

std::string mission(const WorldFolder& folder, const std::string& estimator_params) {
  return "components:\n  - type: world\n    params: {world_file: " + folder.world.string() +
         ", duration_s: " + std::to_string(kDurationS) +
         "}\n  - type: state_estimator\n    params: {" + estimator_params + "}\n";
}

double angle_between(const msg::Quaternion& a, const msg::Quaternion& b) {
  const double dot = std::abs(a.w() * b.w() + a.x() * b.x() + a.y() * b.y() + a.z() * b.z());
  return 2.0 * std::acos(std::min(1.0, dot));
}

// Runs the mission until the world's duration, with probes on robot_state and ground_truth.
struct MissionRun {
  explicit MissionRun(const std::string& yaml)
      : container(container_config(yaml), builtin_registry()),
        states(components::runtime::make_component<Probe<msg::RobotState>>(
            test_context("states"), components::runtime::topics::robot_state)),
        truth(components::runtime::make_component<Probe<msg::GroundTruth>>(
            test_context("truth"), components::runtime::topics::ground_truth)) {
    for (auto* c : {states.get(), truth.get()}) {
      c->configure();
      c->activate();
    }
    container.configure();
    container.activate();
    const auto& world =
        static_cast<const components::world::WorldComponent&>(*container.components()[0]);
    finished = wait_until([&] { return world.sim_time_s() >= kDurationS - 1e-9; },
                          std::chrono::seconds(60));
    // The last estimates of the last instant.
    wait_until([&] { return last_state_time() >= kDurationS - 0.05; }, std::chrono::seconds(10));
    container.shutdown();
  }
  double last_state_time() const {
    const auto got = as<msg::RobotState>(states).received();
    return got.empty() ? -1.0 : seconds_of(got.back().stamp());
  }
  template <class Message>
  static Probe<Message>& as(const components::runtime::ComponentPtr& p) {
    return static_cast<Probe<Message>&>(*p);
  }
  // The truth sample stamped as `state` is, if any arrived.
  std::optional<msg::GroundTruth> truth_at(const msg::RobotState& state) const {
    for (const auto& t : as<msg::GroundTruth>(truth).received()) {
      if (t.stamp() == state.stamp()) return t;
    }
    return std::nullopt;
  }

  // The latest estimate stamped at or after `from_s` whose truth sample arrived, with that sample.
  std::pair<msg::RobotState, std::optional<msg::GroundTruth>> latest_state_with_truth(
      double from_s) const {
    const auto got = as<msg::RobotState>(states).received();
    for (auto it = got.rbegin(); it != got.rend() && seconds_of(it->stamp()) >= from_s; ++it) {
      if (auto t = truth_at(*it)) return {*it, t};
    }
    return {got.empty() ? msg::RobotState{} : got.back(), std::nullopt};
  }

  components::runtime::Container container;
  components::runtime::ComponentPtr states, truth;
  bool finished = false;
};

TEST(StateEstimatorComponent, CopiesTheTruthWhenToldTo) {
  const WorldFolder folder("copy", 5);
  MissionRun run(mission(folder, "source: ground_truth"));
  ASSERT_TRUE(run.finished);
  const auto states = MissionRun::as<msg::RobotState>(run.states).received();
  ASSERT_GT(states.size(), 50u);
  std::size_t compared = 0;
  for (const auto& state : states) {
    const auto truth = run.truth_at(state);
    if (!truth) continue;
    ++compared;
    EXPECT_EQ(state.body_pose(), truth->body_pose());
    EXPECT_EQ(state.base_face(), truth->base_face());
    EXPECT_EQ(state.rod_end_in_contact(), truth->rod_end_in_contact());
    EXPECT_EQ(state.source(), 1);
    EXPECT_EQ(state.base_face_source(), 3);
  }
  EXPECT_GT(compared, 50u);
}

TEST(StateEstimatorComponent, EstimatesARestingRobotFromItsSensorsAlone) {
  const WorldFolder folder("resting", 7);
  MissionRun run(mission(folder, "world_file: " + folder.world.string()));
  ASSERT_TRUE(run.finished);
  const auto states = MissionRun::as<msg::RobotState>(run.states).received();
  ASSERT_FALSE(states.empty());
  // ground_truth is best effort (sensor_data): a loaded machine may lose the last instant's sample,
  // so the check takes the latest estimate of the last half second whose truth arrived.
  const auto [last, truth] = run.latest_state_with_truth(kDurationS - 0.5);
  ASSERT_TRUE(truth) << "no ground_truth arrived for any estimate after "
                     << seconds_of(states.back().stamp()) - 0.5 << " s";
  EXPECT_EQ(last.source(), 0);
  EXPECT_EQ(last.base_face_source(), 1) << "from the contact switches";
  EXPECT_EQ(last.base_face(), truth->base_face());
  EXPECT_GE(truth->base_face(), 0) << "the robot must rest on a face for this test to mean much";
  EXPECT_LT(angle_between(last.body_pose().orientation(), truth->body_pose().orientation()),
            3.0 * M_PI / 180.0);
  EXPECT_LT(std::hypot(last.body_pose().position_m().x() - truth->body_pose().position_m().x(),
                       last.body_pose().position_m().y() - truth->body_pose().position_m().y()),
            0.2)
      << "it starts from the placement; the drop from 0.7 m onto the face moves the centre ~0.1 m";
  EXPECT_GT(last.orientation_covariance()[0], 0.0) << "an estimate says how sure it is";
  EXPECT_EQ(last.degraded_end_caps(), 0);
}

TEST(StateEstimatorComponent, HealthNamesADeadImuAndItsEndCap) {
  const WorldFolder folder(
      "dead_imu", 2,
      "sensors:\n  faults:\n    - {robot: 0, end_cap: 4, sensor: imu, kind: dead, from_s: 0.5}\n");
  auto statuses = components::runtime::make_component<Probe<msg::ComponentStatus>>(
      test_context("statuses"), components::runtime::topics::component_status);
  statuses->configure();
  statuses->activate();
  MissionRun run(mission(folder, "world_file: " + folder.world.string()));
  ASSERT_TRUE(run.finished);
  const auto states = MissionRun::as<msg::RobotState>(run.states).received();
  ASSERT_FALSE(states.empty());
  EXPECT_EQ(states.back().degraded_end_caps(), 1u << 4);
  bool named = false;
  for (const auto& status : static_cast<Probe<msg::ComponentStatus>&>(*statuses).received()) {
    const std::string message = status.message().to_string();
    named = named || (status.component_type() == "state_estimator" &&
                      status.level() == msg::StatusLevel::STATUS_WARNING &&
                      message.find("end cap 4: imu dead") != std::string::npos);
  }
  EXPECT_TRUE(named) << "component_status names the dead IMU";
  EXPECT_EQ(states.back().base_face(),
            MissionRun::as<msg::GroundTruth>(run.truth).received().back().base_face());
}

TEST(StateEstimatorComponent, ASampleWithANanIsDroppedAndTheEstimateStaysFinite) {
  components::runtime::Container container(
      container_config("components:\n  - type: state_estimator\n    params: {robot_ids: [4], "
                       "model: superball, start_m: [1, 2]}\n"),
      builtin_registry());
  container.configure();
  container.activate();
  const auto& estimator =
      static_cast<const components::sensing::StateEstimatorComponent&>(*container.components()[0]);
  auto samples = components::runtime::make_component<Probe<msg::EndCapSensors>>(
      test_context("samples"), components::runtime::topics::end_cap_sensors,
      components::runtime::SubscriptionOptions{}, false);
  auto clocks = components::runtime::make_component<Probe<msg::Clock>>(
      test_context("clocks"), components::runtime::topics::clock,
      components::runtime::SubscriptionOptions{}, false);
  auto states = components::runtime::make_component<Probe<msg::RobotState>>(
      test_context("states"), components::runtime::topics::robot_state);
  for (auto* c : {samples.get(), clocks.get(), states.get()}) {
    c->configure();
    c->activate();
  }
  msg::EndCapSensors poisoned;
  poisoned.robot_id(4);
  poisoned.end_cap(3);
  poisoned.specific_force_m_s2().z(std::nan(""));
  auto& sample_out = static_cast<Probe<msg::EndCapSensors>&>(*samples);
  ASSERT_TRUE(wait_until(
      [&] {
        sample_out.publish(poisoned);
        return estimator.dropped_samples() >= 1;
      },
      std::chrono::seconds(30)));
  msg::Clock tick;
  tick.sim_time(components::runtime::to_message_time(components::runtime::from_seconds(0.5)));
  auto& state_in = static_cast<Probe<msg::RobotState>&>(*states);
  ASSERT_TRUE(wait_until(
      [&] {
        static_cast<Probe<msg::Clock>&>(*clocks).publish(tick);
        return state_in.received_count() > 0;
      },
      std::chrono::seconds(30)));
  const msg::RobotState state = state_in.received().back();
  EXPECT_EQ(state.robot_id(), 4u);
  EXPECT_TRUE(std::isfinite(state.body_pose().orientation().w()));
  EXPECT_DOUBLE_EQ(state.body_pose().position_m().x(), 1.0) << "it sits at its start";
  container.shutdown();
}

}  // namespace
}  // namespace icosa::testing
