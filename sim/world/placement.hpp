#pragma once

#include <array>

#include "sim/model/tensegrity_model.hpp"

namespace icosa::sim::world {

// The orientation (unit quaternion w, x, y, z) that turns hull face `face`
// of `model` to face straight down, so the robot rests on it when dropped.
// A robot started with the identity orientation stands on an edge (two rod
// ends at equal height), a balance the symmetric dynamics never breaks.
std::array<double, 4> face_down_orientation(const model::TensegrityModel& model, std::size_t face);

// The first equilateral hull face (three muscle edges) of `model`, 0 when it has none: the
// face robots start on in learning, tests and benchmarks.
std::size_t first_equilateral_face(const model::TensegrityModel& model);

// `q` followed by a turn of `yaw_rad` about the vertical.
std::array<double, 4> with_yaw(const std::array<double, 4>& q, double yaw_rad);

// `q` followed by the shortest turn taking the vertical to `up` (a unit vector): a face turned
// straight down by `q` then lies against ground whose normal is `up` (a slope under the robot).
std::array<double, 4> onto_ground(const std::array<double, 4>& q, const geometry::Vec3& up);

}  // namespace icosa::sim::world
