#include "bench/bench_support.hpp"

#include <fmt/core.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "sim/config/atomic_file.hpp"
#include "sim/config/config_error.hpp"

extern char** environ;

namespace icosa::bench {

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0) return "unknown";
  return name;
}

void check_out_folder(const std::string& out) {
  if (out.empty()) return;
  const auto folder = std::filesystem::path(out).parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder)) {
    throw sim::config::ConfigError("--out " + out + ": folder " + folder.string() +
                                   " does not exist");
  }
}

void write_report(const std::string& path, const std::string& benchmark, nlohmann::json config,
                  const nlohmann::json& fields) {
  nlohmann::json json = {{"benchmark", benchmark},
                         {"date", utc_now()},
                         {"host", host_name()},
                         {"hardware_threads", std::thread::hardware_concurrency()},
                         {"config", std::move(config)}};
  json.update(fields);
  sim::config::write_file_atomically(path, json.dump(2) + "\n");
  fmt::print(stderr, "[bench] wrote {}\n", path);
}

int run_guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const sim::config::ConfigError& error) {
    fmt::print(stderr, "error: {}\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    fmt::print(stderr, "error: {}\n", error.what());
    return 1;
  }
}

double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::nan("");
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

double median_of(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

RobustMedian robust_median(const std::vector<double>& values, const std::vector<bool>& clean) {
  std::vector<double> kept;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i < clean.size() && clean[i]) kept.push_back(values[i]);
  }
  if (kept.empty()) return {median_of(values), 0};
  return {median_of(kept), static_cast<int>(kept.size())};
}

nlohmann::json to_json(const RobustMedian& median) {
  return {{"median", median.value}, {"clean_rounds", median.clean}};
}

Summary summarize(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  Summary summary;
  summary.count = values.size();
  if (values.empty()) return summary;
  summary.median = median_of(values);
  summary.p10 = percentile(values, 0.1);
  summary.p90 = percentile(values, 0.9);
  summary.p99 = percentile(values, 0.99);
  double sum = 0;
  for (double value : values) sum += value;
  summary.mean = sum / static_cast<double>(values.size());
  summary.min = values.front();
  summary.max = values.back();
  return summary;
}

nlohmann::json to_json(const Summary& summary, const std::string& unit) {
  return {{"count", summary.count},    {"median" + unit, summary.median},
          {"p10" + unit, summary.p10}, {"p90" + unit, summary.p90},
          {"p99" + unit, summary.p99}, {"mean" + unit, summary.mean},
          {"min" + unit, summary.min}, {"max" + unit, summary.max}};
}

SelfProcess::SelfProcess(const std::vector<std::string>& arguments) {
  std::vector<char*> argv;
  for (const auto& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  if (const int error =
          posix_spawn(&pid_, "/proc/self/exe", nullptr, nullptr, argv.data(), environ);
      error != 0) {
    pid_ = -1;
    throw std::runtime_error(std::string("cannot start ") +
                             (arguments.empty() ? "a child process" : arguments.front()) + ": " +
                             std::strerror(error));
  }
}

SelfProcess::~SelfProcess() { stop(); }

bool SelfProcess::alive() {
  if (pid_ <= 0) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == 0) return true;
  pid_ = -1;
  return false;
}

void SelfProcess::stop(std::chrono::milliseconds grace) {
  if (!alive()) return;
  kill(pid_, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + grace;
  int status = 0;
  while (waitpid(pid_, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &status, 0);
      fmt::print(stderr, "[bench] child process {} did not stop on SIGTERM; killed\n", pid_);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  pid_ = -1;
}

}  // namespace icosa::bench
