// `icosa topic|node ...` against a running demo container, and `icosa run`
// itself: clean stop on SIGINT, --duration and the flow_monitor summary file.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

using icosa::testing::CommandResult;

// Each test gets the small demo running on this binary's domain.
class CliIntrospection : public ::testing::Test {
 protected:
  void SetUp() override {
    container_ = std::make_unique<BackgroundContainer>(fixture("small_demo.yaml"));
    ASSERT_TRUE(container_->wait_until_running()) << container_->describe();
  }
  void TearDown() override { container_.reset(); }

  std::unique_ptr<BackgroundContainer> container_;
};

TEST_F(CliIntrospection, TopicListShowsTopicsWithTypes) {
  const CommandResult result = run_icosa({"topic", "list", "--wait", "2"});
  SCOPED_TRACE(describe(result));
  ASSERT_EQ(result.exit_code, 0);
  const std::vector<std::pair<std::string, std::string>> expected{
      {"ground_truth", "icosa::msg::GroundTruth"},
      {"muscle_state", "icosa::msg::MuscleState"},
      {"muscle_command", "icosa::msg::MuscleCommand"},
      {"clock", "icosa::msg::Clock"}};
  const auto lines = lines_of(result.out);
  for (const auto& [topic, type] : expected) {
    bool found = false;
    for (const auto& line : lines) {
      found = found || (line.rfind(topic + " ", 0) == 0 && contains(line, type));
    }
    EXPECT_TRUE(found) << "no line for " << topic << " with type " << type;
  }
}

TEST_F(CliIntrospection, TopicListJsonParses) {
  const CommandResult result = run_icosa({"topic", "list", "--wait", "2", "--json"});
  SCOPED_TRACE(describe(result));
  ASSERT_EQ(result.exit_code, 0);
  const auto topics = nlohmann::json::parse(result.out);
  ASSERT_TRUE(topics.is_array());
  bool found = false;
  for (const auto& t : topics) {
    if (t.at("topic") == "ground_truth") {
      found = true;
      EXPECT_EQ(t.at("type"), "icosa::msg::GroundTruth");
      EXPECT_GE(t.at("writers").get<int>(), 1);
      EXPECT_GE(t.at("readers").get<int>(), 1);  // flow_monitor reads it
    }
  }
  EXPECT_TRUE(found);
}

TEST_F(CliIntrospection, NodeListShowsActiveComponents) {
  const CommandResult result = run_icosa({"node", "list"});
  SCOPED_TRACE(describe(result));
  ASSERT_EQ(result.exit_code, 0);
  EXPECT_TRUE(contains(result.out, "pid " + std::to_string(container_->pid())));
  const std::vector<std::pair<std::string, std::string>> expected{{"clock", "clock_source"},
                                                                  {"robots", "demo_robot"},
                                                                  {"commander", "demo_commander"},
                                                                  {"monitor", "flow_monitor"}};
  for (const auto& [name, type] : expected) {
    const std::regex row("^\\s+" + name + "\\s+" + type + "\\s+active\\s*$");
    bool found = false;
    for (const auto& line : lines_of(result.out)) found = found || std::regex_match(line, row);
    EXPECT_TRUE(found) << "no active row for " << name << " (" << type << ")";
  }
}

TEST_F(CliIntrospection, NodeListJsonParses) {
  const CommandResult result = run_icosa({"node", "list", "--json"});
  SCOPED_TRACE(describe(result));
  ASSERT_EQ(result.exit_code, 0);
  const auto records = nlohmann::json::parse(result.out);
  ASSERT_TRUE(records.is_array());
  std::map<std::string, std::string> type_of;
  for (const auto& r : records) {
    if (r.at("pid").get<int>() != container_->pid()) continue;  // not our container
    EXPECT_EQ(r.at("state"), "active") << r.dump();
    type_of[r.at("component").get<std::string>()] = r.at("type").get<std::string>();
  }
  EXPECT_EQ(type_of, (std::map<std::string, std::string>{{"clock", "clock_source"},
                                                         {"robots", "demo_robot"},
                                                         {"commander", "demo_commander"},
                                                         {"monitor", "flow_monitor"}}));
}

