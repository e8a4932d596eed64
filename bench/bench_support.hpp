#pragma once

// What the benchmarks in bench/ share: their JSON report, the check of --out, the statistics
// of measured series, and the child process a benchmark starts for its other side.

#include <sys/types.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace icosa::bench {

// ---- reports ----

// What every benchmark's JSON report records about when and where it ran.
std::string utc_now();  // "2026-12-13T21:20:00Z"
std::string host_name();

// Fails (sim::config::ConfigError naming the flag and the folder) when `out` is not empty and names
// a file in a folder that does not exist: called before measuring, so that results are never
// measured and then lost. An empty `out` (no report asked for) passes.
void check_out_folder(const std::string& out);

// Writes a benchmark's report to `path` (atomically) and says so on stderr:
//   {"benchmark", "date", "host", "hardware_threads", "config": config, ...fields}
// `fields` is an object of the benchmark's own entries (results, measure_s, ...).
void write_report(const std::string& path, const std::string& benchmark, nlohmann::json config,
                  const nlohmann::json& fields);

// Runs a benchmark's body for main(): its exit code, or, when it throws, the error on stderr
// ("error: ...") and exit code 2 for a sim::config::ConfigError (a bad flag, model or path the user
// can fix) or 1 for anything else.
int run_guarded(const std::function<int()>& body);

// ---- statistics ----

// Nearest-rank percentile (q in [0, 1]) of values sorted ascending; NaN when empty.
double percentile(const std::vector<double>& sorted, double q);
// The median (the mean of the two middle values for an even count); NaN when empty.
double median_of(std::vector<double> values);

// A median over the values marked clean, or over all of them when none is.
struct RobustMedian {
  double value = std::nan("");
  int clean = 0;  // how many values it is the median of; 0: of all, none was clean
};
RobustMedian robust_median(const std::vector<double>& values, const std::vector<bool>& clean);
nlohmann::json to_json(const RobustMedian& median);  // {"median", "clean_rounds"}

// Order statistics of a series of measurements (all NaN but count when it is empty).
struct Summary {
  std::size_t count = 0;
  double median = std::nan(""), p10 = std::nan(""), p90 = std::nan(""), p99 = std::nan("");
  double mean = std::nan(""), min = std::nan(""), max = std::nan("");
};
Summary summarize(std::vector<double> values);
// {"count", "median", "p10", "p90", "p99", "mean", "min", "max"}, each key but count suffixed
// with `unit` ("_us": "median_us", ...).
nlohmann::json to_json(const Summary& summary, const std::string& unit = "");

// ---- child processes ----

// This benchmark's own binary (/proc/self/exe) started again with `arguments` (argv[0]
// first), sharing our stdout and stderr. Destroying it stops it.
class SelfProcess {
 public:
  explicit SelfProcess(const std::vector<std::string>& arguments);
  ~SelfProcess();
  SelfProcess(const SelfProcess&) = delete;
  SelfProcess& operator=(const SelfProcess&) = delete;

  pid_t pid() const { return pid_; }
  // Still running (reaps it when it has exited).
  bool alive();
  // SIGTERM, so that the child can clean up (a DDS participant leaves /dev/shm files when
  // killed), then SIGKILL if it has not exited within `grace`. Says so on stderr when it had
  // to kill. Nothing when it has already exited.
  void stop(std::chrono::milliseconds grace = std::chrono::seconds(5));

 private:
  pid_t pid_ = -1;
};

}  // namespace icosa::bench
