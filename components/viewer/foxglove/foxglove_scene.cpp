#include "components/viewer/foxglove/foxglove_scene.hpp"

#include <algorithm>
#include <cmath>

namespace icosa::components::viewer::foxglove {

nlohmann::json point(const Point& p) { return {{"x", p.x}, {"y", p.y}, {"z", p.z}}; }

nlohmann::json color(const Rgba& c) { return {{"r", c.r}, {"g", c.g}, {"b", c.b}, {"a", c.a}}; }

nlohmann::json time_of(double seconds) {
  const double whole = std::floor(std::max(0.0, seconds));
  return {{"sec", static_cast<std::int64_t>(whole)},
          {"nsec", static_cast<std::int64_t>((std::max(0.0, seconds) - whole) * 1e9)}};
}

nlohmann::json pose(const Point& position, const std::array<double, 4>& xyzw) {
  return {{"position", point(position)},
          {"orientation", {{"x", xyzw[0]}, {"y", xyzw[1]}, {"z", xyzw[2]}, {"w", xyzw[3]}}}};
}

std::array<double, 4> yaw_quaternion(double yaw_rad) {
  return {0.0, 0.0, std::sin(yaw_rad / 2), std::cos(yaw_rad / 2)};
}

nlohmann::json entity(const std::string& id, double stamp_s) {
  return {{"timestamp", time_of(stamp_s)},
          {"frame_id", "world"},
          {"id", id},
          {"lifetime", {{"sec", 0}, {"nsec", 0}}},
          {"frame_locked", false},
          {"metadata", nlohmann::json::array()},
          {"arrows", nlohmann::json::array()},
          {"cubes", nlohmann::json::array()},
          {"spheres", nlohmann::json::array()},
          {"cylinders", nlohmann::json::array()},
          {"lines", nlohmann::json::array()},
          {"triangles", nlohmann::json::array()},
          {"texts", nlohmann::json::array()},
          {"models", nlohmann::json::array()}};
}

nlohmann::json cube(const Point& centre, const Point& size, const Rgba& c, double yaw_rad) {
  return {
      {"pose", pose(centre, yaw_quaternion(yaw_rad))}, {"size", point(size)}, {"color", color(c)}};
}

nlohmann::json sphere(const Point& centre, double diameter, const Rgba& c) {
  return {
      {"pose", pose(centre)}, {"size", point({diameter, diameter, diameter})}, {"color", color(c)}};
}

nlohmann::json upright_cylinder(const Point& base, double diameter, double height, const Rgba& c) {
  return {{"pose", pose({base.x, base.y, base.z + height / 2})},
          {"size", point({diameter, diameter, height})},
          {"bottom_scale", 1.0},
          {"top_scale", 1.0},
          {"color", color(c)}};
}

nlohmann::json cylinder_between(const Point& a, const Point& b, double diameter, const Rgba& c) {
  const Point d{b.x - a.x, b.y - a.y, b.z - a.z};
  const double length = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  // The rotation taking +z onto d: axis z x d, angle acos(d_z / |d|) (half-angle form).
  std::array<double, 4> q{0, 0, 0, 1};
  if (length > 1e-12) {
    const Point u{d.x / length, d.y / length, d.z / length};
    const double w = 1.0 + u.z;
    if (w < 1e-9) {
      q = {1, 0, 0, 0};  // pointing down: half a turn about x
    } else {
      const double norm = std::sqrt(2.0 * w);
      q = {-u.y / norm, u.x / norm, 0.0, w / norm};
    }
  }
  return {{"pose", pose({(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2}, q)},
          {"size", point({diameter, diameter, length})},
          {"bottom_scale", 1.0},
          {"top_scale", 1.0},
          {"color", color(c)}};
}

nlohmann::json text(const Point& at, const std::string& words, double size_px, const Rgba& c) {
  return {{"pose", pose(at)},        {"billboard", true}, {"font_size", size_px},
          {"scale_invariant", true}, {"color", color(c)}, {"text", words}};
}

nlohmann::json line(LineType type, nlohmann::json points, double thickness_px, const Rgba& c) {
  return {{"type", static_cast<int>(type)},    {"pose", pose({0, 0, 0})},
          {"thickness", thickness_px},         {"scale_invariant", true},
          {"points", std::move(points)},       {"color", color(c)},
          {"colors", nlohmann::json::array()}, {"indices", nlohmann::json::array()}};
}

nlohmann::json scene_update(nlohmann::json entities, nlohmann::json deletions) {
  return {{"deletions", std::move(deletions)}, {"entities", std::move(entities)}};
}

nlohmann::json deletion(const std::string& id, double stamp_s) {
  return {{"timestamp", time_of(stamp_s)}, {"type", 0}, {"id", id}};
}

Rgba tension_color(double fraction) {
  const double t = std::clamp(fraction, 0.0, 1.0);
  return {0.25 + 0.75 * t, 0.15 * (1.0 - t), 1.0 - t, 1.0};
}

Rgba robot_color(std::uint32_t robot_id) {
  static constexpr Rgba palette[] = {
      {0.30, 0.60, 1.00, 1}, {0.20, 0.85, 0.45, 1}, {0.75, 0.45, 1.00, 1}, {0.10, 0.85, 0.90, 1},
      {1.00, 0.45, 0.75, 1}, {0.95, 0.95, 0.35, 1}, {0.55, 0.75, 0.25, 1}, {0.60, 0.60, 0.95, 1}};
  return palette[robot_id % (sizeof palette / sizeof palette[0])];
}

}  // namespace icosa::components::viewer::foxglove
