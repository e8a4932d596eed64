#pragma once

// The free space a robot's centre may cross, in the plane: a rectangular field minus every
// obstacle footprint (the world file's boxes and cylinders) grown by an inflation (the
// robot's radius plus a margin). Checks are exact geometry, not sampling: a segment is free
// when its distance to every footprint exceeds the inflation.

#include <optional>
#include <span>
#include <vector>

#include "coordination/domains/vec2.hpp"
#include "sim/world/terrain.hpp"
#include "sim/world/world_spec.hpp"

namespace icosa::coordination::routing {

struct FieldBounds {
  double min_x = 0.0, min_y = 0.0, max_x = 50.0, max_y = 50.0;
};

class ObstacleMap {
 public:
  // std::invalid_argument for an empty field or a negative inflation.
  ObstacleMap(FieldBounds bounds, std::vector<sim::world::Obstacle> obstacles, double inflation_m);

  const FieldBounds& bounds() const { return bounds_; }
  const std::vector<sim::world::Obstacle>& obstacles() const { return obstacles_; }
  double inflation_m() const { return inflation_m_; }

  // Distance from p to obstacle i's footprint (negative inside it).
  double footprint_distance(std::size_t i, domains::Vec2 p) const;
  // The least footprint distance minus the inflation: > 0 where the centre may be.
  double clearance(domains::Vec2 p) const;
  // Inside the field and clear of every inflated footprint.
  bool point_free(domains::Vec2 p) const;
  // Every point of the segment is free (exact: distances between convex shapes).
  bool segment_free(domains::Vec2 a, domains::Vec2 b) const;
  bool path_free(std::span<const domains::Vec2> waypoints) const;
  // The free point nearest p within max_m (searched on rings of step_m), or nullopt. The
  // search is bounded whatever the numbers (max_m may come from another program): max_m is cut
  // to the distance from p to the field's farthest corner (no wider ring meets the field), and
  // a search of more than kMaxProbes points takes as many rings as that budget allows, spread
  // over max_m (coarser than step_m). nullopt for a p or a max_m that is NaN or infinite
  // (+infinity: the cut applies); std::invalid_argument for a step_m that is not positive.
  std::optional<domains::Vec2> nearest_free(domains::Vec2 p, double max_m,
                                            double step_m = 0.1) const;
  static constexpr long kMaxProbes = 250'000;

 private:
  struct Placed {
    domains::Vec2 centre;
    double cos_yaw = 1.0, sin_yaw = 0.0, half_x = 0.0, half_y = 0.0, radius = 0.0;
    bool box = true;
  };
  domains::Vec2 to_local(const Placed& o, domains::Vec2 p) const;
  double segment_distance(const Placed& o, domains::Vec2 a, domains::Vec2 b) const;
  bool in_field(domains::Vec2 p) const;

  FieldBounds bounds_;
  std::vector<sim::world::Obstacle> obstacles_;
  std::vector<Placed> placed_;
  double inflation_m_;
};

// The radius of a world's largest robot seen from above: its nodes' farthest reach from the
// model centre plus the rod radius (what a map inflates obstacles by, before a margin); 0
// for a world without robots.
double robot_footprint_radius(const sim::world::WorldSpec& spec);

// Distance from p to the segment ab.
double point_segment_distance(domains::Vec2 p, domains::Vec2 a, domains::Vec2 b);

}  // namespace icosa::coordination::routing
