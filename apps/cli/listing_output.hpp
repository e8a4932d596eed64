#pragma once

#include <fmt/core.h>

#include <nlohmann/json.hpp>

// How `icosa node list` and `icosa topic list` print what they found on the domain.
namespace icosa::apps::cli {

// Every item as one element of a JSON array (through `to_json`), indented by two.
template <class Items, class ToJson>
void print_json_array(const Items& items, ToJson to_json) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& item : items) out.push_back(to_json(item));
  fmt::print("{}\n", out.dump(2));
}

// The line for an empty listing: "no <what> seen on domain <id> within <wait> s".
inline void print_nothing_seen(const char* what, int domain_id, double wait_s) {
  fmt::print("no {} seen on domain {} within {} s\n", what, domain_id, wait_s);
}

}  // namespace icosa::apps::cli
