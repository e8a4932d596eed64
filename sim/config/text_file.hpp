#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace icosa::sim::config {

// The most any user file (YAML, JSON policy, experiment, CSV) may hold: far above what icosa
// writes (the largest shipped file is 0.6 MB), far below what would exhaust memory.
inline constexpr std::size_t kMaxInputFileBytes = 32u << 20;

// The whole text of a user's file. A missing file, a folder, a device that never ends
// (/dev/zero) or a file over `max_bytes` is a one-line ConfigError naming the file; `what`
// says what the file is for ("policy file").
std::string read_text_file(const std::filesystem::path& file, const std::string& what = "file",
                           std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace icosa::sim::config
