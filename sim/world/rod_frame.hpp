#pragma once

#include <array>
#include <cstddef>

#include "sim/model/tensegrity_model.hpp"

namespace icosa::sim::world {

// The frame of rod `rod` in its robot's model frame (unit quaternion w, x, y, z): x along the
// rod from node_a to node_b, the frame the world builds the rod's body in, so that a rod's
// orientation in Ground (RodState) times its inverse is the model frame's orientation as that
// rod sees it. Defined in shard.cpp beside the body it describes (the same Simbody call).
std::array<double, 4> rod_frame_in_model(const model::TensegrityModel& model, std::size_t rod);

}  // namespace icosa::sim::world
