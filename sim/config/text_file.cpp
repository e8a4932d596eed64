#include "sim/config/text_file.hpp"

#include <fstream>

#include "sim/config/config_error.hpp"

namespace icosa::sim::config {

std::string read_text_file(const std::filesystem::path& file, const std::string& what,
                           std::size_t max_bytes) {
  std::error_code error;
  if (std::filesystem::is_directory(file, error)) {
    throw ConfigError(file.string() + ": is a folder, not a file");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string() + ": cannot open file (does it exist?)");
  // Read in chunks up to the limit instead of asking for the size: a pipe or a device has none.
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      throw ConfigError(file.string() + ": the " + what + " is larger than " +
                        std::to_string(max_bytes >> 20) + " MiB; refusing to read it");
    }
  }
  if (in.bad()) throw ConfigError(file.string() + ": cannot read the " + what);
  return text;
}

}  // namespace icosa::sim::config
