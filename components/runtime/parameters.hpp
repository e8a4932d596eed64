#pragma once

#include <filesystem>
#include <set>
#include <string>

#include "sim/config/yaml_field.hpp"

namespace icosa::runtime {

// A component's typed parameters, read from the `params:` mapping of its
// entry in a container file. Every read is checked: a value of the wrong type
// or out of range names the file, line and field; keys the component never
// read are reported by reject_unread() (they are almost always typos).
class Parameters {
 public:
  // An empty parameter set (every get() returns its default).
  Parameters();
  explicit Parameters(config::YamlField params);

  template <class T>
  T get(const std::string& key, T default_value) {
    const config::YamlField field = lookup(key);
    return field.defined() ? field.as<T>() : default_value;
  }

  // Like get(), for numbers that must lie in [min, max].
  double get_in_range(const std::string& key, double default_value, double min, double max);

  template <class T>
  T require(const std::string& key) {
    const config::YamlField field = lookup(key);
    if (!field.defined()) fields_.fail("missing required parameter '" + key + "'");
    return field.as<T>();
  }

  // A file the component reads (world_file, policy_file), resolved where the container file
  // names it by the one rule for paths in container files (container_path.hpp: relative to
  // that file; $(icosa_config)/ is the shipped config). A file that is not there is a
  // config::ConfigError naming the container file, line, component and field, and `hint`
  // (how to make one). An empty path when the parameter is absent.
  std::filesystem::path get_input_file(const std::string& key, const std::string& hint = "");
  // Like get_input_file(), for a file the component cannot do without.
  std::filesystem::path require_input_file(const std::string& key, const std::string& hint = "");

  bool has(const std::string& key) const;

  // The component that reads these parameters, named in the errors of get_input_file().
  void set_component(std::string name) { component_ = std::move(name); }

  // Throws config::ConfigError naming the first key that no get()/require() asked for.
  void reject_unread() const;

  const config::YamlField& fields() const { return fields_; }

 private:
  config::YamlField lookup(const std::string& key);
  // "component 'world': " (or "" when unnamed), the start of a problem's text.
  std::string component_prefix() const;

  config::YamlField fields_;
  std::string component_;
  std::set<std::string> read_;
};

}  // namespace icosa::runtime
