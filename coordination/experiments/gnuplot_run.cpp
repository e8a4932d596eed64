#include "coordination/experiments/gnuplot_run.hpp"

#include <fcntl.h>
#include <fmt/core.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "sim/config/atomic_file.hpp"
#include "sim/config/text_file.hpp"

namespace icosa::coordination::experiments {
std::optional<std::filesystem::path> find_gnuplot() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::istringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(dir) / "gnuplot";
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

std::string run_gnuplot(const std::filesystem::path& gnuplot, const PlotFiles& files) {
  const std::filesystem::path dir = files.script.parent_path();
  const std::filesystem::path log = files.script.string() + ".log";
  const std::string dir_text = dir.empty() ? "." : dir.string();
  const std::string script_name = files.script.filename().string();
  const std::string program = gnuplot.string();
  const int log_fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) return "cannot write " + log.string();
  const pid_t pid = fork();
  if (pid < 0) {
    close(log_fd);
    return "cannot start gnuplot (fork failed)";
  }
  if (pid == 0) {
    // Only async-signal-safe calls here (the parent has threads).
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);  // the CLI blocks SIGINT; gnuplot may take it
    dup2(log_fd, STDOUT_FILENO);
    dup2(log_fd, STDERR_FILENO);
    const int null_fd = open("/dev/null", O_RDONLY);
    if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
    if (chdir(dir_text.c_str()) != 0) _exit(126);
    const char* argv[] = {"gnuplot", script_name.c_str(), nullptr};
    execv(program.c_str(), const_cast<char* const*>(argv));
    _exit(127);
  }
  close(log_fd);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return "lost the gnuplot process";
  }
  const std::string output = sim::config::read_text_file(log, "gnuplot log");
  std::error_code ignored;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && std::filesystem::exists(files.png)) {
    std::filesystem::remove(log, ignored);
    return {};
  }
  std::string first_error;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (line.find_first_not_of(" \t^") == std::string::npos) continue;
    first_error = line;
    if (line.find("rror") != std::string::npos || line.find("line ") != std::string::npos) break;
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return "cannot run " + program;
  return fmt::format("gnuplot failed on {} ({}; see {})", files.script.string(),
                     first_error.empty() ? "no output" : first_error, log.string());
}

std::optional<std::string> draw_plot(const PlotFiles& files, const std::string& script) {
  sim::config::write_file_atomically(files.script, script);
  const auto gnuplot = find_gnuplot();
  if (!gnuplot) return std::nullopt;
  return run_gnuplot(*gnuplot, files);
}

}  // namespace icosa::coordination::experiments
