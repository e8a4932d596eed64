// Typed publishers and subscriptions within one process: intact samples,
// robot content filters, lifecycle gating, latched delivery.
#include <gtest/gtest.h>

#include <thread>

#include "tests/components/runtime/probe_component.hpp"

namespace icosa::testing {
namespace {

using namespace std::chrono_literals;
using components::runtime::QosPreset;
using components::runtime::TopicSpec;

template <class Message>
components::runtime::ComponentPtr probe(const std::string& name, TopicSpec<Message> spec,
                                        components::runtime::SubscriptionOptions options = {},
                                        bool subscribe = true) {
  return components::runtime::make_component<Probe<Message>>(test_context(name), spec, options,
                                                             subscribe);
}

template <class Message>
Probe<Message>& as_probe(components::runtime::ComponentPtr& component) {
  return static_cast<Probe<Message>&>(*component);
}

void start(components::runtime::ComponentPtr& component) {
  component->configure();
  component->activate();
}

TEST(PubSub, MuscleStatesArriveIntactAndInOrder) {
  constexpr TopicSpec<msg::MuscleState> topic{"test/intact_muscles", QosPreset::command};
  auto sender = probe("sender", topic, {}, false);
  auto receiver = probe("receiver", topic);
  start(sender);
  start(receiver);
  auto& out = as_probe<msg::MuscleState>(sender);
  ASSERT_TRUE(wait_until([&] { return out.matched_readers() >= 1; }));
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(out.publish(distinct_muscle_state(i % 5, i)));
  auto& in = as_probe<msg::MuscleState>(receiver);
  ASSERT_TRUE(wait_until([&] { return in.received_count() == 50; }));
  const auto received = in.received();
  for (int i = 0; i < 50; ++i) EXPECT_EQ(received[i], distinct_muscle_state(i % 5, i)) << i;
}

// Fast DDS's default resource limits hold 10 instances: a keyed topic must carry more robots.
TEST(PubSub, OneWriterCarriesTwentyFourRobots) {
  for (const QosPreset preset : {QosPreset::sensor_data, QosPreset::command}) {
    const TopicSpec<msg::MuscleState> topic{
        preset == QosPreset::command ? "test/many_robots_command" : "test/many_robots_sensor",
        preset};
    auto sender = probe("sender", topic, {}, false);
    auto receiver = probe("receiver", topic);
    start(sender);
    start(receiver);
    auto& out = as_probe<msg::MuscleState>(sender);
    ASSERT_TRUE(wait_until([&] { return out.matched_readers() >= 1; }));
    for (std::uint32_t robot = 0; robot < 24; ++robot) {
      ASSERT_TRUE(out.publish(distinct_muscle_state(robot, 1))) << "robot " << robot;
    }
    auto& in = as_probe<msg::MuscleState>(receiver);
    ASSERT_TRUE(wait_until([&] { return in.received_count() == 24; })) << in.received_count();
  }
}

TEST(PubSub, GroundTruthWithNestedArraysArrivesIntact) {
  constexpr TopicSpec<msg::GroundTruth> topic{"test/intact_robots", QosPreset::command};
  auto sender = probe("sender", topic, {}, false);
  auto receiver = probe("receiver", topic);
  start(sender);
  start(receiver);
  msg::GroundTruth state;
  state.robot_id(9);
  state.body_pose().position_m().z(0.65);
  state.body_pose().orientation().w(0.5);
  state.body_velocity().angular_rad_s().y(-1.25);
  for (int i = 0; i < 12; ++i) {
    state.rod_end_positions_m()[i].x(i * 0.1);
    state.rod_end_positions_m()[i].z(-i * 0.2);
    state.rod_end_in_contact()[i] = i % 4 == 0;
    state.rod_end_contact_force_n()[i] = i % 4 == 0 ? 10.0 + i : 0.0;
  }
  state.base_face(17);
  auto& out = as_probe<msg::GroundTruth>(sender);
  ASSERT_TRUE(wait_until([&] { return out.matched_readers() >= 1; }));
  ASSERT_TRUE(out.publish(state));
  auto& in = as_probe<msg::GroundTruth>(receiver);
  ASSERT_TRUE(wait_until([&] { return in.received_count() == 1; }));
  EXPECT_EQ(in.received()[0], state);
}

TEST(PubSub, RobotFilterDeliversOnlyThatRobot) {
  constexpr TopicSpec<msg::MuscleState> topic{"test/filtered", QosPreset::command};
  auto sender = probe("sender", topic, {}, false);
  auto only_three = probe("only_three", topic, components::runtime::SubscriptionOptions{3});
  auto everyone = probe("everyone", topic);
  start(sender);
  start(only_three);
  start(everyone);
  auto& out = as_probe<msg::MuscleState>(sender);
  ASSERT_TRUE(wait_until([&] { return out.matched_readers() >= 2; }));
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(out.publish(distinct_muscle_state(i % 5, i)));
  auto& all = as_probe<msg::MuscleState>(everyone);
  ASSERT_TRUE(wait_until([&] { return all.received_count() == 50; }));
  auto& three = as_probe<msg::MuscleState>(only_three);
  ASSERT_TRUE(wait_until([&] { return three.received_count() == 10; }));
  std::this_thread::sleep_for(100ms);  // nothing else trickles in
  const auto received = three.received();
  ASSERT_EQ(received.size(), 10u);
  for (const auto& state : received) EXPECT_EQ(state.robot_id(), 3u);
}

TEST(PubSub, RobotFilterOnTopicWithoutRobotIdIsRefused) {
  auto component = probe("bad_filter", components::runtime::topics::poi_set,
                         components::runtime::SubscriptionOptions{1});
  EXPECT_THROW(component->configure(), std::logic_error);
}

TEST(PubSub, InactiveComponentPublishesNothing) {
  constexpr TopicSpec<msg::MuscleState> topic{"test/gated", QosPreset::command};
  auto sender = probe("sender", topic, {}, false);
  auto receiver = probe("receiver", topic);
  sender->configure();  // configured, not active
  start(receiver);
  auto& out = as_probe<msg::MuscleState>(sender);
  auto& in = as_probe<msg::MuscleState>(receiver);
  ASSERT_TRUE(wait_until([&] { return out.matched_readers() >= 1; }));
  EXPECT_FALSE(out.publish(distinct_muscle_state(1, 1)));
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(in.received_count(), 0u);

  sender->activate();
  EXPECT_TRUE(out.publish(distinct_muscle_state(1, 2)));
  ASSERT_TRUE(wait_until([&] { return in.received_count() == 1; }));

  sender->deactivate();
  EXPECT_FALSE(out.publish(distinct_muscle_state(1, 3)));
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(in.received_count(), 1u);
  EXPECT_EQ(in.received()[0], distinct_muscle_state(1, 2));
}

TEST(PubSub, InactiveComponentRunsNoCallbacks) {
  constexpr TopicSpec<msg::MuscleState> topic{"test/gated_callbacks", QosPreset::command};
  auto sender = probe("sender", topic, {}, false);
  auto receiver = probe("receiver", topic);
  start(sender);
  receiver->configure();
  auto& out = as_probe<msg::MuscleState>(sender);
  auto& in = as_probe<msg::MuscleState>(receiver);
  ASSERT_TRUE(wait_until([&] { return out.matched_readers() >= 1; }));
  out.publish(distinct_muscle_state(0, 0));
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(in.received_count(), 0u);
  receiver->activate();
  out.publish(distinct_muscle_state(0, 1));
  ASSERT_TRUE(wait_until([&] { return in.received_count() == 1; }));
  EXPECT_EQ(in.received()[0], distinct_muscle_state(0, 1));
}

TEST(PubSub, LatchedTopicReachesLateJoiner) {
  constexpr TopicSpec<msg::PoiSet> topic{"test/latched_pois", QosPreset::latched};
  auto sender = probe("sender", topic, {}, false);
  start(sender);
  msg::PoiSet pois;
  pois.observation_radius_m(2.5);
  for (std::uint32_t i = 0; i < 3; ++i) {
    msg::Poi poi;
    poi.poi_id(i);
    poi.position_m().x(i * 10.0);
    poi.value(1.0 + i);
    pois.pois().push_back(poi);
  }
  ASSERT_TRUE(as_probe<msg::PoiSet>(sender).publish(pois));
  std::this_thread::sleep_for(50ms);
  auto late = probe("late", topic);  // created after the sample was written
  start(late);
  auto& in = as_probe<msg::PoiSet>(late);
  ASSERT_TRUE(wait_until([&] { return in.received_count() >= 1; })) << in.received_count();
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(in.received_count(), 1u);
  EXPECT_EQ(in.received()[0], pois);
}

TEST(PubSub, LatchedSampleWaitsForActivation) {
  constexpr TopicSpec<msg::PoiSet> topic{"test/latched_waits", QosPreset::latched};
  auto sender = probe("sender", topic, {}, false);
  auto receiver = probe("receiver", topic);
  start(sender);
  receiver->configure();  // matched, but inactive
  auto& out = as_probe<msg::PoiSet>(sender);
  ASSERT_TRUE(wait_until([&] { return out.matched_readers() >= 1; }));
  msg::PoiSet first, second;
  first.observation_radius_m(1.0);
  second.observation_radius_m(2.0);
  ASSERT_TRUE(out.publish(first));
  ASSERT_TRUE(out.publish(second));
  std::this_thread::sleep_for(200ms);
  auto& in = as_probe<msg::PoiSet>(receiver);
  EXPECT_EQ(in.received_count(), 0u);  // no callback while inactive
  receiver->activate();
  ASSERT_TRUE(wait_until([&] { return in.received_count() >= 1; }));
  std::this_thread::sleep_for(100ms);
  ASSERT_EQ(in.received_count(), 1u);  // only the latest (keep last 1)
  EXPECT_EQ(in.received()[0], second);
}

TEST(Lifecycle, TransitionsOutOfOrderAreRefused) {
  constexpr TopicSpec<msg::Goal> topic{"test/lifecycle", QosPreset::command};
  auto component = probe("lifecycle", topic);
  EXPECT_EQ(component->state(), components::runtime::LifecycleState::unconfigured);
  EXPECT_THROW(component->activate(), components::runtime::LifecycleError);
  EXPECT_THROW(component->deactivate(), components::runtime::LifecycleError);
  component->configure();
  EXPECT_EQ(component->state(), components::runtime::LifecycleState::inactive);
  EXPECT_THROW(component->configure(), components::runtime::LifecycleError);
  component->activate();
  EXPECT_EQ(component->state(), components::runtime::LifecycleState::active);
  component->shutdown();
  EXPECT_EQ(component->state(), components::runtime::LifecycleState::finalized);
  EXPECT_NO_THROW(component->shutdown());
  EXPECT_THROW(component->activate(), components::runtime::LifecycleError);
}

}  // namespace
}  // namespace icosa::testing
