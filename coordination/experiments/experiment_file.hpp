#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "sim/config/yaml_field.hpp"

namespace icosa::coordination::experiments {

// An experiment file (config/experiments/<name>.yaml):
//   kind: abstract_poi     # a registered experiment kind (required)
//   description: ...      # optional, free text
//   runs: 20              # statistical runs per variant (default 20)
//   seed: 1               # run seeds derive from (seed, variant, run index) (default 1)
//   threads: 0            # worker threads, 0 = all cores (default 0)
//   params: {...}         # handed to the kind's factory (default: an empty map)
struct ExperimentFile {
  std::filesystem::path path;
  std::string text;  // the file as read, copied into the output folder
  std::string kind;
  std::string description;
  int runs = 20;
  std::uint64_t seed = 1;
  int threads = 0;
  sim::config::YamlField params{YAML::Node(YAML::NodeType::Map), "", "params"};
  // 16 hex digits over what decides the runs' results: kind, seed and params (not runs,
  // threads, description, comments or layout), so raising `runs` keeps finished runs.
  std::string fingerprint;
};

// Reads and checks a file; every problem is a sim::config::ConfigError naming file:line and
// field. The kind is checked against the registered ones (listing them when unknown).
ExperimentFile load_experiment_file(const std::filesystem::path& file);
ExperimentFile parse_experiment_file(const std::string& text, const std::string& file_label);

}  // namespace icosa::coordination::experiments
