#pragma once

#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "sim/config/yaml_field.hpp"

namespace icosa::sim::config {

// One declared parameter, as `icosa components --params` lists it.
struct ParameterInfo {
  std::string key;
  std::string type;           // what the value must be: "a number", "a list of integers"
  std::string default_value;  // as YAML would write it; "" for a required one
  std::string range;          // "[0.1, 100]", ">= 1", "> 0"; "" when any value of the type
  bool required = false;
  std::string description;
};

// Thrown by a describing reader (ParameterReader::describing()) where a reader can declare
// nothing more (the end of the declarations, or a file it would need to load): the caller
// that asked for the listing catches it. Not an error.
struct ParametersDeclared {};

// The one reader of a mapping of parameters (a component's `params:`, an experiment's
// `params:`), shaped as rclcpp's: declaring a parameter is reading it. Every read records
// the key with its type, default and range; a wrong type or a value out of range names the
// file, line and field; reject_unread() refuses a key nobody read (almost always a typo) and
// suggests the closest key that was read.
class ParameterReader {
 public:
  // An empty mapping: every get() returns its default.
  ParameterReader();
  explicit ParameterReader(YamlField params);
  virtual ~ParameterReader() = default;
  ParameterReader(const ParameterReader&) = default;
  ParameterReader& operator=(const ParameterReader&) = default;
  // A reader that reads nothing and records every declaration: get() returns the default,
  // require() a placeholder, and end_declarations() throws ParametersDeclared.
  static ParameterReader describing();

  template <class T>
  T get(const std::string& key, T default_value, std::string_view description = {}) {
    const YamlField field = declare<T>(key, yaml_text(default_value), "", description);
    return field.defined() ? field.as<T>() : default_value;
  }

  // Like get(), for a number that must lie in [min, max].
  template <class T>
  T get_in_range(const std::string& key, T default_value, std::type_identity_t<T> min,
                 std::type_identity_t<T> max, std::string_view description = {}) {
    const YamlField field =
        declare<T>(key, yaml_text(default_value),
                   "[" + yaml_text(min) + ", " + yaml_text(max) + "]", description);
    if (!field.defined()) return default_value;
    const T value = field.as<T>();
    if (value < min || value > max) fail_out_of_range(field, value, min, max);
    return value;
  }

  // Like get(), for an integer of at least `min` ("must be at least 1, got 0").
  template <class T>
  T get_at_least(const std::string& key, T default_value, std::type_identity_t<T> min,
                 std::string_view description = {}) {
    const YamlField field =
        declare<T>(key, yaml_text(default_value), ">= " + yaml_text(min), description);
    if (!field.defined()) return default_value;
    const T value = field.as<T>();
    if (value < min) {
      field.fail("must be at least " + yaml_text(min) + ", got " + yaml_text(value));
    }
    return value;
  }

  // Like get(), for a number above zero ("must be positive").
  double get_positive(const std::string& key, double default_value,
                      std::string_view description = {});

  // A parameter without a default: missing is an error naming it. A describing reader
  // returns `placeholder`, so the declarations after it are listed too.
  template <class T>
  T require(const std::string& key, std::string_view description = {}, T placeholder = T{}) {
    const YamlField field = declare<T>(key, "", "", description, true);
    if (describing_) return placeholder;
    if (!field.defined()) fail_missing(key);
    return field.as<T>();
  }

  // Declares `key` (what it must be: `type`; its default: `default_text`) and returns its field,
  // for a value the caller parses itself (a list of names, a layout).
  YamlField get_field(const std::string& key, std::string type, std::string default_text = "",
                      std::string_view description = {}) {
    return record(ParameterInfo{key, std::move(type), std::move(default_text), "", false,
                                std::string(description)});
  }

  bool has(const std::string& key) const { return fields_.child(key).defined(); }
  // The value of `key` (read or not), for a check of the reader's own: field("x").fail(...).
  YamlField field(const std::string& key) const { return fields_.child(key); }
  const YamlField& fields() const { return fields_; }

  // Throws ConfigError naming the first key that nothing read, with the closest read key
  // when it looks like a typo of one; `reader` names who reads ("this component").
  void reject_unread(std::string_view reader = "this component") const;

  bool is_describing() const { return describing_; }
  // Everything declared so far, in declaration order, each key once.
  const std::vector<ParameterInfo>& declared() const { return declared_; }
  // In a describing reader, throws ParametersDeclared; otherwise nothing.
  void end_declarations() const;

  // A value as the listing and the messages write it (numbers as std::ostream does).
  static std::string yaml_text(bool value);
  static std::string yaml_text(int value);
  static std::string yaml_text(std::int64_t value);
  static std::string yaml_text(std::uint32_t value);
  static std::string yaml_text(double value);
  static std::string yaml_text(const std::string& value);
  template <class T>
  static std::string yaml_text(const std::vector<T>& values) {
    std::string text = "[";
    for (const auto& value : values) text += (text.size() > 1 ? ", " : "") + yaml_text(value);
    return text + "]";
  }

 protected:
  // Marks `key` read, records it (the first time) and returns its field.
  template <class T>
  YamlField declare(const std::string& key, std::string default_value, std::string range,
                    std::string_view description, bool required = false) {
    return record(ParameterInfo{key, expected_kind<T>(), std::move(default_value), std::move(range),
                                required, std::string(description)});
  }
  YamlField record(ParameterInfo info);
  // "missing required parameter 'key'" between `prefix` and `suffix`, at the mapping.
  [[noreturn]] void fail_missing(const std::string& key, const std::string& prefix = "",
                                 const std::string& suffix = "") const;

 private:
  template <class T>
  [[noreturn]] static void fail_out_of_range(const YamlField& field, T value, T min, T max) {
    field.fail("value " + yaml_text(value) + " is out of range [" + yaml_text(min) + ", " +
               yaml_text(max) + "]");
  }

  YamlField fields_;
  bool describing_ = false;
  std::set<std::string> read_;
  std::vector<ParameterInfo> declared_;
};

// The known name closest to `name` by edit distance, when it is close enough to be a typo
// (at most a third of its letters, and at least one, differ); "" otherwise.
std::string closest_name(const std::string& name, const std::set<std::string>& known);

}  // namespace icosa::sim::config
