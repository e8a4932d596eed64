#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

// Forward declared: most tests never touch DDS, and the participant's header brings Fast DDS's
// into every file (a few seconds of compile each). Include components/runtime/participant.hpp
// where test_participant() is used.
namespace icosa::components::runtime {
class Participant;
}  // namespace icosa::components::runtime

namespace icosa::testing {

// The test process's participant, on the domain CTest gave this binary.
std::shared_ptr<components::runtime::Participant> test_participant();

// Polls `condition` until true or `timeout`; returns its last value.
bool wait_until(const std::function<bool()>& condition,
                std::chrono::milliseconds timeout = std::chrono::seconds(10));

// A child process started with fork/exec; killed (SIGKILL) if still running
// when destroyed. Its stdout and stderr go to files read by output().
class ChildProcess {
 public:
  explicit ChildProcess(std::vector<std::string> argv);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  int pid() const { return pid_; }
  void send_signal(int signal) const;
  // Waits for exit; returns the exit code, 128+signal when killed, or -1 on
  // timeout (the child is then killed).
  int wait(std::chrono::milliseconds timeout = std::chrono::seconds(20));
  std::string stdout_text() const;
  std::string stderr_text() const;

 private:
  int pid_ = -1;
  bool exited_ = false;
  std::string stdout_path_;
  std::string stderr_path_;
};

// A whole file as text ("" when it cannot be read).
std::string read_text(const std::filesystem::path& file);

// Runs a command to completion with a timeout; returns its exit code and output.
struct CommandResult {
  int exit_code;
  std::string out;
  std::string err;
};
CommandResult run_command(std::vector<std::string> argv,
                          std::chrono::milliseconds timeout = std::chrono::seconds(30));

}  // namespace icosa::testing
