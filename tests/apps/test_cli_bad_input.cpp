// Untrusted input against the real `icosa` binary (issue 22): an alias bomb, non-finite
// numbers in every kind of file and on the command line, a failed start next to earlier
// results. Each is a one-line error naming file, line and field, exit 2, in seconds, and
// nothing of an earlier run is lost.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

using namespace std::chrono_literals;
using icosa::testing::CommandResult;

using icosa::testing::read_text;

// Nine levels of ten aliases each: 10^9 strings once expanded, 350 bytes as text.
std::string alias_bomb(const std::string& indent) {
  std::string text = indent + "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level < 9; ++level) {
    const std::string prev = "*a" + std::to_string(level - 1);
    text += indent + "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", " : "") + prev;
    text += "]\n";
  }
  return text;
}

TEST(CliBadInput, AnAliasBombInAnExperimentFileIsRefusedAtOnce) {
  TemporaryDirectory dir;
  const std::string file =
      write_file(dir.path() / "bomb.yaml",
                 "kind: bar_ris\nruns: 1\nparams:\n" + alias_bomb("  ") + "  variants: *a8\n");
  const CommandResult result =
      run_icosa({"learn", "coordinate", file, "--out", (dir.path() / "out").string()}, {}, 20s);
  expect_user_error(result, {file + ":", "expands to more than", "aliases"});
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "experiment.json"));
}

TEST(CliBadInput, AnAliasBombInAContainerFileIsRefusedAtOnce) {
  TemporaryDirectory dir;
  const std::string file =
      write_file(dir.path() / "bomb.yaml", "bombs:\n" + alias_bomb("  ") + "components: []\n");
  expect_user_error(run_icosa({"run", file, "--duration", "1"}, {}, 20s),
                    {file + ":", "expands to more than"});
}

TEST(CliBadInput, NestingDeeperThanTheLimitIsRefused) {
  TemporaryDirectory dir;
  const std::string file =
      write_file(dir.path() / "deep.yaml",
                 "components: " + std::string(100, '[') + std::string(100, ']') + "\n");
  expect_user_error(run_icosa({"run", file}, {}, 20s), {file + ":", "nests deeper"});
}

// A container with one component whose parameter is `value`.
std::string container_with(const std::filesystem::path& dir, const std::string& type,
                           const std::string& params) {
  return write_file(
      dir / (type + ".yaml"),
      "components:\n  - type: " + type + "\n    name: c\n    params:\n      " + params + "\n");
}

TEST(CliBadInput, NonFiniteParametersAreOneLineErrors) {
  TemporaryDirectory dir;
  const std::string policy = std::string(ICOSA_SOURCE_DIR) + "/config/policies/helm_poi_field.json";
  struct Case {
    std::string type, params, field;
  };
  for (const Case& c : std::vector<Case>{
           {"helm_coordinator", "{policy_file: '" + policy + "', decision_period_s: .nan}",
            "components[0].params.decision_period_s"},
           {"clock_source", "{real_time_factor: .nan}", "components[0].params.real_time_factor"},
           {"demo_commander", "{period_s: .inf}", "components[0].params.period_s"},
           {"demo_commander", "{period_s: -.Inf}", "components[0].params.period_s"},
           {"mission_scorer", "{bounds_m: [0, 0, .inf, 30]}", "components[0].params.bounds_m[2]"},
       }) {
    const std::string file = container_with(dir.path(), c.type, c.params);
    expect_user_error(run_icosa({"run", file, "--duration", "5"}),
                      {file + ":5:", c.field, "finite number"});
  }
}

TEST(CliBadInput, NonFiniteNumbersInExperimentPolicyAndWorldFilesAreOneLineErrors) {
  TemporaryDirectory dir;
  // A learning experiment with an infinite episode: refused before anything is learned.
  std::string roll =
      read_text(std::string(ICOSA_SOURCE_DIR) + "/config/experiments/quick/openloop_roll.yaml");
  roll = std::regex_replace(roll, std::regex("episode_s: 5"), "episode_s: .inf");
  const std::string experiment = write_file(dir.path() / "roll.yaml", roll);
  const auto out = dir.path() / "learned";
  expect_user_error(run_icosa({"learn", "roll", experiment, "--out", out.string()}),
                    {experiment + ":", "episode_s", "finite number"});
  EXPECT_FALSE(std::filesystem::exists(out / "best_policy.yaml"));

  // A policy that would never act.
  std::string flop = read_text(std::string(ICOSA_SOURCE_DIR) + "/config/policies/flop_roll.yaml");
  flop =
      std::regex_replace(flop, std::regex("control_period_s: [0-9.]+"), "control_period_s: .inf");
  const std::string policy = write_file(dir.path() / "policy.yaml", flop);
  expect_user_error(run_icosa({"sim", "--policy", policy, "--goal", "10,0", "--time", "1"}),
                    {policy + ":", "control_period_s", "finite number"});

  // A world with a NaN position: named, not "use a smaller step".
  const std::string world =
      write_file(dir.path() / "world.yaml",
                 "robots:\n  - model: superball-openloop\n    position_m: [0.0, .nan, 0.7]\n");
  expect_user_error(run_icosa({"sim", "--world", world, "--time", "1"}),
                    {world + ":3:", "position_m[1]", "finite number"});
}

