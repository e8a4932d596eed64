// Bad input to the `icosa` CLI: every user error gives one clear message on
// stderr and exit code 2, never a crash or a hang. Also: --help everywhere.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

using icosa::testing::CommandResult;

// --- container files ----------------------------------------------------------

TEST(CliContainerFileErrors, MalformedYamlNamesFileAndLine) {
  const std::string file = fixture("malformed_yaml.yaml");
  const CommandResult result = run_icosa({"run", file});
  expect_user_error(result, {file, "malformed YAML"});
  // The unclosed list starts on line 6; the parser may notice it a line later.
  std::smatch match;
  ASSERT_TRUE(std::regex_search(result.err, match, std::regex("malformed_yaml\\.yaml:(\\d+):")))
      << result.err;
  const int line = std::stoi(match[1]);
  EXPECT_GE(line, 6) << result.err;
  EXPECT_LE(line, 8) << result.err;
}

TEST(CliContainerFileErrors, WrongParameterTypeNamesFileLineAndFieldPath) {
  const std::string file = fixture("bad_param_type.yaml");
  expect_user_error(run_icosa({"run", file}),
                    {file + ":10:", "components[1].params.rate_hz", "fast", "a number"});
}

TEST(CliContainerFileErrors, UnknownTopLevelKeyIsNamed) {
  const std::string file = fixture("unknown_top_level_key.yaml");
  expect_user_error(run_icosa({"run", file}), {file + ":3:", "'compnents'", "components"});
}

TEST(CliContainerFileErrors, UnknownParameterIsNamed) {
  const std::string file = fixture("unknown_param.yaml");
  expect_user_error(run_icosa({"run", file}),
                    {file + ":7:", "'components[0].params.rate'", "unknown parameter"});
}

TEST(CliContainerFileErrors, UnknownComponentTypeListsKnownTypes) {
  const std::string file = fixture("unknown_component_type.yaml");
  expect_user_error(run_icosa({"run", file}),
                    {file + ":4:", "demo_robto", "demo_robot", "clock_source", "flow_monitor"});
}

TEST(CliContainerFileErrors, DomainIdOutOfRangeInFile) {
  const std::string file = fixture("domain_out_of_range.yaml");
  expect_user_error(run_icosa({"run", file}), {file + ":2:", "300", "0-232"});
}

TEST(CliContainerFileErrors, MissingFileIsNamed) {
  const std::string file = "/tmp/icosa_cli_test_no_such_dir/no_such_mission.yaml";
  expect_user_error(run_icosa({"run", file}), {file});
}

TEST(CliContainerFileErrors, EmptyFileIsNamed) {
  TemporaryDirectory dir;
  const std::string file = (dir.path() / "empty.yaml").string();
  std::ofstream(file) << "# nothing but a comment\n";
  expect_user_error(run_icosa({"run", file}), {file, "components"});
}

// --- domain ids ---------------------------------------------------------------

// Every subcommand that joins a DDS domain, with the arguments it needs.
struct DomainCommand {
  std::string label;
  std::vector<std::string> args;
};

std::vector<DomainCommand> domain_commands() {
  return {{"run", {"run", fixture("small_demo.yaml")}},
          {"topic_list", {"topic", "list"}},
          {"topic_echo", {"topic", "echo", "ground_truth", "--timeout", "5"}},
          {"topic_hz", {"topic", "hz", "ground_truth", "--duration", "5"}},
          {"node_list", {"node", "list"}}};
}

class CliDomainErrors : public ::testing::TestWithParam<DomainCommand> {};

TEST_P(CliDomainErrors, FlagOutOfRange) {
  std::vector<std::string> args = GetParam().args;
  args.insert(args.end(), {"--domain", "300"});
  expect_user_error(run_icosa(args), {"300", "--domain", "0-232"});
}

TEST_P(CliDomainErrors, EnvironmentOutOfRange) {
  expect_user_error(run_icosa(GetParam().args, {"ICOSA_DOMAIN_ID=300"}),
                    {"300", "ICOSA_DOMAIN_ID", "0-232"});
}

TEST_P(CliDomainErrors, EnvironmentNotANumber) {
  expect_user_error(run_icosa(GetParam().args, {"ICOSA_DOMAIN_ID=seven"}),
                    {"seven", "ICOSA_DOMAIN_ID", "0-232"});
}

