#include "bench/bench_report.hpp"

#include <unistd.h>

#include <fmt/core.h>

#include <ctime>
#include <thread>

#include "sim/config/atomic_file.hpp"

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

void write_report(const std::string& path, const std::string& benchmark, nlohmann::json config,
                  const nlohmann::json& fields) {
  nlohmann::json json = {{"benchmark", benchmark},
                         {"date", utc_now()},
                         {"host", host_name()},
                         {"hardware_threads", std::thread::hardware_concurrency()},
                         {"config", std::move(config)}};
  json.update(fields);
  config::write_file_atomically(path, json.dump(2) + "\n");
  fmt::print(stderr, "[bench] wrote {}\n", path);
}

}  // namespace icosa::bench
