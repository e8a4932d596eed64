// The container hosts components named in YAML, rejects unknown ones, and
// drives timers from the world's clock when the file asks for sim time.
#include "components/runtime/container.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "components/builtin_components.hpp"
#include "components/runtime/message_time.hpp"
#include "tests/components/runtime/probe_component.hpp"

namespace icosa::testing {
namespace {

using namespace std::chrono_literals;

// Counts its timer's fires; the count is read by the test.
std::atomic<int> ticker_fires{0};

class Ticker final : public components::runtime::Component {
 public:
  using Component::Component;

 private:
  void on_configure(components::runtime::Parameters& params) override {
    create_timer_hz(params.get<double>("rate_hz", 10.0), [] { ticker_fires.fetch_add(1); });
  }
};

// Counts on_finish() calls (a component writing its results); `fail` makes it throw there.
std::atomic<int> finished{0};

class Finisher final : public components::runtime::Component {
 public:
  using Component::Component;

 private:
  void on_configure(components::runtime::Parameters& params) override {
    fail_ = params.get("fail", false);
  }
  void on_finish() override {
    if (fail_) throw std::runtime_error("cannot write results: disk full");
    finished.fetch_add(1);
  }
  bool fail_ = false;
};

components::runtime::ComponentRegistry test_registry() {
  components::runtime::ComponentRegistry registry;
  components::register_builtin_components(registry);
  registry.add<Ticker>("ticker", "counts timer fires");
  registry.add<Finisher>("finisher", "counts on_finish calls");
  return registry;
}

components::runtime::ContainerConfig config_from(const std::string& yaml) {
  components::runtime::ContainerConfig config = components::runtime::parse_container_config(
      sim::config::YamlField::load_string(yaml, "mission.yaml"));
  config.participant = components::runtime::apply_environment(config.participant);
  return config;
}

TEST(Container, StartsComponentsFromYamlAndTheyExchangeData) {
  const auto config = config_from(R"(
components:
  - type: demo_robot
    name: robots
    params: {robot_ids: [7, 8], rate_hz: 50}
  - type: demo_commander
    params: {robot_ids: [7, 8], rate_hz: 20}
)");
  components::runtime::Container container(config, test_registry());
  container.configure();
  container.activate();
  ASSERT_EQ(container.components().size(), 2u);
  for (const auto& component : container.components()) {
    EXPECT_EQ(component->state(), components::runtime::LifecycleState::active) << component->name();
  }
  EXPECT_EQ(container.components()[0]->name(), "robots");
  EXPECT_EQ(container.components()[1]->name(), "demo_commander");

  auto watcher = components::runtime::make_component<Probe<msg::GroundTruth>>(
      test_context("watcher"), components::runtime::topics::ground_truth,
      components::runtime::SubscriptionOptions{8}, true);
  watcher->configure();
  watcher->activate();
  auto& seen = static_cast<Probe<msg::GroundTruth>&>(*watcher);
  ASSERT_TRUE(wait_until([&] { return seen.received_count() >= 5; }));
  for (const auto& state : seen.received()) EXPECT_EQ(state.robot_id(), 8u);

  container.shutdown();
  EXPECT_TRUE(container.components().empty());
}

TEST(Container, UnknownTypeIsRejectedWithTheKnownTypes) {
  const auto config = config_from("components:\n  - type: demo_robot\n  - type: demo_robto\n");
  try {
    components::runtime::Container container(config, test_registry());
    FAIL() << "an unknown component type was accepted";
  } catch (const sim::config::ConfigError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("mission.yaml:3:"), std::string::npos) << message;
    EXPECT_NE(message.find("unknown component type 'demo_robto'"), std::string::npos) << message;
    EXPECT_NE(message.find("demo_robot, "), std::string::npos) << message;
    EXPECT_NE(message.find("ticker"), std::string::npos) << message;
  }
}

TEST(Container, BadParameterFailsConfigureWithItsLocation) {
  const auto config =
      config_from("components:\n  - type: demo_robot\n    params:\n      rate_hz: often\n");
  components::runtime::Container container(config, test_registry());
  try {
    container.configure();
    FAIL() << "a bad parameter was accepted";
  } catch (const sim::config::ConfigError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("mission.yaml:4:"), std::string::npos) << message;
    EXPECT_NE(message.find("components[0].params.rate_hz"), std::string::npos) << message;
  }
}

