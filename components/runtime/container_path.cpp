#include "components/runtime/container_path.hpp"

#include <string>

#include "sim/config/config_directory.hpp"

namespace icosa::components::runtime {

std::filesystem::path resolve_container_path(const sim::config::YamlField& field) {
  const auto written = field.as<std::string>();
  if (written.empty()) field.fail("empty path");
  const std::string substitution = kConfigSubstitution;
  if (written.rfind(substitution, 0) == 0) {
    const std::string rest = written.substr(substitution.size());
    if (!rest.empty() && rest.front() != '/') {
      field.fail("'" + written + "': write " + substitution + "/<path under config/>");
    }
    return sim::config::config_directory() / std::filesystem::path(rest).relative_path();
  }
  if (written.rfind("$(", 0) == 0) {
    field.fail("unknown substitution in '" + written + "' (the only one is " + substitution +
               "/, the shipped config)");
  }
  const std::filesystem::path path = written;
  if (path.is_absolute()) return path;
  // Not normalised: `..` after a symlinked folder must go where the file system says.
  return std::filesystem::path(field.file()).parent_path() / path;
}

}  // namespace icosa::components::runtime
