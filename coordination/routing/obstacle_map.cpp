#include "coordination/routing/obstacle_map.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace icosa::coordination::routing {
namespace {

double cross(domains::Vec2 a, domains::Vec2 b) { return a.x * b.y - a.y * b.x; }

// Whether segments ab and cd share a point.
bool segments_intersect(domains::Vec2 a, domains::Vec2 b, domains::Vec2 c, domains::Vec2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  const auto on = [](domains::Vec2 p, domains::Vec2 q,
                     domains::Vec2 r) {  // r on segment pq, given collinear
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  return (d1 == 0 && on(a, b, c)) || (d2 == 0 && on(a, b, d)) || (d3 == 0 && on(c, d, a)) ||
         (d4 == 0 && on(c, d, b));
}

// Distance from a point (in a box's frame) to the axis-aligned box of half sizes hx, hy.
double box_distance(domains::Vec2 p, double hx, double hy) {
  const double qx = std::abs(p.x) - hx, qy = std::abs(p.y) - hy;
  const double outside = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
  return outside + std::min(std::max(qx, qy), 0.0);
}

}  // namespace

double robot_footprint_radius(const sim::world::WorldSpec& spec) {
  double radius = 0.0;
  for (const sim::world::RobotPlacement& robot : spec.robots) {
    double rod = 0.0;
    for (const auto& r : robot.model.rods) rod = std::max(rod, r.radius_m);
    for (const sim::geometry::Vec3& node : robot.model.nodes) {
      radius = std::max(radius, std::hypot(std::hypot(node.x, node.y), node.z) + rod);
    }
  }
  return radius;
}

double point_segment_distance(domains::Vec2 p, domains::Vec2 a, domains::Vec2 b) {
  const domains::Vec2 ab = b - a;
  const double length_sq = ab.x * ab.x + ab.y * ab.y;
  if (length_sq == 0.0) return distance(p, a);
  const double t = std::clamp(((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / length_sq, 0.0, 1.0);
  return distance(p, a + ab * t);
}

ObstacleMap::ObstacleMap(FieldBounds bounds, std::vector<sim::world::Obstacle> obstacles,
                         double inflation_m)
    : bounds_(bounds), obstacles_(std::move(obstacles)), inflation_m_(inflation_m) {
  if (!(bounds_.max_x > bounds_.min_x) || !(bounds_.max_y > bounds_.min_y)) {
    throw std::invalid_argument("the field is empty (max must exceed min)");
  }
  if (!(inflation_m_ >= 0.0)) throw std::invalid_argument("the inflation must be >= 0");
  for (const sim::world::Obstacle& o : obstacles_) {
    Placed p;
    p.centre = {o.x_m, o.y_m};
    p.box = o.shape == sim::world::Obstacle::Shape::box;
    p.cos_yaw = std::cos(o.yaw_rad);
    p.sin_yaw = std::sin(o.yaw_rad);
    p.half_x = 0.5 * o.size_x_m;
    p.half_y = 0.5 * o.size_y_m;
    p.radius = o.radius_m;
    placed_.push_back(p);
  }
}

domains::Vec2 ObstacleMap::to_local(const Placed& o, domains::Vec2 p) const {
  const domains::Vec2 d = p - o.centre;
  return {o.cos_yaw * d.x + o.sin_yaw * d.y, -o.sin_yaw * d.x + o.cos_yaw * d.y};
}

double ObstacleMap::footprint_distance(std::size_t i, domains::Vec2 p) const {
  const Placed& o = placed_.at(i);
  if (!o.box) return distance(p, o.centre) - o.radius;
  return box_distance(to_local(o, p), o.half_x, o.half_y);
}

double ObstacleMap::segment_distance(const Placed& o, domains::Vec2 a, domains::Vec2 b) const {
  if (!o.box) return point_segment_distance(o.centre, a, b) - o.radius;
  // Between a segment and a convex polygon that it does not cross, the least distance is
  // from an end of the segment to the polygon or from a corner of the polygon to the segment.
  const domains::Vec2 la = to_local(o, a), lb = to_local(o, b);
  const domains::Vec2 corners[4] = {
      {-o.half_x, -o.half_y}, {o.half_x, -o.half_y}, {o.half_x, o.half_y}, {-o.half_x, o.half_y}};
  if (box_distance(la, o.half_x, o.half_y) <= 0.0) return box_distance(la, o.half_x, o.half_y);
  for (int k = 0; k < 4; ++k) {
    if (segments_intersect(la, lb, corners[k], corners[(k + 1) % 4])) return 0.0;
  }
  double least =
      std::min(box_distance(la, o.half_x, o.half_y), box_distance(lb, o.half_x, o.half_y));
  for (const domains::Vec2& c : corners) least = std::min(least, point_segment_distance(c, la, lb));
  return least;
}

bool ObstacleMap::in_field(domains::Vec2 p) const {
  return p.x >= bounds_.min_x && p.x <= bounds_.max_x && p.y >= bounds_.min_y &&
         p.y <= bounds_.max_y;
}

double ObstacleMap::clearance(domains::Vec2 p) const {
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < placed_.size(); ++i)
    least = std::min(least, footprint_distance(i, p));
  return least - inflation_m_;
}

bool ObstacleMap::point_free(domains::Vec2 p) const { return in_field(p) && clearance(p) > 0.0; }

bool ObstacleMap::segment_free(domains::Vec2 a, domains::Vec2 b) const {
  // The field is convex: both ends inside means the whole segment is.
  if (!in_field(a) || !in_field(b)) return false;
  for (const Placed& o : placed_) {
    if (segment_distance(o, a, b) <= inflation_m_) return false;
  }
  return true;
}

bool ObstacleMap::path_free(std::span<const domains::Vec2> waypoints) const {
  if (waypoints.size() == 1) return point_free(waypoints[0]);
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    if (!segment_free(waypoints[i - 1], waypoints[i])) return false;
  }
  return true;
}

std::optional<domains::Vec2> ObstacleMap::nearest_free(domains::Vec2 p, double max_m,
                                                       double step_m) const {
  if (!(step_m > 0.0) || !std::isfinite(step_m)) {
    throw std::invalid_argument("nearest_free: the ring step must be a positive length");
  }
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::isnan(max_m)) return std::nullopt;
  if (point_free(p)) return p;
  // No ring wider than the farthest corner of the field holds a point of it.
  const double reach =
      std::hypot(std::max(std::abs(p.x - bounds_.min_x), std::abs(p.x - bounds_.max_x)),
                 std::max(std::abs(p.y - bounds_.min_y), std::abs(p.y - bounds_.max_y)));
  max_m = std::min(max_m, reach);
  if (!std::isfinite(max_m)) return std::nullopt;  // p beyond any double distance of the field
  // Rings 1..n of about 2 pi k points each: about pi n^2 points in all. Past the budget, the
  // rings that fit it, spread over max_m.
  const auto budget_rings =
      static_cast<long>(std::sqrt(static_cast<double>(kMaxProbes) / std::numbers::pi));
  long rings = 0;
  if (max_m / step_m > static_cast<double>(budget_rings) + 1.0) {
    rings = budget_rings;
    step_m = max_m / static_cast<double>(rings);
  } else {
    // Every ring of radius ring * step_m <= max_m (to 1e-12 m).
    while (static_cast<double>(rings + 1) * step_m <= max_m + 1e-12) ++rings;
  }
  for (long ring = 1; ring <= rings; ++ring) {
    const double r = static_cast<double>(ring) * step_m;
    const long around = std::max(8L, static_cast<long>(std::ceil(2.0 * std::numbers::pi * ring)));
    std::optional<domains::Vec2> best;
    double best_clearance = 0.0;
    for (long k = 0; k < around; ++k) {
      const double angle =
          2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(around);
      const domains::Vec2 q{p.x + r * std::cos(angle), p.y + r * std::sin(angle)};
      if (!in_field(q)) continue;
      const double c = clearance(q);
      if (c > 0.0 && (!best || c > best_clearance)) {
        best = q;
        best_clearance = c;
      }
    }
    if (best) return best;
  }
  return std::nullopt;
}

}  // namespace icosa::coordination::routing