INSTANTIATE_TEST_SUITE_P(AllDdsCommands, CliDomainErrors, ::testing::ValuesIn(domain_commands()),
                         [](const auto& info) { return info.param.label; });

TEST(CliDomainErrors, NegativeFlag) {
  expect_user_error(run_icosa({"run", fixture("small_demo.yaml"), "--domain", "-1"}),
                    {"-1", "0-232"});
}

// --- topics -------------------------------------------------------------------

TEST(CliTopicErrors, EchoUnknownTopicListsKnownTopics) {
  expect_user_error(run_icosa({"topic", "echo", "robot_sate", "--timeout", "5"}),
                    {"robot_sate", "ground_truth", "muscle_state", "clock"});
}

TEST(CliTopicErrors, HzUnknownTopicListsKnownTopics) {
  expect_user_error(run_icosa({"topic", "hz", "robot_sate", "--duration", "5"}),
                    {"robot_sate", "ground_truth", "muscle_state", "clock"});
}

TEST(CliTopicErrors, EchoRobotOnTopicWithoutRobotId) {
  expect_user_error(run_icosa({"topic", "echo", "clock", "--robot", "1", "--timeout", "5"}),
                    {"clock", "--robot"});
}

TEST(CliTopicErrors, HzRobotOnTopicWithoutRobotId) {
  expect_user_error(run_icosa({"topic", "hz", "clock", "--robot", "1", "--duration", "5"}),
                    {"clock", "--robot"});
}

// --- command-line syntax ------------------------------------------------------

// Errors CLI11 finds while parsing: exit 2 like every other user error, and
// the first line names the culprit (CLI11 may add a "Run with --help" hint).
void expect_flag_error(const CommandResult& result, const std::string& culprit) {
  SCOPED_TRACE(describe(result));
  ASSERT_NE(result.exit_code, -1) << "icosa hung (killed after the timeout)";
  EXPECT_LT(result.exit_code, 128) << "icosa crashed";
  EXPECT_EQ(result.exit_code, kExitUsageError);
  const auto lines = lines_of(result.err);
  ASSERT_FALSE(lines.empty());
  EXPECT_LE(lines.size(), 2u);
  EXPECT_TRUE(contains(lines.front(), culprit)) << "stderr does not mention '" << culprit << "'";
}

TEST(CliSyntaxErrors, UnknownSubcommand) {
  expect_flag_error(run_icosa({"frobnicate"}), "frobnicate");
}

TEST(CliSyntaxErrors, RunWithoutFile) { expect_flag_error(run_icosa({"run"}), "file"); }

TEST(CliSyntaxErrors, NonNumericDomainFlag) {
  expect_flag_error(run_icosa({"topic", "list", "--domain", "seven"}), "seven");
}

TEST(CliSyntaxErrors, NegativeDuration) {
  expect_flag_error(run_icosa({"run", fixture("small_demo.yaml"), "--duration", "-3"}),
                    "--duration");
}

// --- help and listings --------------------------------------------------------

struct HelpCase {
  std::string label;
  std::vector<std::string> args;
  std::string mentions;  // an option or name this command's help must show
};

class CliHelp : public ::testing::TestWithParam<HelpCase> {};

TEST_P(CliHelp, PrintsUsageAndExitsZero) {
  std::vector<std::string> args = GetParam().args;
  args.push_back("--help");
  const CommandResult result = run_icosa(args);
  SCOPED_TRACE(describe(result));
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_TRUE(contains(result.out, "Usage")) << "no usage line on stdout";
  EXPECT_TRUE(contains(result.out, GetParam().mentions));
}

INSTANTIATE_TEST_SUITE_P(EverySubcommand, CliHelp,
                         ::testing::Values(HelpCase{"icosa", {}, "run"},
                                           HelpCase{"run", {"run"}, "--duration"},
                                           HelpCase{"components", {"components"}, "components"},
                                           HelpCase{"topic", {"topic"}, "echo"},
                                           HelpCase{"topic_list", {"topic", "list"}, "--wait"},
                                           HelpCase{"topic_echo", {"topic", "echo"}, "--robot"},
                                           HelpCase{"topic_hz", {"topic", "hz"}, "--duration"},
                                           HelpCase{"node", {"node"}, "list"},
                                           HelpCase{"node_list", {"node", "list"}, "--json"}),
                         [](const auto& info) { return info.param.label; });

