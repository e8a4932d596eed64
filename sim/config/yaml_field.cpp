#include "sim/config/yaml_field.hpp"

#include "sim/config/text_file.hpp"
#include "sim/config/yaml_bounds.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <vector>

namespace icosa::sim::config {
namespace {

std::string scalar_preview(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

template <class T>
T convert_scalar(const YamlField& field) {
  const YAML::Node& node = field.node();
  if (!node.IsScalar()) {
    field.fail("expected " + expected_kind<T>() + ", got " + scalar_preview(node));
  }
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    field.fail("expected " + expected_kind<T>() + ", got " + scalar_preview(node));
  }
}

template <class T>
std::vector<T> convert_list(const YamlField& field) {
  if (!field.node().IsSequence()) {
    field.fail("expected " + expected_kind<std::vector<T>>() + ", got " +
               scalar_preview(field.node()));
  }
  std::vector<T> values;
  values.reserve(field.size());
  for (std::size_t i = 0; i < field.size(); ++i) values.push_back(field.item(i).as<T>());
  return values;
}

}  // namespace

template <>
std::string expected_kind<bool>() {
  return "true or false";
}
template <>
std::string expected_kind<int>() {
  return "an integer";
}
template <>
std::string expected_kind<std::int64_t>() {
  return "an integer";
}
template <>
std::string expected_kind<std::uint32_t>() {
  return "a non-negative integer";
}
template <>
std::string expected_kind<double>() {
  return "a number";
}
template <>
std::string expected_kind<std::string>() {
  return "a string";
}
template <>
std::string expected_kind<std::vector<int>>() {
  return "a list of integers";
}
template <>
std::string expected_kind<std::vector<std::uint32_t>>() {
  return "a list of non-negative integers";
}
template <>
std::string expected_kind<std::vector<double>>() {
  return "a list of numbers";
}
template <>
std::string expected_kind<std::vector<std::string>>() {
  return "a list of strings";
}

YamlField::YamlField(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

YamlField YamlField::load_file(const std::filesystem::path& file) {
  return load_string(read_text_file(file, "YAML file", YamlLimits{}.max_bytes + 1), file.string());
}

YamlField YamlField::load_string(const std::string& text, std::string file_label) {
  check_yaml_size(text, file_label);
  try {
    YAML::Node root = YAML::Load(text);  // before file_label can be moved from
    check_yaml_tree(root, file_label);
    return YamlField(std::move(root), std::move(file_label), "");
  } catch (const YAML::ParserException& error) {
    throw ConfigError(ConfigLocation{file_label, error.mark.line + 1, error.mark.column + 1, ""},
                      "malformed YAML: " + error.msg);
  }
}

YamlField YamlField::child(const std::string& key) const {
  // A missing key yields an invalid node on which most yaml-cpp calls throw:
  // keep a valid null node instead.
  YAML::Node sub;
  if (node_.IsDefined() && node_.IsMap()) {
    const YAML::Node found = node_[key];
    if (found.IsDefined()) sub = found;
  }
  return YamlField(sub, file_, path_.empty() ? key : path_ + "." + key);
}

YamlField YamlField::item(std::size_t index) const {
  return YamlField(node_[index], file_, path_ + "[" + std::to_string(index) + "]");
}

template <>
bool YamlField::as<bool>() const {
  return convert_scalar<bool>(*this);
}
template <>
int YamlField::as<int>() const {
  return convert_scalar<int>(*this);
}
template <>
std::int64_t YamlField::as<std::int64_t>() const {
  return convert_scalar<std::int64_t>(*this);
}
template <>
std::uint32_t YamlField::as<std::uint32_t>() const {
  // yaml-cpp wraps negative numbers into unsigned ones: read signed first.
  const auto value = convert_scalar<std::int64_t>(*this);
  if (value < 0 || value > static_cast<std::int64_t>(UINT32_MAX)) {
    fail("expected " + expected_kind<std::uint32_t>() + ", got " + scalar_preview(node_));
  }
  return static_cast<std::uint32_t>(value);
}
template <>
double YamlField::as<double>() const {
  // YAML's .nan and .inf pass every `value < min || value > max` check: refused here, once,
  // for every number icosa reads from a file.
  const double value = convert_scalar<double>(*this);
  if (!std::isfinite(value)) fail("expected a finite number, got " + scalar_preview(node_));
  return value;
}
template <>
std::string YamlField::as<std::string>() const {
  return convert_scalar<std::string>(*this);
}
template <>
std::vector<int> YamlField::as<std::vector<int>>() const {
  return convert_list<int>(*this);
}
template <>
std::vector<std::uint32_t> YamlField::as<std::vector<std::uint32_t>>() const {
  return convert_list<std::uint32_t>(*this);
}
template <>
std::vector<double> YamlField::as<std::vector<double>>() const {
  return convert_list<double>(*this);
}
template <>
std::vector<std::string> YamlField::as<std::vector<std::string>>() const {
  return convert_list<std::string>(*this);
}

void YamlField::expect_map() const {
  if (!node_.IsMap()) fail("expected a mapping (key: value lines), got " + scalar_preview(node_));
}

void YamlField::expect_sequence() const {
  if (!node_.IsSequence()) fail("expected a list, got " + scalar_preview(node_));
}

void YamlField::expect_keys(std::initializer_list<std::string_view> allowed) const {
  expect_keys(std::vector<std::string_view>(allowed));
}

void YamlField::expect_keys(const std::vector<std::string_view>& allowed) const {
  expect_map();
  for (const auto& entry : node_) {
    const auto key = entry.first.as<std::string>();
    bool known = false;
    std::string listing;
    for (const auto name : allowed) {
      known = known || key == name;
      listing += (listing.empty() ? "" : ", ") + std::string(name);
    }
    if (!known) {
      YamlField(entry.first, file_, path_.empty() ? key : path_ + "." + key)
          .fail("unknown field (expected one of: " + listing + ")");
    }
  }
}

ConfigLocation YamlField::location() const {
  const YAML::Mark mark = node_.IsDefined() ? node_.Mark() : YAML::Mark::null_mark();
  const bool known = mark.line >= 0;
  return ConfigLocation{file_, known ? mark.line + 1 : 0, known ? mark.column + 1 : 0, path_};
}

void YamlField::fail(const std::string& problem) const { throw ConfigError(location(), problem); }

}  // namespace icosa::sim::config
