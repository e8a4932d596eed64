#pragma once

#include <array>
#include <vector>

#include "sim/model/tensegrity_model.hpp"

// Where the sensors sit on a robot: fixed by the model's geometry, the same for the world's
// sensor models and the estimator (and a real robot: docs/sensing.md).
namespace icosa::sim::sensors {

// The IMU frame of end cap `node` in the model frame (unit quaternion w, x, y, z): x along
// its rod, outward (from the rod's other node toward this one); y = x cross a, normalised,
// with a the model axis (X, Y or Z) least parallel to the rod; z = x cross y.
std::array<double, 4> imu_mounting(const model::TensegrityModel& model, int node);

// The two cables whose transducers (and motors) each end cap carries: [node] -> two muscle
// indices, every muscle carried by exactly one of its two end caps (an Euler orientation of
// the cable graph, which has four cables at every node). Throws std::invalid_argument for a
// model where that is impossible (a node with a cable count other than four).
std::vector<std::array<int, 2>> carried_cables(const model::TensegrityModel& model);

}  // namespace icosa::sim::sensors
