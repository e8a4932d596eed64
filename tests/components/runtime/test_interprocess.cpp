// Samples cross a process boundary intact, and robot filters hold there too.
#include <gtest/gtest.h>
#include <signal.h>

#include "tests/components/runtime/probe_component.hpp"

namespace icosa::testing {
namespace {

using components::runtime::QosPreset;
using components::runtime::TopicSpec;

constexpr TopicSpec<msg::MuscleState> kRelayIn{"test/relay_in", QosPreset::command};
constexpr TopicSpec<msg::MuscleState> kRelayOut{"test/relay_out", QosPreset::command};

using MuscleProbe = Probe<msg::MuscleState>;

// Publishes marker samples (stamp.sec 0) until every receiver has one: then the
// whole path through the peer is matched both ways and nothing is lost.
void warm_up(MuscleProbe& out, std::initializer_list<MuscleProbe*> receivers, std::uint32_t robot) {
  msg::MuscleState marker;
  marker.robot_id(robot);
  ASSERT_TRUE(wait_until([&] {
    out.publish(marker);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    for (auto* receiver : receivers) {
      if (receiver->received_count() == 0) return false;
    }
    return true;
  }));
}

std::vector<msg::MuscleState> without_markers(const std::vector<msg::MuscleState>& samples) {
  std::vector<msg::MuscleState> real;
  for (const auto& sample : samples) {
    if (sample.stamp().sec() != 0) real.push_back(sample);
  }
  return real;
}

class InterProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    peer_ = std::make_unique<ChildProcess>(std::vector<std::string>{ICOSA_RELAY_PEER});
    ASSERT_TRUE(wait_until([&] {
      return peer_->stdout_text().find("relay ready") != std::string::npos;
    })) << peer_->stderr_text();
  }
  void TearDown() override {
    peer_->send_signal(SIGTERM);
    EXPECT_EQ(peer_->wait(), 0) << "the relay process did not shut down cleanly";
  }
  std::unique_ptr<ChildProcess> peer_;
};

TEST_F(InterProcess, SamplesArriveIntactThroughAnotherProcess) {
  auto sender = components::runtime::make_component<Probe<msg::MuscleState>>(
      test_context("sender"), kRelayIn, components::runtime::SubscriptionOptions{}, false);
  auto receiver = components::runtime::make_component<Probe<msg::MuscleState>>(
      test_context("receiver"), kRelayOut);
  for (auto* c : {sender.get(), receiver.get()}) {
    c->configure();
    c->activate();
  }
  auto& out = static_cast<Probe<msg::MuscleState>&>(*sender);
  auto& in = static_cast<Probe<msg::MuscleState>&>(*receiver);
  warm_up(out, {&in}, 0);
  for (int i = 0; i < 40; ++i) ASSERT_TRUE(out.publish(distinct_muscle_state(i % 4, i)));
  ASSERT_TRUE(wait_until([&] { return without_markers(in.received()).size() == 40; }));
  const auto received = without_markers(in.received());
  for (int i = 0; i < 40; ++i) EXPECT_EQ(received[i], distinct_muscle_state(i % 4, i)) << i;
}

TEST_F(InterProcess, RobotFilterHoldsAcrossProcesses) {
  auto sender = components::runtime::make_component<Probe<msg::MuscleState>>(
      test_context("sender"), kRelayIn, components::runtime::SubscriptionOptions{}, false);
  auto only_two = components::runtime::make_component<Probe<msg::MuscleState>>(
      test_context("only_two"), kRelayOut, components::runtime::SubscriptionOptions{2});
  auto everyone = components::runtime::make_component<Probe<msg::MuscleState>>(
      test_context("everyone"), kRelayOut);
  for (auto* c : {sender.get(), only_two.get(), everyone.get()}) {
    c->configure();
    c->activate();
  }
  auto& out = static_cast<Probe<msg::MuscleState>&>(*sender);
  auto& all = static_cast<Probe<msg::MuscleState>&>(*everyone);
  auto& two = static_cast<Probe<msg::MuscleState>&>(*only_two);
  warm_up(out, {&all, &two}, 2);
  for (int i = 0; i < 40; ++i) ASSERT_TRUE(out.publish(distinct_muscle_state(i % 4, i)));
  ASSERT_TRUE(wait_until([&] {
    return without_markers(all.received()).size() == 40 &&
           without_markers(two.received()).size() == 10;
  }));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto twos = without_markers(two.received());
  ASSERT_EQ(twos.size(), 10u);
  for (const auto& sample : twos) EXPECT_EQ(sample.robot_id(), 2u);
}

}  // namespace
}  // namespace icosa::testing
