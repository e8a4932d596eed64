#include "coordination/experiments/gnuplot_plot.hpp"

#include <fcntl.h>
#include <fmt/core.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "sim/config/atomic_file.hpp"

namespace icosa::coordination {
namespace {

constexpr std::size_t kMaxPointsForErrorBars = 40;

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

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

std::string gnuplot_string(const std::string& text) {
  // Single quotes: gnuplot substitutes `command` inside double-quoted strings (a file or title
  // holding backquotes would run a shell command) but takes single-quoted text literally; a
  // quote inside is doubled.
  std::string quoted = "'";
  for (const char c : text) {
    if (c == '\'') quoted += '\'';
    quoted += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return quoted + "'";
}

std::optional<PlotFiles> write_plot_script(const std::filesystem::path& dir, const PlotSpec& spec,
                                           const Aggregate& aggregate) {
  std::vector<const AggregatedCurve*> curves;
  std::size_t most_points = 0;
  for (const auto& variant : aggregate.variants) {
    const AggregatedCurve* curve = aggregate.find_curve(variant, spec.curve);
    if (curve == nullptr) continue;
    const auto valid = std::count_if(curve->points.begin(), curve->points.end(),
                                     [](const CurvePoint& p) { return p.y.n > 0; });
    if (valid == 0) continue;
    curves.push_back(curve);
    most_points = std::max(most_points, curve->points.size());
  }
  if (curves.empty()) return std::nullopt;

  PlotFiles files{dir / (spec.file_stem + ".dat"), dir / (spec.file_stem + ".gp"),
                  dir / (spec.file_stem + ".png")};
  std::string data =
      fmt::format("# curve '{}': one block per variant; columns x mean stderr\n", spec.curve);
  for (std::size_t i = 0; i < curves.size(); ++i) {
    if (i > 0) data += "\n\n";  // gnuplot: two blank lines start the next index
    data += "# " + curves[i]->variant + "\n";
    for (const auto& p : curves[i]->points) {
      if (p.y.n == 0) continue;
      data += fmt::format("{} {} {}\n", p.x, p.y.mean, p.y.standard_error);
    }
  }

  const bool bars = most_points <= kMaxPointsForErrorBars;
  const std::string data_name = gnuplot_string(files.data.filename().string());
  std::string script;
  script += "# Made by `icosa learn coordinate` from curves.csv; restyle and rerun with\n";
  script += fmt::format("#   cd <this folder> && gnuplot {}\n", files.script.filename().string());
  script += fmt::format("# {}: mean over runs of curve '{}', {} the standard error.\n",
                        files.data.filename().string(), spec.curve,
                        bars ? "error bars show" : "the shaded band is");
  script += "set terminal pngcairo noenhanced size 1000,650 font 'Sans,11'\n";
  script += "set output " + gnuplot_string(files.png.filename().string()) + "\n";
  script += "set title " + gnuplot_string(spec.title) + "\n";
  script += "set xlabel " + gnuplot_string(spec.x_label) + "\n";
  script += "set ylabel " + gnuplot_string(spec.y_label) + "\n";
  script += "set grid\nset key outside right top\n";
  // Error bars: a margin so points on the edges (e.g. a one-point variant) stay visible.
  script += bars ? "set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05\n"
                 : "set autoscale xfix\n";
  std::string plot = "plot ";
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const std::string title = gnuplot_string(curves[i]->variant);
    const int colour = static_cast<int>(i) + 1;
    if (i > 0) plot += ", \\\n     ";
    if (bars) {
      plot += fmt::format("{} index {} using 1:2:3 with yerrorlines lc {} lw 2 pt 7 ps 1 title {}",
                          data_name, i, colour, title);
    } else {
      plot += fmt::format(
          "{} index {} using 1:($2-$3):($2+$3) with filledcurves lc {} fs transparent solid 0.2 "
          "noborder notitle, \\\n     {} index {} using 1:2 with lines lc {} lw 2 title {}",
          data_name, i, colour, data_name, i, colour, title);
    }
  }
  script += plot + "\n";
  config::write_file_atomically(files.data, data);
  config::write_file_atomically(files.script, script);
  return files;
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
  const std::string output = read_text(log);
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

}  // namespace icosa::coordination
