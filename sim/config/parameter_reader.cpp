#include "sim/config/parameter_reader.hpp"

#include <algorithm>
#include <sstream>

#include "sim/config/name_list.hpp"

namespace icosa::sim::config {
namespace {

template <class T>
std::string streamed(const T& value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

// Levenshtein distance, one row at a time.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

ParameterReader::ParameterReader() : fields_(YAML::Node(YAML::NodeType::Map), "", "params") {}

ParameterReader::ParameterReader(YamlField params) : fields_(std::move(params)) {
  if (fields_.defined()) fields_.expect_map();
}

ParameterReader ParameterReader::describing() {
  ParameterReader reader;
  reader.describing_ = true;
  return reader;
}

double ParameterReader::get_positive(const std::string& key, double default_value,
                                     std::string_view description) {
  const YamlField field = declare<double>(key, yaml_text(default_value), "> 0", description);
  if (!field.defined()) return default_value;
  const auto value = field.as<double>();
  if (!(value > 0.0)) field.fail("must be positive");
  return value;
}

YamlField ParameterReader::record(ParameterInfo info) {
  if (read_.insert(info.key).second) declared_.push_back(info);
  return fields_.child(info.key);
}

void ParameterReader::fail_missing(const std::string& key, const std::string& prefix,
                                   const std::string& suffix) const {
  fields_.fail(prefix + "missing required parameter '" + key + "'" + suffix);
}

void ParameterReader::end_declarations() const {
  if (describing_) throw ParametersDeclared{};
}

void ParameterReader::reject_unread(std::string_view reader) const {
  if (!fields_.defined()) return;
  const std::string known = read_.empty() ? std::string("none") : join_names(read_);
  for (const auto& entry : fields_.node()) {
    const auto key = entry.first.as<std::string>();
    if (read_.count(key) != 0) continue;
    const std::string near = closest_name(key, read_);
    const std::string path = fields_.path().empty() ? key : fields_.path() + "." + key;
    YamlField(entry.first, fields_.file(), path)
        .fail("unknown parameter (" + (near.empty() ? "" : "did you mean '" + near + "'? ") +
              std::string(reader) + " reads: " + known + ")");
  }
}

std::string ParameterReader::yaml_text(bool value) { return value ? "true" : "false"; }
std::string ParameterReader::yaml_text(int value) { return std::to_string(value); }
std::string ParameterReader::yaml_text(std::int64_t value) { return std::to_string(value); }
std::string ParameterReader::yaml_text(std::uint32_t value) { return std::to_string(value); }
std::string ParameterReader::yaml_text(double value) { return streamed(value); }
std::string ParameterReader::yaml_text(const std::string& value) {
  return value.empty() ? "''" : value;
}

std::string closest_name(const std::string& name, const std::set<std::string>& known) {
  const std::size_t allowed = std::max<std::size_t>(1, name.size() / 3);
  std::string best;
  std::size_t best_distance = allowed + 1;
  for (const auto& candidate : known) {
    const std::size_t distance = edit_distance(name, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace icosa::sim::config
