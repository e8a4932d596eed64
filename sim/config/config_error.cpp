#include "sim/config/config_error.hpp"

namespace icosa::sim::config {
namespace {

std::string format_message(const ConfigLocation& where, const std::string& problem) {
  std::string text;
  if (!where.file.empty()) {
    text += where.file;
    if (where.line > 0) {
      text += ":" + std::to_string(where.line);
      if (where.column > 0) text += ":" + std::to_string(where.column);
    }
    text += ": ";
  }
  if (!where.field.empty()) text += "field '" + where.field + "': ";
  return text + problem;
}

}  // namespace

ConfigError::ConfigError(ConfigLocation location, const std::string& problem)
    : UserError(format_message(location, problem)), location_(std::move(location)) {}

ConfigError::ConfigError(const std::string& problem) : UserError(problem) {}

}  // namespace icosa::sim::config
