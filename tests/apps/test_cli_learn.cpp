// `icosa learn coordinate`: help, user errors (one line, exit 2), and — when an experiment
// kind is built in — a quick real run, its resume, and Ctrl-C stopping after the runs in
// progress.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

using icosa::testing::CommandResult;

constexpr int kExitInterrupted = 130;

using icosa::testing::read_text;

// The kinds the binary has, from the footer of `icosa learn coordinate --help`.
std::vector<std::string> registered_kinds() {
  const CommandResult help = run_icosa({"learn", "coordinate", "--help"});
  std::smatch match;
  std::vector<std::string> kinds;
  if (!std::regex_search(help.out, match, std::regex("Experiment kinds: ([^\\n]*)"))) return kinds;
  std::istringstream list(match[1].str());
  for (std::string name; std::getline(list, name, ',');) {
    name.erase(0, name.find_first_not_of(' '));
    if (!name.empty() && name[0] != '(') kinds.push_back(name);
  }
  return kinds;
}

// The first config/experiments/quick/*.yaml whose kind is built in ("" when none).
std::string quick_experiment() {
  const std::filesystem::path dir = std::string(ICOSA_SOURCE_DIR) + "/config/experiments/quick";
  const auto kinds = registered_kinds();
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) return "";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    std::smatch match;
    const std::string text = read_text(file);
    if (std::regex_search(text, match, std::regex("(^|\\n)kind:\\s*([A-Za-z0-9_]+)")) &&
        std::find(kinds.begin(), kinds.end(), match[2].str()) != kinds.end()) {
      return file.string();
    }
  }
  return "";
}

TEST(CliLearn, HelpOnEveryLevel) {
  const CommandResult learn = run_icosa({"learn", "--help"});
  EXPECT_EQ(learn.exit_code, 0) << describe(learn);
  EXPECT_TRUE(contains(learn.out, "coordinate"));
  const CommandResult coordinate = run_icosa({"learn", "coordinate", "--help"});
  EXPECT_EQ(coordinate.exit_code, 0) << describe(coordinate);
  for (const char* part : {"--out", "--runs", "--threads", "--fresh", "Experiment kinds:"}) {
    EXPECT_TRUE(contains(coordinate.out, part)) << part << "\n" << coordinate.out;
  }
  const CommandResult top = run_icosa({"--help"});
  EXPECT_TRUE(contains(top.out, "learn")) << top.out;
}

TEST(CliLearn, LearnAloneListsItsCommands) {
  expect_user_error(run_icosa({"learn"}), {"coordinate"});
}

TEST(CliLearn, MissingFile) {
  expect_user_error(run_icosa({"learn", "coordinate", "/nonexistent/exp.yaml"}),
                    {"/nonexistent/exp.yaml", "cannot open"});
}

TEST(CliLearn, UnknownKindNamesFileLineAndKnownKinds) {
  TemporaryDirectory dir;
  const std::string file = write_file(dir.path() / "exp.yaml", "runs: 2\nkind: no_such_kind\n");
  const CommandResult result =
      run_icosa({"learn", "coordinate", file, "--out", (dir.path() / "out").string()});
  expect_user_error(result, {file + ":2:", "no_such_kind", "known kinds"});
  for (const auto& kind : registered_kinds()) EXPECT_TRUE(contains(result.err, kind)) << kind;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out")) << "nothing may be written";
}

TEST(CliLearn, BadFieldNamesFileLineAndField) {
  TemporaryDirectory dir;
  const std::string typo = write_file(dir.path() / "typo.yaml", "rnus: 3\n");
  expect_user_error(run_icosa({"learn", "coordinate", typo}), {typo + ":1:", "'rnus'", "runs"});
  const std::string malformed = write_file(dir.path() / "bad.yaml", "kind: [unclosed\n");
  expect_user_error(run_icosa({"learn", "coordinate", malformed}), {malformed, "malformed YAML"});
}

TEST(CliLearn, BadFlagValues) {
  TemporaryDirectory dir;
  const std::string file = write_file(dir.path() / "exp.yaml", "kind: whatever\n");
  expect_user_error(run_icosa({"learn", "coordinate", file, "--runs", "0"}), {"--runs"});
  expect_user_error(run_icosa({"learn", "coordinate", file, "--threads", "-2"}), {"--threads"});
}

TEST(CliLearn, QuickRealRunWritesOutputsAndResumes) {
  const std::string file = quick_experiment();
  if (file.empty()) GTEST_SKIP() << "no built-in kind has a config/experiments/quick/ file";
  TemporaryDirectory dir;
  const std::string out = (dir.path() / "out").string();
  const std::vector<std::string> args{"learn",  "coordinate", file,        "--out", out,
                                      "--runs", "2",          "--threads", "2",     "--no-plots"};
  const CommandResult first = run_icosa(args, {}, std::chrono::seconds(60));
  ASSERT_EQ(first.exit_code, 0) << describe(first);
  for (const char* name : {"curves.csv", "summary.csv", "summary.json", "experiment.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / name)) << name;
  }
  EXPECT_EQ(
      read_text(dir.path() / "out" / "curves.csv").rfind("variant,curve,x,mean,stderr,n\n", 0), 0u);
  EXPECT_TRUE(contains(first.out, "variant")) << first.out;  // the summary table
  const std::string curves = read_text(dir.path() / "out" / "curves.csv");

  const CommandResult again = run_icosa(args, {}, std::chrono::seconds(60));
  ASSERT_EQ(again.exit_code, 0) << describe(again);
  EXPECT_TRUE(contains(again.err, " 0 to run")) << again.err;
  EXPECT_EQ(read_text(dir.path() / "out" / "curves.csv"), curves);
}

TEST(CliLearn, CtrlCStopsAfterTheRunsInProgressAndTheSameCommandResumes) {
  const std::string file = quick_experiment();
  if (file.empty()) GTEST_SKIP() << "no built-in kind has a config/experiments/quick/ file";
  TemporaryDirectory dir;
  const std::string out = (dir.path() / "out").string();
  icosa::testing::ChildProcess child({icosa_path(), "learn", "coordinate", file, "--out", out,
                                      "--runs", "50", "--threads", "1", "--no-plots"});
  // Ctrl-C once a first run is saved (so that some are, whatever the timing).
  ASSERT_TRUE(icosa::testing::wait_until(
      [&] {
        std::error_code error;
        for (auto it =
                 std::filesystem::recursive_directory_iterator(dir.path() / "out" / "runs", error);
             !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
          if (it->path().extension() == ".json") return true;
        }
        return false;
      },
      std::chrono::seconds(30)))
      << child.stderr_text();
  child.send_signal(SIGINT);
  const int code = child.wait(std::chrono::seconds(60));
  EXPECT_EQ(code, kExitInterrupted) << child.stderr_text();
  EXPECT_TRUE(contains(child.stderr_text(), "stopping after the runs in progress"))
      << child.stderr_text();
  EXPECT_TRUE(contains(child.stdout_text(), "interrupted:")) << child.stdout_text();

  // Resume only the first run of each variant: the finished ones are loaded.
  const CommandResult resumed =
      run_icosa({"learn", "coordinate", file, "--out", out, "--runs", "1", "--no-plots"}, {},
                std::chrono::seconds(60));
  ASSERT_EQ(resumed.exit_code, 0) << describe(resumed);
  std::smatch match;
  ASSERT_TRUE(std::regex_search(resumed.err, match, std::regex("(\\d+) finished before")))
      << resumed.err;
  EXPECT_GE(std::stoi(match[1]), 1) << "the run in progress at Ctrl-C must have been saved";
}

}  // namespace
}  // namespace icosa::cli_testing
