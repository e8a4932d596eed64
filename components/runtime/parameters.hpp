#pragma once

#include <filesystem>
#include <string>

#include "sim/config/parameter_reader.hpp"

namespace icosa::components::runtime {

// A component's typed parameters, read from the `params:` mapping of its entry in a container
// file: the one parameter reader (sim::config::ParameterReader: typed, range-checked, recorded,
// unread keys refused by reject_unread()) plus what only a component has: the files it reads,
// resolved by the container files' path rule, and its name in the errors.
class Parameters : public sim::config::ParameterReader {
 public:
  // An empty parameter set (every get() returns its default).
  Parameters() = default;
  explicit Parameters(sim::config::YamlField params) : ParameterReader(std::move(params)) {}
  // A reader that records the declarations of a component (icosa components --params).
  static Parameters describing() { return Parameters(ParameterReader::describing()); }

  // A file the component reads (world_file, policy_file), resolved where the container file
  // names it by the one rule for paths in container files (container_path.hpp: relative to
  // that file; $(icosa_config)/ is the shipped config). A file that is not there is a
  // sim::config::ConfigError naming the container file, line, component and field, and `hint`
  // (how to make one). An empty path when the parameter is absent (and when describing).
  std::filesystem::path get_input_file(const std::string& key, const std::string& hint = "");
  // Like get_input_file(), for a file the component cannot do without. A describing reader
  // stops here (sim::config::ParametersDeclared): nothing after it can be read without the file.
  std::filesystem::path require_input_file(const std::string& key, const std::string& hint = "");

  // The component that reads these parameters, named in the errors of get_input_file().
  void set_component(std::string name) { component_ = std::move(name); }

 private:
  explicit Parameters(ParameterReader reader) : ParameterReader(std::move(reader)) {}
  // "component 'world': " (or "" when unnamed), the start of a problem's text.
  std::string component_prefix() const;

  std::string component_;
};

}  // namespace icosa::components::runtime
