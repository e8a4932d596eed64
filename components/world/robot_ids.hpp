#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "components/runtime/parameters.hpp"

namespace icosa::components {

// The DDS robot_id of each of a world's `robot_count` robots, from the
// `robot_ids` parameter (default 0..N-1). A list of the wrong length or with
// a repeated id is a config::ConfigError naming the field.
std::vector<std::uint32_t> read_robot_ids(runtime::Parameters& params, std::size_t robot_count);

// robot_id -> index into `ids`.
std::map<std::uint32_t, std::size_t> index_robot_ids(const std::vector<std::uint32_t>& ids);

}  // namespace icosa::components
