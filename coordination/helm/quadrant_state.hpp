#pragma once

// The flat learner's 8-variable state (section 6.2.2, Figure 6.10-a; the rover-domain
// state of Agogino & Tumer): the plane around robot i is cut into 4 quadrants relative to
// its heading, front [-45, 45) degrees, left [45, 135), back, right (boundaries on the
// diagonals), and for each quadrant q
//   POI density    s = sum_{POIs p in q} value_p / max(d(i, p), min_distance)
//   robot density  s = sum_{robots j != i in q} 1 / max(d(i, j), min_distance)
// each normalised into [0, 1) as x = s / (s + scale). scale is the density of all the POIs
// (of all the other robots) put at half the field diagonal, so x = 0.5 means "as much as
// everything at half the diagonal". Order: POI front, left, back, right, then robots the same.

#include <array>
#include <cstddef>
#include <span>

#include "coordination/domains/poi_field.hpp"
#include "coordination/learners/tile_coder.hpp"
#include "sim/abstract/abstract_world.hpp"

namespace icosa::coordination::helm {

struct QuadrantStateSpec {
  double poi_scale = 4.0 / 35.36;    // total POI value / (diagonal / 2)
  double robot_scale = 3.0 / 35.36;  // (robots - 1) / (diagonal / 2)
  double min_distance = 1.0;         // metres
};

using QuadrantState = std::array<double, 8>;

enum Quadrant { kFront = 0, kLeft = 1, kBack = 2, kRight = 3 };
// The quadrant of the displacement (dx, dy) seen from a robot heading `heading_rad`.
Quadrant quadrant_of(double heading_rad, double dx, double dy);

QuadrantState quadrant_state(const QuadrantStateSpec& spec,
                             std::span<const sim::abstract::AbstractRobot> robots,
                             std::span<const domains::Poi> pois, std::size_t agent);

// Independent tilings per variable over [0, 1] (a joint tiling of 8 variables is too large).
learners::TileCoder quadrant_tile_coder(int tiles = 11, int tilings = 4);

}  // namespace icosa::coordination::helm