TEST(CliBadInput, NonFiniteCommandLineNumbersAreUsageErrors) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"sim", "--time", "nan"},
           {"sim", "--time", "inf"},
           {"sim", "--time", "1e999"},
           {"sim", "--height", "nan"},
           {"sim", "--terrain", "incline:nan"},
           {"sim", "--rest-length", "all=nan"},
           {"sim", "--policy", std::string(ICOSA_SOURCE_DIR) + "/config/policies/flop_roll.yaml",
            "--goal", "nan,0"},
           {"run", "x.yaml", "--duration", "-inf"},
           {"node", "list", "--wait", "nan"},
       }) {
    const CommandResult result = run_icosa(args, {}, 20s);
    SCOPED_TRACE(args[1] + " " + args.back());
    expect_user_error(result, {});
    EXPECT_TRUE(contains(result.err, "finite") || contains(result.err, "positive") ||
                contains(result.err, "use "))
        << result.err;
  }
}

// A typo in a component after the router and the scorer: the start fails as a whole, and the
// last run's summaries stay as they were (nothing is written by components that never ran).
TEST(CliBadInput, AFailedStartKeepsTheLastRunsResults) {
  TemporaryDirectory dir;
  const auto summary = dir.path() / "summary.json";
  const auto router = dir.path() / "router.json";
  write_file(summary, "{\"pois_total\": 8}\n");
  write_file(router, "{\"planner\": \"rrt_connect\"}\n");
  const std::string world = std::string(ICOSA_SOURCE_DIR) + "/config/worlds/poi_field.yaml";
  const std::string file =
      write_file(dir.path() / "mission.yaml",
                 "components:\n"
                 "  - type: router\n    name: router\n    params: {world_file: '" +
                     world + "', bounds_m: [0, 0, 30, 30], summary_file: '" + router.string() +
                     "'}\n"
                     "  - type: mission_scorer\n    name: scorer\n    params: {summary_file: '" +
                     summary.string() +
                     "'}\n"
                     "  - type: clock_source\n    name: clock\n    params: {rate_hzz: 10}\n");
  expect_user_error(run_icosa({"run", file, "--duration", "5"}), {file + ":", "rate_hzz"});
  EXPECT_EQ(read_text(summary), "{\"pois_total\": 8}\n");
  EXPECT_EQ(read_text(router), "{\"planner\": \"rrt_connect\"}\n");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "summary_timeline.csv"));
}

// A container of `robots` demo robots, one component each.
std::string many_robots(const std::filesystem::path& dir, int robots) {
  std::string text = "components:\n";
  for (int i = 0; i < robots; ++i) {
    text += "  - {type: demo_robot, name: r" + std::to_string(i) + ", params: {robot_ids: [" +
            std::to_string(i) + "]}}\n";
  }
  return write_file(dir / "many.yaml", text);
}

// Thousands of components: they all stop publishing before any releases its entities, so the
// container ends soon after its duration (3,000 demo robots took minutes, ignoring SIGTERM).
TEST(CliBadInput, AThousandComponentsStopAfterTheirDuration) {
  TemporaryDirectory dir;
  const CommandResult result =
      run_icosa({"run", many_robots(dir.path(), 1000), "--duration", "1"}, {}, 120s);
  EXPECT_EQ(result.exit_code, 0) << describe(result);
  EXPECT_TRUE(contains(result.out, "stopped cleanly")) << describe(result);
}

bool termination_signals_blocked(int pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("SigBlk:", 0) == 0) {
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      return (mask & (1ull << (SIGTERM - 1))) != 0;
    }
  }
  return false;
}

TEST(CliBadInput, SigtermWhileAThousandComponentsStartStopsThem) {
  TemporaryDirectory dir;
  icosa::testing::ChildProcess child({icosa_path(), "run", many_robots(dir.path(), 1000)});
  // Once main() has blocked the signal it is ours to honour (before, it would just kill).
  ASSERT_TRUE(
      icosa::testing::wait_until([&] { return termination_signals_blocked(child.pid()); }, 10s));
  child.send_signal(SIGTERM);
  EXPECT_EQ(child.wait(60s), 0) << child.stdout_text() << child.stderr_text();
  EXPECT_TRUE(contains(child.stdout_text(), "stopped cleanly")) << child.stdout_text();
}

}  // namespace
}  // namespace icosa::cli_testing
