#pragma once

// Helpers for tests that run the real `icosa` binary as a child process.

#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/test_support.hpp"

namespace icosa::cli_testing {

using namespace std::chrono_literals;

inline std::string icosa_path() { return ICOSA_CLI; }

inline std::string fixture(const std::string& name) {
  return std::string(ICOSA_SOURCE_DIR) + "/tests/apps/fixtures/" + name;
}

// Runs `icosa ARGS...` to completion (killed after `timeout`), with extra
// environment entries ("NAME=value") passed through env(1) so the test
// process's own environment stays untouched.
inline icosa::testing::CommandResult run_icosa(std::vector<std::string> args,
                                               std::vector<std::string> env = {},
                                               std::chrono::milliseconds timeout = 30s) {
  std::vector<std::string> argv;
  if (!env.empty()) {
    argv.push_back("/usr/bin/env");
    argv.insert(argv.end(), env.begin(), env.end());
  }
  argv.push_back(icosa_path());
  argv.insert(argv.end(), args.begin(), args.end());
  return icosa::testing::run_command(std::move(argv), timeout);
}

// The non-empty lines of `text`.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

// Everything about a finished command, for failure messages.
inline std::string describe(const icosa::testing::CommandResult& result) {
  return "exit code " + std::to_string(result.exit_code) + "\n--- stdout:\n" + result.out +
         "--- stderr:\n" + result.err;
}

// The exit code of a user error (apps/cli/cli_common.hpp).
inline constexpr int kExitUsageError = 2;

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A user error: exit 2, exactly one line on stderr, and that line names every `part`.
inline void expect_user_error(const icosa::testing::CommandResult& result,
                              const std::vector<std::string>& parts) {
  SCOPED_TRACE(describe(result));
  ASSERT_NE(result.exit_code, -1) << "icosa hung (killed after the timeout)";
  EXPECT_LT(result.exit_code, 128) << "icosa crashed";
  EXPECT_EQ(result.exit_code, kExitUsageError);
  EXPECT_EQ(lines_of(result.err).size(), 1u) << "expected one message on stderr";
  for (const auto& part : parts) {
    EXPECT_TRUE(contains(result.err, part)) << "stderr does not mention '" << part << "'";
  }
}

// Writes `text` to `path`; returns the path.
inline std::string write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    std::string pattern = "/tmp/icosa_cli_test_XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// `icosa run FILE` in the background. The --duration is only a backstop so
// a container orphaned by a crashed test still ends on its own.
class BackgroundContainer {
 public:
  explicit BackgroundContainer(const std::string& file, double backstop_s = 60.0)
      : child_(std::make_unique<icosa::testing::ChildProcess>(std::vector<std::string>{
            icosa_path(), "run", file, "--duration", std::to_string(backstop_s)})) {}
  ~BackgroundContainer() {
    // Stop it politely first: a SIGKILL would leave shared-memory files behind.
    if (!stopped_) stop(SIGINT);
  }
  BackgroundContainer(const BackgroundContainer&) = delete;
  BackgroundContainer& operator=(const BackgroundContainer&) = delete;

  // True once every component is active: run prints "running ... Ctrl-C
  // stops ..." (and flushes) after activate().
  bool wait_until_running(std::chrono::milliseconds timeout = 15s) const {
    return icosa::testing::wait_until(
        [&] { return child_->stdout_text().find("Ctrl-C stop") != std::string::npos; }, timeout);
  }

  // Sends `signal` and waits for the exit: the exit code, or -1 on timeout.
  int stop(int signal, std::chrono::milliseconds timeout = 10s) {
    stopped_ = true;
    child_->send_signal(signal);
    return child_->wait(timeout);
  }

  int pid() const { return child_->pid(); }
  std::string stdout_text() const { return child_->stdout_text(); }
  std::string stderr_text() const { return child_->stderr_text(); }
  std::string describe() const {
    return "--- container stdout:\n" + stdout_text() + "--- container stderr:\n" + stderr_text();
  }

 private:
  std::unique_ptr<icosa::testing::ChildProcess> child_;
  bool stopped_ = false;
};

inline std::string source(const std::string& path) {
  return std::string(ICOSA_SOURCE_DIR) + "/" + path;
}

// A shipped mission file (config/missions/<name>.yaml) with its $(icosa_config)/ paths spelled
// out as the source tree's config/, its runs/<name>/summary.json moved to `summary` (unless
// empty), and each (from, to) of `edits` replaced; written into `dir`.
inline std::string shipped_mission(const std::string& name, const std::filesystem::path& dir,
                                   const std::filesystem::path& summary,
                                   const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string mission = icosa::testing::read_text(source("config/missions/" + name + ".yaml"));
  const auto replace_all = [&](const std::string& from, const std::string& to) {
    for (auto at = mission.find(from); at != std::string::npos;
         at = mission.find(from, at + to.size())) {
      mission.replace(at, from.size(), to);
    }
  };
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = mission.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) mission.replace(at, from.size(), to);
  };
  replace_all("$(icosa_config)/", source("config/"));
  if (!summary.empty()) {
    replace("summary_file: runs/" + name + "/summary.json", "summary_file: " + summary.string());
  }
  for (const auto& [from, to] : edits) replace(from, to);
  return write_file(dir / (std::filesystem::path(name).filename().string() + ".yaml"), mission);
}

}  // namespace icosa::cli_testing
