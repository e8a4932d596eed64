// Component::log and report() reach the topic `log`: level, component, process and the
// component's own clock (sim time under a sim clock) travel with the text.
#include <gtest/gtest.h>

#include "components/runtime/participant.hpp"
#include "tests/components/runtime/probe_component.hpp"

namespace icosa::testing {
namespace {

using namespace std::chrono_literals;

// Logs on command, on whatever clock it was given.
class Talker final : public components::runtime::Component {
 public:
  using Component::Component;
  void say(components::runtime::LogLevel level, const std::string& text) { log(level, text); }
  void warn(const std::string& text) { report(components::runtime::StatusLevel::warning, text); }
};

struct LogFixture : ::testing::Test {
  void SetUp() override {
    listener = components::runtime::make_component<Probe<msg::LogEntry>>(
        test_context("log_listener"), components::runtime::topics::log);
    listener->configure();
    listener->activate();
    clock->set_time(components::runtime::from_seconds(42.5));
    talker = components::runtime::make_component<Talker>(
        components::runtime::ComponentContext{"talker", "talker", test_participant(), clock});
    talker->configure();
    talker->activate();
  }
  Probe<msg::LogEntry>& probe() { return static_cast<Probe<msg::LogEntry>&>(*listener); }
  Talker& speaker() { return static_cast<Talker&>(*talker); }
  std::vector<msg::LogEntry> from_talker() {
    std::vector<msg::LogEntry> entries;
    for (const auto& entry : probe().received()) {
      if (entry.component_name() == "talker") entries.push_back(entry);
    }
    return entries;
  }

  std::shared_ptr<components::runtime::SimClock> clock =
      std::make_shared<components::runtime::SimClock>();
  components::runtime::ComponentPtr listener;
  components::runtime::ComponentPtr talker;
};

TEST_F(LogFixture, EveryLevelArrivesWithItsComponentNodeAndSimStamp) {
  speaker().say(components::runtime::LogLevel::debug, "d");
  speaker().say(components::runtime::LogLevel::info, "i");
  speaker().say(components::runtime::LogLevel::warning, "w");
  speaker().say(components::runtime::LogLevel::error, "e");
  ASSERT_TRUE(wait_until([&] { return from_talker().size() == 4; }, 5s))
      << from_talker().size() << " entries";
  const auto entries = from_talker();
  const std::vector<msg::LogLevel> levels{msg::LogLevel::LOG_DEBUG, msg::LogLevel::LOG_INFO,
                                          msg::LogLevel::LOG_WARNING, msg::LogLevel::LOG_ERROR};
  const std::vector<std::string> texts{"d", "i", "w", "e"};
  for (std::size_t i = 0; i < entries.size(); ++i) {
    EXPECT_EQ(entries[i].level(), levels[i]);
    EXPECT_EQ(entries[i].text().to_string(), texts[i]);
    EXPECT_EQ(entries[i].node().to_string(), test_participant()->node_id());
    EXPECT_EQ(entries[i].stamp().sec(), 42);
    EXPECT_EQ(entries[i].stamp().nanosec(), 500000000u);
  }
}

TEST_F(LogFixture, AReportedWarningIsAlsoALogLine) {
  speaker().warn("robot 3 is too fast");
  ASSERT_TRUE(wait_until([&] { return !from_talker().empty(); }, 5s));
  EXPECT_EQ(from_talker().front().level(), msg::LogLevel::LOG_WARNING);
  EXPECT_EQ(from_talker().front().text().to_string(), "robot 3 is too fast");
}

TEST_F(LogFixture, ABurstOfLinesIsNotLost) {
  for (int i = 0; i < 80; ++i)
    speaker().say(components::runtime::LogLevel::info, std::to_string(i));
  ASSERT_TRUE(wait_until([&] { return from_talker().size() == 80; }, 10s))
      << from_talker().size() << " of 80";
  EXPECT_EQ(from_talker().back().text().to_string(), "79");
}

}  // namespace
}  // namespace icosa::testing
