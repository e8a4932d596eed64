#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/runtime/parameters.hpp"

namespace icosa::components::runtime {

// A list of robot ids (the `robot_id` key of the robot topics) read from parameter `key`,
// with the one set of checks every component applies: when given, the list is not empty,
// each id is a non-negative integer within the topics' key (an IDL unsigned long, so
// 0-4294967295), and none is listed twice; each problem is a sim::config::ConfigError naming the
// file, line and field. When the parameter is absent, `absent` is returned as it is.
std::vector<std::uint32_t> read_robot_ids(Parameters& params, const std::string& key = "robot_ids",
                                          std::vector<std::uint32_t> absent = {});

}  // namespace icosa::components::runtime