// The check comes before anything runs: a bad parameter in the last entry leaves the first
// component (a robot that would publish at 50 Hz) finalized, having published nothing.
TEST(Container, ABadParameterAnywhereStartsNothing) {
  auto listener = components::runtime::make_component<Probe<msg::GroundTruth>>(
      test_context("listener"), components::runtime::topics::ground_truth);
  listener->configure();
  listener->activate();
  const auto config = config_from(
      "components:\n"
      "  - type: demo_robot\n    params: {robot_ids: [5], rate_hz: 50}\n"
      "  - type: flow_monitor\n    params: {report_period_s: -1}\n");
  components::runtime::Container container(config, test_registry());
  try {
    container.configure();
    FAIL() << "a bad parameter was accepted";
  } catch (const sim::config::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("components[1].params.report_period_s"),
              std::string::npos)
        << error.what();
  }
  ASSERT_TRUE(container.components().empty() ||
              container.components()[0]->state() == components::runtime::LifecycleState::finalized);
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(static_cast<Probe<msg::GroundTruth>&>(*listener).received_count(), 0u);
}

TEST(Container, ShutdownGoesOnWhenAComponentFails) {
  finished = 0;
  components::runtime::Container container(config_from(R"(
components:
  - {type: finisher, name: first}
  - {type: finisher, name: broken, params: {fail: true}}
  - {type: finisher, name: last}
)"),
                                           test_registry());
  container.configure();
  container.activate();
  try {
    container.shutdown();
    ADD_FAILURE() << "a failing on_finish was not reported";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("'broken'"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("disk full"), std::string::npos) << error.what();
  }
  EXPECT_EQ(finished, 2) << "the components beside the broken one must still finish";
  EXPECT_TRUE(container.components().empty());
  EXPECT_NO_THROW(container.shutdown());
}

// Results are written only by components that ran: not after a failed configure, not after
// an interrupted start.
TEST(Container, OnlyComponentsThatRanWriteResults) {
  finished = 0;
  {
    components::runtime::Container container(
        config_from("components:\n  - {type: finisher}\n  - {type: ticker, params: {rate: 1}}\n"),
        test_registry());
    EXPECT_THROW(container.configure(), sim::config::ConfigError);
  }
  EXPECT_EQ(finished, 0);
  {
    components::runtime::Container container(
        config_from("components:\n  - {type: finisher, name: a}\n  - {type: finisher, name: b}\n"),
        test_registry());
    int asked = 0;
    container.configure();
    EXPECT_THROW(container.activate([&] { return ++asked == 2; }),
                 components::runtime::StartInterrupted);
    EXPECT_FALSE(container.components()[0]->ran()) << "a rolled-back activation did not run";
    container.shutdown();
  }
  EXPECT_EQ(finished, 0);
  {
    components::runtime::Container container(config_from("components:\n  - {type: finisher}\n"),
                                             test_registry());
    container.configure();
    container.activate();
  }
  EXPECT_EQ(finished, 1) << "a component that ran finishes at shutdown";
}

TEST(Container, SimClockDrivesTimers) {
  const auto config =
      config_from("clock: sim\ncomponents:\n  - type: ticker\n    params: {rate_hz: 10}\n");
  components::runtime::Container container(config, test_registry());
  container.configure();
  container.activate();
  ticker_fires = 0;
  // Play the world: publish sim time from 0 to 2 s in 20 ms steps.
  auto world = components::runtime::make_component<Probe<msg::Clock>>(
      test_context("world"), components::runtime::topics::clock,
      components::runtime::SubscriptionOptions{}, false);
  world->configure();
  world->activate();
  auto& clock_out = static_cast<Probe<msg::Clock>&>(*world);
  ASSERT_TRUE(wait_until([&] { return clock_out.matched_readers() >= 1; }));
  auto publish_time = [&](double seconds) {
    msg::Clock sample;
    sample.sim_time(
        components::runtime::to_message_time(components::runtime::from_seconds(seconds)));
    clock_out.publish(sample);
  };
  publish_time(0.0);
  ASSERT_TRUE(
      wait_until([&] { return container.clock().now() == components::runtime::Timestamp(0); }));
  std::this_thread::sleep_for(300ms);  // wall time alone fires nothing
  EXPECT_EQ(ticker_fires.load(), 0);
  for (int step = 1; step <= 100; ++step) publish_time(step * 0.02);
  ASSERT_TRUE(wait_until(
      [&] { return container.clock().now() == components::runtime::from_seconds(2.0); }));
  ASSERT_TRUE(wait_until([&] { return ticker_fires.load() == 20; })) << ticker_fires.load();
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(ticker_fires.load(), 20);  // sim time stopped: so did the timer
}

}  // namespace
}  // namespace icosa::testing
