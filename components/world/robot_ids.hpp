#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "components/runtime/parameters.hpp"

namespace icosa::components::world {

// The DDS robot_id of each of a world's `robot_count` robots: the `robot_ids` parameter
// (runtime::read_robot_ids' checks), `absent` when it is not given (0..N-1 when that is
// empty too). A list of another length than the robots is a sim::config::ConfigError naming it.
std::vector<std::uint32_t> world_robot_ids(runtime::Parameters& params, std::size_t robot_count,
                                           std::vector<std::uint32_t> absent = {});

// robot_id -> index into `ids`.
std::map<std::uint32_t, std::size_t> index_robot_ids(const std::vector<std::uint32_t>& ids);

}  // namespace icosa::components::world
