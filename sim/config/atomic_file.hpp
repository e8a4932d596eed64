#pragma once

#include <filesystem>
#include <string>

namespace icosa::sim::config {

// Writes `content` to a temporary file beside `path` and renames it over
// `path`, creating parent folders: a reader never sees half a file and a
// crash never destroys an earlier result. The new file has permissions `mode` (before the
// umask) from its creation on: a private key (0600) is never readable by others, not even
// while it is written. Throws std::runtime_error.
void write_file_atomically(const std::filesystem::path& path, const std::string& content,
                           unsigned mode = 0644);

}  // namespace icosa::sim::config
