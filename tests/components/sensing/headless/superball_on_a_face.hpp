#pragma once

#include "sim/model/tensegrity_model.hpp"
#include "sim/world/placement.hpp"
#include "sim/world/world_spec.hpp"

namespace icosa::components::sensing::headless {

// One superball, its hull face 0 turned down, its centre 0.7 m up: it drops onto the face.
inline sim::world::WorldSpec superball_on_a_face() {
  const auto model = sim::model::load_model_preset("superball");
  sim::world::WorldSpec spec;
  spec.robots.push_back(sim::world::RobotPlacement{model, sim::geometry::Vec3{0, 0, 0.7},
                                                   sim::world::face_down_orientation(model, 0)});
  return spec;
}

}  // namespace icosa::components::sensing::headless
