#include "components/runtime/parameters.hpp"

#include <fstream>
#include <sstream>

#include "components/runtime/container_path.hpp"
#include "sim/config/config_directory.hpp"

namespace icosa::runtime {

Parameters::Parameters() : fields_(YAML::Node(YAML::NodeType::Map), "", "params") {}

Parameters::Parameters(config::YamlField params) : fields_(std::move(params)) {
  if (fields_.defined()) fields_.expect_map();
}

config::YamlField Parameters::lookup(const std::string& key) {
  read_.insert(key);
  return fields_.child(key);
}

double Parameters::get_in_range(const std::string& key, double default_value, double min,
                                double max) {
  const config::YamlField field = lookup(key);
  if (!field.defined()) return default_value;
  const auto value = field.as<double>();
  if (value < min || value > max) {
    std::ostringstream problem;
    problem << "value " << value << " is out of range [" << min << ", " << max << "]";
    field.fail(problem.str());
  }
  return value;
}

std::filesystem::path Parameters::get_input_file(const std::string& key, const std::string& hint) {
  const config::YamlField field = lookup(key);
  if (!field.defined()) return {};
  const std::filesystem::path path = resolve_container_path(field);
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error) || !std::ifstream(path).good()) {
    field.fail(component_prefix() + "cannot open " + key + " '" + path.string() +
               "' (a relative path is relative to the file naming it; " + kConfigSubstitution +
               "/ is " + config::config_directory().string() + ")" +
               (hint.empty() ? "" : "; " + hint));
  }
  return path;
}

std::filesystem::path Parameters::require_input_file(const std::string& key,
                                                     const std::string& hint) {
  if (!has(key)) {
    lookup(key);
    fields_.fail(component_prefix() + "missing required parameter '" + key + "'" +
                 (hint.empty() ? "" : "; " + hint));
  }
  return get_input_file(key, hint);
}

std::string Parameters::component_prefix() const {
  return component_.empty() ? "" : "component '" + component_ + "': ";
}

bool Parameters::has(const std::string& key) const { return fields_.child(key).defined(); }

void Parameters::reject_unread() const {
  if (!fields_.defined()) return;
  std::string known;
  for (const auto& key : read_) known += (known.empty() ? "" : ", ") + key;
  for (const auto& entry : fields_.node()) {
    const auto key = entry.first.as<std::string>();
    if (read_.count(key) == 0) {
      config::YamlField(entry.first, fields_.file(), fields_.path() + "." + key)
          .fail("unknown parameter (this component reads: " +
                (known.empty() ? std::string("none") : known) + ")");
    }
  }
}

}  // namespace icosa::runtime
