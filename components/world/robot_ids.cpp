#include "components/world/robot_ids.hpp"

#include <string>

namespace icosa::components {

std::vector<std::uint32_t> read_robot_ids(runtime::Parameters& params, std::size_t robot_count) {
  auto ids = params.get<std::vector<std::uint32_t>>("robot_ids", {});
  if (ids.empty()) {
    for (std::uint32_t i = 0; i < robot_count; ++i) ids.push_back(i);
  }
  if (ids.size() != robot_count) {
    params.fields()
        .child("robot_ids")
        .fail("gives " + std::to_string(ids.size()) + " ids for " + std::to_string(robot_count) +
              " robots");
  }
  std::map<std::uint32_t, std::size_t> seen;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (!seen.emplace(ids[i], i).second) {
      params.fields()
          .child("robot_ids")
          .fail("robot id " + std::to_string(ids[i]) + " listed twice");
    }
  }
  return ids;
}

std::map<std::uint32_t, std::size_t> index_robot_ids(const std::vector<std::uint32_t>& ids) {
  std::map<std::uint32_t, std::size_t> index;
  for (std::size_t i = 0; i < ids.size(); ++i) index.emplace(ids[i], i);
  return index;
}

}  // namespace icosa::components
