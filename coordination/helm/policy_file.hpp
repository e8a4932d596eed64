#pragma once

// The file format both rolling-domain policies (HELM and flat) share:
//   {"kind": "<kind>", "version": 1, "state": {...}, "coder": {...}, "learners": [...]}
// one LinearSarsa per agent on the policy's tile coder.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "coordination/learners/sarsa.hpp"
#include "coordination/learners/tile_coder.hpp"

namespace icosa::coordination::helm {

nlohmann::json policy_to_json(const std::string& kind, nlohmann::json state,
                              const learners::TileCoder& coder,
                              const std::vector<learners::LinearSarsa>& learners);

// The learners of a policy document of `kind`, each checked against `coder` (the coder the
// stored state gives) and the rolling domain's actions; std::invalid_argument naming
// `label` ("HELM policy") when anything does not fit. Check kind and version first with
// check_policy_header().
void check_policy_header(const nlohmann::json& json, const std::string& kind,
                         const std::string& label);
std::vector<learners::LinearSarsa> policy_learners(const nlohmann::json& json,
                                                   const learners::TileCoder& coder,
                                                   const std::string& label);

void save_policy_file(const std::filesystem::path& file, const nlohmann::json& json);
// Reads and parses a policy file and hands the JSON to `parse`; an unreadable file, bad JSON
// or a std::invalid_argument from `parse` is a sim::config::ConfigError naming the file.
template <class Policy>
Policy load_policy_file(const std::filesystem::path& file, const std::string& label,
                        const std::function<Policy(const nlohmann::json&)>& parse);

// Implementation detail of load_policy_file: the file's JSON, ConfigError when unreadable.
nlohmann::json read_policy_json(const std::filesystem::path& file, const std::string& label);
[[noreturn]] void fail_policy_file(const std::filesystem::path& file, const std::string& why);

template <class Policy>
Policy load_policy_file(const std::filesystem::path& file, const std::string& label,
                        const std::function<Policy(const nlohmann::json&)>& parse) {
  const nlohmann::json json = read_policy_json(file, label);
  try {
    return parse(json);
  } catch (const std::invalid_argument& e) {
    fail_policy_file(file, e.what());
  }
}

}  // namespace icosa::coordination::helm
