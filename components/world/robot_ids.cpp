#include "components/world/robot_ids.hpp"

#include <string>

#include "components/runtime/robot_ids_parameter.hpp"

namespace icosa::components::world {

std::vector<std::uint32_t> world_robot_ids(runtime::Parameters& params, std::size_t robot_count,
                                           std::vector<std::uint32_t> absent) {
  if (absent.empty()) {
    for (std::uint32_t i = 0; i < robot_count; ++i) absent.push_back(i);
  }
  const auto ids = runtime::read_robot_ids(params, "robot_ids", std::move(absent));
  if (ids.size() != robot_count) {
    params.fields()
        .child("robot_ids")
        .fail("gives " + std::to_string(ids.size()) + " ids for " + std::to_string(robot_count) +
              " robots");
  }
  return ids;
}

std::map<std::uint32_t, std::size_t> index_robot_ids(const std::vector<std::uint32_t>& ids) {
  std::map<std::uint32_t, std::size_t> index;
  for (std::size_t i = 0; i < ids.size(); ++i) index.emplace(ids[i], i);
  return index;
}

}  // namespace icosa::components::world
