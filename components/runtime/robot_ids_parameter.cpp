#include "components/runtime/robot_ids_parameter.hpp"

#include <set>

namespace icosa::components::runtime {

std::vector<std::uint32_t> read_robot_ids(Parameters& params, const std::string& key,
                                          std::vector<std::uint32_t> absent) {
  // The conversion checks each id's range (negative or above the key's 32 bits fails).
  const auto ids = params.get<std::vector<std::uint32_t>>(key, {});
  if (!params.has(key)) return absent;
  const sim::config::YamlField field = params.fields().child(key);
  if (ids.empty()) field.fail("lists no robot id (leave it out for the default)");
  std::set<std::uint32_t> seen;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (!seen.insert(ids[i]).second) {
      field.item(i).fail("robot id " + std::to_string(ids[i]) + " listed twice");
    }
  }
  return ids;
}

}  // namespace icosa::components::runtime
