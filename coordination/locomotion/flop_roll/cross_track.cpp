#include "coordination/locomotion/flop_roll/cross_track.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace icosa::coordination::locomotion::flop_roll {
namespace {

double from_segment(const sim::geometry::Vec3& a, const sim::geometry::Vec3& b,
                    const sim::geometry::Vec3& p) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length_sq = dx * dx + dy * dy;
  const double t = length_sq > 0.0
                       ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / length_sq, 0.0, 1.0)
                       : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

}  // namespace

double distance_from_polyline(const std::vector<sim::geometry::Vec3>& polyline,
                              const sim::geometry::Vec3& point) {
  if (polyline.empty()) throw std::invalid_argument("cross track: an empty path");
  if (polyline.size() == 1) return from_segment(polyline[0], polyline[0], point);
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    nearest = std::min(nearest, from_segment(polyline[i], polyline[i + 1], point));
  }
  return nearest;
}

CrossTrack cross_track(const std::vector<sim::geometry::Vec3>& polyline,
                       const std::vector<sim::geometry::Vec3>& positions) {
  CrossTrack out;
  for (const auto& p : positions) {
    const double d = distance_from_polyline(polyline, p);
    out.mean_m += d;
    out.max_m = std::max(out.max_m, d);
    ++out.samples;
  }
  if (out.samples > 0) out.mean_m /= static_cast<double>(out.samples);
  return out;
}

}  // namespace icosa::coordination::locomotion::flop_roll
