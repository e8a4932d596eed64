#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace icosa::components::security {

// What `icosa security init DIR` creates: an identity CA and a permissions CA, one identity
// per participant, a governance document (authentication required; discovery, liveliness and
// data encrypted; read and write access controlled on every topic) and one permissions
// document per participant, all signed by the permissions CA, valid over [valid_from,
// valid_until]. Permissions carry the rule of mixed missions: only `commanders` may write
// muscle_command or goal in `real_robot_partition`; everyone may do everything else (every
// other topic anywhere, and those two in every other partition).
struct SecurityInitOptions {
  std::filesystem::path dir;
  std::vector<std::string> participants;
  std::vector<std::string> commanders;  // a subset of participants
  std::string real_robot_partition = "real_robots";
  std::chrono::system_clock::time_point valid_from;
  std::chrono::system_clock::time_point valid_until;
  bool overwrite = false;  // replace an existing set in dir
};

// The topics only commanders may write in the real robots' partition.
const std::vector<std::string>& commanded_topics();

// Partition patterns (fnmatch, as DDS Security permissions use) matching every partition
// name but `name`, the empty (default) partition included.
std::vector<std::string> all_partitions_but(const std::string& name);

// Writes the files (see security_files.hpp for the layout) plus security.json, a summary.
// Throws SecurityError for bad names, an existing set without `overwrite`, or I/O problems.
void init_security(const SecurityInitOptions& options);

// The documents themselves (for tests and for reading): governance and one grant.
std::string governance_xml();
std::string permissions_xml(const std::string& participant, bool commander,
                            const std::string& real_robot_partition,
                            std::chrono::system_clock::time_point valid_from,
                            std::chrono::system_clock::time_point valid_until);

}  // namespace icosa::components::security
