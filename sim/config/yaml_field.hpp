#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "sim/config/config_error.hpp"

namespace icosa::sim::config {

// A YAML node together with the file it came from and its dotted path, so that
// every read can report file, line and field when the value is wrong.
class YamlField {
 public:
  YamlField(YAML::Node node, std::string file, std::string path);

  // Parses a file; a missing file or malformed YAML is a ConfigError.
  static YamlField load_file(const std::filesystem::path& file);
  static YamlField load_string(const std::string& text, std::string file_label);

  bool defined() const { return node_.IsDefined() && !node_.IsNull(); }
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

  YamlField child(const std::string& key) const;
  YamlField item(std::size_t index) const;
  std::size_t size() const { return node_.size(); }

  // Converts to T (bool, integers, double, std::string, std::vector of
  // those); a wrong type names the field and what was expected.
  template <class T>
  T as() const;

  // Throws when the map holds a key outside `allowed` (catches typos).
  void expect_keys(std::initializer_list<std::string_view> allowed) const;
  void expect_keys(const std::vector<std::string_view>& allowed) const;
  // Throws when this node is not a map / sequence.
  void expect_map() const;
  void expect_sequence() const;

  ConfigLocation location() const;
  [[noreturn]] void fail(const std::string& problem) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

// Human name of what as<T>() expects ("an integer", "a list of numbers").
template <class T>
std::string expected_kind();

}  // namespace icosa::sim::config
