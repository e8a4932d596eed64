#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace icosa::bench {

// What every benchmark's JSON report records about when and where it ran.
std::string utc_now();  // "2026-12-13T21:20:00Z"
std::string host_name();

// Writes a benchmark's report to `path` (atomically) and says so on stderr:
//   {"benchmark", "date", "host", "hardware_threads", "config": config, ...fields}
// `fields` is an object of the benchmark's own entries (results, measure_s, ...).
void write_report(const std::string& path, const std::string& benchmark, nlohmann::json config,
                  const nlohmann::json& fields);

}  // namespace icosa::bench
