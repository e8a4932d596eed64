#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "coordination/experiments/experiment_kind.hpp"

namespace icosa::coordination::experiments {

// One finished run as stored in <out>/runs/<variant>/run_<k>.json: its result and the
// fingerprint of the experiment file it was made from (see ExperimentFile::fingerprint).
struct RunRecord {
  std::string variant;
  int run_index = 0;
  std::uint64_t seed = 0;
  std::string fingerprint;
  double wall_s = 0.0;
  RunResult result;
};

nlohmann::ordered_json to_json(const RunRecord& record);
// Throws std::runtime_error on a malformed record. NaN/inf values round-trip (as null).
RunRecord run_record_from_json(const nlohmann::json& json);

// The folder name of a variant: its name with characters other than letters, digits and
// . _ + = - replaced by '_'.
std::string variant_folder_name(const std::string& variant);
std::filesystem::path run_record_path(const std::filesystem::path& out_dir,
                                      const std::string& variant, int run_index);

// Written atomically: a reader (or a restart) never sees half a record.
void save_run_record(const std::filesystem::path& file, const RunRecord& record);
// nullopt when the file does not exist; throws std::runtime_error when it is unreadable.
std::optional<RunRecord> load_run_record(const std::filesystem::path& file);

}  // namespace icosa::coordination::experiments