TEST(CliComponents, ListsTheBuiltinTypes) {
  const CommandResult result = run_icosa({"components"});
  SCOPED_TRACE(describe(result));
  EXPECT_EQ(result.exit_code, 0);
  for (const char* type : {"clock_source", "demo_robot", "demo_commander", "flow_monitor"}) {
    EXPECT_TRUE(contains(result.out, type)) << type;
  }
}

// icosa components --params: what each built-in type reads, as docs/runtime.md names it.
struct ParamsCase {
  const char* type;
  std::vector<const char*> keys;
};

class CliComponentParams : public ::testing::TestWithParam<ParamsCase> {};

TEST_P(CliComponentParams, ListsTheDocumentedParameters) {
  const CommandResult result = run_icosa({"components", "--params", GetParam().type});
  SCOPED_TRACE(describe(result));
  ASSERT_EQ(result.exit_code, 0);
  for (const char* key : GetParam().keys) {
    EXPECT_TRUE(contains(result.out, std::string(key) + " ")) << key;
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryBuiltinType, CliComponentParams,
    ::testing::Values(
        ParamsCase{"clock_source", {"rate_hz", "real_time_factor"}},
        ParamsCase{"demo_robot", {"robot_ids", "rate_hz", "circle_radius_m", "stiffness_n_m"}},
        ParamsCase{"demo_commander", {"robot_ids", "rate_hz", "period_s", "min_rest_length_m"}},
        ParamsCase{"flow_monitor", {"report_period_s", "summary_file"}},
        ParamsCase{"world",
                   {"world_file", "simulate", "robot_ids", "state_rate_hz", "real_time_factor",
                    "duration_s", "lockstep_robot_ids", "external_robot_ids", "follow_clock"}},
        ParamsCase{"openloop_locomotion", {"policy_file", "robot_id", "summary_file"}},
        ParamsCase{"flop_roll_locomotion",
                   {"policy_file", "robot_id", "tolerance_m", "follow", "goal_m"}},
        ParamsCase{"abstract_world",
                   {"width_m", "height_m", "speed_m_s", "robot_count", "placement", "idle"}},
        ParamsCase{"poi_source", {"layout", "count", "observation_radius_m"}},
        ParamsCase{"helm_coordinator",
                   {"policy_file", "decision_period_s", "goal_tolerance_m", "heading_from"}},
        ParamsCase{"router", {"bounds_m", "world_file", "planner", "time_budget_s", "seed"}},
        ParamsCase{"mission_scorer", {"score_period_s", "summary_file", "world_file", "bounds_m"}}),
    [](const auto& info) { return std::string(info.param.type); });

TEST(CliComponentParams, TextNamesTypeDefaultAndRange) {
  const CommandResult result = run_icosa({"components", "--params", "clock_source"});
  SCOPED_TRACE(describe(result));
  EXPECT_TRUE(contains(result.out, "rate_hz           a number  default 100  range [0.1, 10000]"));
  const CommandResult router = run_icosa({"components", "--params", "router"});
  EXPECT_TRUE(contains(router.out, "required")) << router.out;
}

TEST(CliComponentParams, JsonIsOneArrayOfParameters) {
  const CommandResult result = run_icosa({"components", "--params", "demo_commander", "--json"});
  SCOPED_TRACE(describe(result));
  ASSERT_EQ(result.exit_code, 0);
  const auto listing = nlohmann::json::parse(result.out);
  ASSERT_TRUE(listing.is_array());
  bool found = false;
  for (const auto& entry : listing) {
    if (entry.at("key") != "period_s") continue;
    found = true;
    EXPECT_EQ(entry.at("type"), "a number");
    EXPECT_EQ(entry.at("default"), "8");
    EXPECT_EQ(entry.at("range"), "[0.01, 1e+06]");
    EXPECT_EQ(entry.at("required"), false);
  }
  EXPECT_TRUE(found);
}

TEST(CliComponentParams, UnknownTypeIsOneLineListingTheKnownOnes) {
  const CommandResult result = run_icosa({"components", "--params", "wrld"});
  SCOPED_TRACE(describe(result));
  EXPECT_NE(result.exit_code, 0);
  EXPECT_TRUE(contains(result.err, "unknown component type 'wrld'"));
  EXPECT_TRUE(contains(result.err, "clock_source"));
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
}

}  // namespace
}  // namespace icosa::cli_testing
