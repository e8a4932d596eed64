#pragma once

#include "components/runtime/parameters.hpp"
#include "sim/abstract/abstract_world.hpp"

namespace icosa::components::abstract_world {

// The robots a `abstract_world` component starts with, from its parameters
// (read by the component; exposed so tests can build the same world).
//
// Parameters: robot_count 4 (default: the length of robot_ids when given),
// width_m 50, height_m 50, speed_m_s 1, speed_by_heading_m_s [] (a calibrated speed at
// evenly spaced headings from +x: see sim::abstract::AbstractWorldSpec), max_turn_rad 0.1, step_s
// 0.1, placement "centre" | "random" | "explicit", spread_m 2 (centre: robots on a circle of that
// radius about the field's centre, facing outward), seed 1 (random: uniform positions and
// headings), start_positions_m [x0, y0, x1, y1, ...] and start_headings_rad [h0, h1, ...]
// (explicit; headings default 0).
sim::abstract::AbstractWorldSpec read_abstract_world_spec(runtime::Parameters& params);

}  // namespace icosa::components::abstract_world
