#include "apps/cli/component_parameters_output.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <vector>

#include "apps/cli/listing_output.hpp"
#include "components/runtime/parameter_listing.hpp"

namespace icosa::apps::cli {
namespace {

nlohmann::ordered_json to_json(const sim::config::ParameterInfo& info) {
  return {{"key", info.key},
          {"type", info.type},
          {"default",
           info.required ? nlohmann::ordered_json() : nlohmann::ordered_json(info.default_value)},
          {"range", info.range},
          {"required", info.required},
          {"description", info.description}};
}

// One line a parameter: key, type, "required" or its default, range, description.
void print_table(const std::string& type, const std::vector<sim::config::ParameterInfo>& declared) {
  std::size_t key_width = 3;
  std::size_t type_width = 4;
  for (const auto& info : declared) {
    key_width = std::max(key_width, info.key.size());
    type_width = std::max(type_width, info.type.size());
  }
  if (declared.empty()) fmt::print("{} declares no parameters\n", type);
  for (const auto& info : declared) {
    const std::string value = info.required                ? "required"
                              : info.default_value.empty() ? "optional"
                                                           : "default " + info.default_value;
    std::string line =
        fmt::format("{:<{}}  {:<{}}  {}", info.key, key_width, info.type, type_width, value);
    if (!info.range.empty()) line += "  range " + info.range;
    if (!info.description.empty()) line += "  (" + info.description + ")";
    fmt::print("{}\n", line);
  }
}

}  // namespace

void print_component_parameters(const components::runtime::ComponentRegistry& registry,
                                const std::string& type, bool json) {
  const std::vector<sim::config::ParameterInfo> declared =
      components::runtime::describe_component_parameters(registry, type);
  if (json) {
    print_json_array(declared, to_json);
  } else {
    print_table(type, declared);
  }
}

}  // namespace icosa::apps::cli
