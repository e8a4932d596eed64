#pragma once

#include <vector>

#include "sim/geometry/icosahedron.hpp"

// How closely a robot followed a path (a router's waypoints): the horizontal distance of each
// sampled position from the polyline, the cross-track error.
namespace icosa::coordination::locomotion::flop_roll {

struct CrossTrack {
  double mean_m = 0.0, max_m = 0.0;
  std::size_t samples = 0;
};

// The horizontal distance of `point` from the nearest segment of `polyline` (at least one
// point; one point: the distance to it).
double distance_from_polyline(const std::vector<sim::geometry::Vec3>& polyline,
                              const sim::geometry::Vec3& point);

// Over `positions`.
CrossTrack cross_track(const std::vector<sim::geometry::Vec3>& polyline,
                       const std::vector<sim::geometry::Vec3>& positions);

}  // namespace icosa::coordination::locomotion::flop_roll
