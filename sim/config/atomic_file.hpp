#pragma once

#include <filesystem>
#include <string>

namespace icosa::config {

// Writes `content` to a temporary file beside `path` and renames it over
// `path`, creating parent folders: a reader never sees half a file and a
// crash never destroys an earlier result. Throws std::runtime_error.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace icosa::config