// Four steady processes: every listing names all four. A listing that stopped at --wait
// missed one to four of them in 1-4 of 12 calls: a new participant sometimes learns of the
// others only at their periodic announcement, and a writer's latched announcements arrive
// after it matched (see Participant and list_components).
TEST_F(CliIntrospection, NodeListSeesEverySteadyProcessEachTime) {
  std::vector<std::unique_ptr<BackgroundContainer>> more;
  for (int i = 0; i < 3; ++i) {
    more.push_back(std::make_unique<BackgroundContainer>(fixture("small_demo.yaml")));
  }
  std::set<int> pids{container_->pid()};
  for (const auto& c : more) {
    ASSERT_TRUE(c->wait_until_running()) << c->describe();
    pids.insert(c->pid());
  }
  for (int call = 0; call < 6; ++call) {
    const CommandResult result = run_icosa({"node", "list", "--json", "--wait", "0.5"});
    ASSERT_EQ(result.exit_code, 0) << describe(result);
    std::set<int> seen;
    for (const auto& r : nlohmann::json::parse(result.out)) seen.insert(r.at("pid").get<int>());
    for (const int pid : pids) EXPECT_EQ(seen.count(pid), 1u) << "call " << call << ": pid " << pid;
  }
}

TEST_F(CliIntrospection, EchoJsonFiltersByRobot) {
  const CommandResult result = run_icosa({"topic", "echo", "ground_truth", "--robot", "1",
                                          "--count", "3", "--json", "--timeout", "10"});
  SCOPED_TRACE(describe(result));
  ASSERT_EQ(result.exit_code, 0);
  const auto lines = lines_of(result.out);
  ASSERT_EQ(lines.size(), 3u);
  for (const auto& line : lines) {
    const auto sample = nlohmann::json::parse(line);
    EXPECT_EQ(sample.at("robot_id"), 1) << line;
    EXPECT_TRUE(sample.contains("body_pose")) << line;
  }
}

TEST_F(CliIntrospection, EchoPrintsReadableText) {
  const CommandResult result =
      run_icosa({"topic", "echo", "muscle_state", "--count", "1", "--timeout", "10"});
  SCOPED_TRACE(describe(result));
  ASSERT_EQ(result.exit_code, 0);
  EXPECT_TRUE(contains(result.out, "rest_lengths_m:"));
  EXPECT_TRUE(contains(result.out, "robot_id:"));
}

TEST_F(CliIntrospection, EchoTimesOutWithoutSamples) {
  // Nobody publishes goals: exit non-zero after the timeout, with a message.
  const CommandResult result =
      run_icosa({"topic", "echo", "goal", "--count", "1", "--timeout", "1"});
  SCOPED_TRACE(describe(result));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(contains(result.err, "goal"));
  EXPECT_TRUE(result.out.empty());
}

// The rate of `icosa topic hz`'s last report, which averages the most samples (-1: none).
double last_reported_rate_hz(const CommandResult& result) {
  std::smatch match;
  double rate_hz = -1;
  for (const auto& line : lines_of(result.out)) {
    if (std::regex_search(line, match, std::regex("average rate: ([0-9.]+) Hz"))) {
      rate_hz = std::stod(match[1]);
    }
  }
  return rate_hz;
}

TEST_F(CliIntrospection, HzReportsTheConfiguredRate) {
  const CommandResult result = run_icosa({"topic", "hz", "ground_truth", "--duration", "3"});
  SCOPED_TRACE(describe(result));
  ASSERT_EQ(result.exit_code, 0);
  // 3 robots at 20 Hz is 60 Hz.
  EXPECT_GT(last_reported_rate_hz(result), 30.0);
  EXPECT_LT(last_reported_rate_hz(result), 90.0);
}

TEST_F(CliIntrospection, HzForOneRobot) {
  const CommandResult result =
      run_icosa({"topic", "hz", "ground_truth", "--robot", "2", "--duration", "3"});
  SCOPED_TRACE(describe(result));
  ASSERT_EQ(result.exit_code, 0);
  EXPECT_GT(last_reported_rate_hz(result), 10.0);
  EXPECT_LT(last_reported_rate_hz(result), 30.0);
}

TEST_F(CliIntrospection, SigintStopsCleanlyWithSummary) {
  // Let samples flow first, so the summary has something to show.
  const CommandResult echo =
      run_icosa({"topic", "echo", "ground_truth", "--count", "1", "--timeout", "10"});
  ASSERT_EQ(echo.exit_code, 0) << describe(echo);
  const int code = container_->stop(SIGINT);
  SCOPED_TRACE(container_->describe());
  EXPECT_EQ(code, 0);
  const std::string out = container_->stdout_text();
  EXPECT_TRUE(contains(out, "What flowed"));
  EXPECT_TRUE(contains(out, "stopped cleanly"));
  // The ground_truth row counts samples from all three robots.
  EXPECT_TRUE(std::regex_search(out, std::regex("ground_truth\\s+[1-9][0-9]*\\s+0: [1-9][0-9]*, "
                                                "1: [1-9][0-9]*, 2: [1-9][0-9]*")));
}

