#include "components/runtime/parameters.hpp"

#include <fstream>

#include "components/runtime/container_path.hpp"
#include "sim/config/config_directory.hpp"

namespace icosa::components::runtime {
namespace {

sim::config::ParameterInfo input_file_info(const std::string& key, const std::string& hint,
                                           bool required) {
  return sim::config::ParameterInfo{key, "a file path", "", "", required, hint};
}

}  // namespace

std::filesystem::path Parameters::get_input_file(const std::string& key, const std::string& hint) {
  const sim::config::YamlField field = record(input_file_info(key, hint, false));
  if (!field.defined()) return {};
  const std::filesystem::path path = resolve_container_path(field);
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error) || !std::ifstream(path).good()) {
    field.fail(component_prefix() + "cannot open " + key + " '" + path.string() +
               "' (a relative path is relative to the file naming it; " + kConfigSubstitution +
               "/ is " + sim::config::config_directory().string() + ")" +
               (hint.empty() ? "" : "; " + hint));
  }
  return path;
}

std::filesystem::path Parameters::require_input_file(const std::string& key,
                                                     const std::string& hint) {
  record(input_file_info(key, hint, true));  // before get_input_file() records it as optional
  if (!has(key)) {
    end_declarations();
    fail_missing(key, component_prefix(), hint.empty() ? "" : "; " + hint);
  }
  return get_input_file(key, hint);
}

std::string Parameters::component_prefix() const {
  return component_.empty() ? "" : "component '" + component_ + "': ";
}

}  // namespace icosa::components::runtime