TEST_F(CliIntrospection, NodeListForgetsAStoppedContainer) {
  ASSERT_EQ(container_->stop(SIGINT), 0) << container_->describe();
  const CommandResult result = run_icosa({"node", "list", "--json"});
  SCOPED_TRACE(describe(result));
  ASSERT_EQ(result.exit_code, 0);
  for (const auto& r : nlohmann::json::parse(result.out)) {
    EXPECT_NE(r.at("pid").get<int>(), container_->pid()) << "still listed: " << r.dump();
  }
}

// `topic echo` without --count and `topic hz` without --duration run until
// a signal, then exit 0 (and promptly: the wait below is only a backstop).
void expect_stops_on_signal(std::vector<std::string> args, const std::string& first_output,
                            int signal) {
  args.insert(args.begin(), icosa_path());
  icosa::testing::ChildProcess child(args);
  ASSERT_TRUE(
      icosa::testing::wait_until([&] { return contains(child.stdout_text(), first_output); }, 10s))
      << child.stdout_text() << child.stderr_text();
  child.send_signal(signal);
  EXPECT_EQ(child.wait(10s), 0) << child.stderr_text();
}

TEST_F(CliIntrospection, EchoRunsUntilSigint) {
  expect_stops_on_signal({"topic", "echo", "clock"}, "sim_time", SIGINT);
}

TEST_F(CliIntrospection, HzRunsUntilSigterm) {
  expect_stops_on_signal({"topic", "hz", "muscle_state"}, "average rate", SIGTERM);
}

// --- icosa run --duration -----------------------------------------------------

TEST(CliRun, DurationExitsAndWritesSummary) {
  TemporaryDirectory dir;
  const auto summary = dir.path() / "out" / "flow_summary.json";
  const auto mission = dir.path() / "mission.yaml";
  {
    // The small demo with a summary file in this test's own directory.
    std::ifstream in(fixture("small_demo.yaml"));
    std::ofstream out(mission);
    out << in.rdbuf() << "      summary_file: " << summary.string() << "\n";
  }
  const CommandResult result = run_icosa({"run", mission.string(), "--duration", "2"}, {}, 20s);
  SCOPED_TRACE(describe(result));
  ASSERT_EQ(result.exit_code, 0);
  EXPECT_TRUE(contains(result.out, "duration reached"));
  EXPECT_TRUE(contains(result.out, "What flowed"));

  std::ifstream in(summary);
  ASSERT_TRUE(in.good()) << "no summary file at " << summary;
  const auto json = nlohmann::json::parse(in);
  for (const char* topic : {"ground_truth", "muscle_state", "muscle_command"}) {
    SCOPED_TRACE(topic);
    const auto& flow = json.at("topics").at(topic);
    EXPECT_GT(flow.at("samples").get<int>(), 0);
    for (const char* robot : {"0", "1", "2"}) {
      ASSERT_TRUE(flow.at("per_robot").contains(robot)) << robot << " in " << flow.dump();
      EXPECT_GT(flow.at("per_robot").at(robot).get<int>(), 0) << robot;
    }
  }
  EXPECT_FALSE(std::filesystem::exists(summary.string() + ".tmp"));
}

TEST(CliRun, ShippedDemoMissionRuns) {
  // config/missions/demo.yaml as a user runs it; ICOSA_DOMAIN_ID (from CTest)
  // overrides its domain_id, and its relative summary path lands in `dir`.
  TemporaryDirectory dir;
  const std::string mission = std::string(ICOSA_SOURCE_DIR) + "/config/missions/demo.yaml";
  const CommandResult result =
      icosa::testing::run_command({"/bin/sh", "-c",
                                   "cd '" + dir.path().string() + "' && exec '" + icosa_path() +
                                       "' run '" + mission + "' --duration 1"},
                                  20s);
  SCOPED_TRACE(describe(result));
  ASSERT_EQ(result.exit_code, 0);
  EXPECT_TRUE(contains(result.out, "What flowed"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "runs/demo/flow_summary.json"));
}

}  // namespace
}  // namespace icosa::cli_testing
