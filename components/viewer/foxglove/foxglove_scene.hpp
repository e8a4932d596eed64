#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

// Builders of foxglove.SceneUpdate JSON (the schema Foxglove and Lichtblick draw 3D scenes
// from): entities and their primitives. Z is up, units are metres, colours are 0..1.
namespace icosa::components::viewer::foxglove {

struct Point {
  double x = 0.0, y = 0.0, z = 0.0;
};
struct Rgba {
  double r = 1.0, g = 1.0, b = 1.0, a = 1.0;
};

nlohmann::json point(const Point& p);
nlohmann::json color(const Rgba& c);
nlohmann::json time_of(double seconds);
// Position and orientation as a quaternion (x, y, z, w).
nlohmann::json pose(const Point& position, const std::array<double, 4>& xyzw = {0, 0, 0, 1});
// The rotation about z by yaw.
std::array<double, 4> yaw_quaternion(double yaw_rad);

// An empty entity: the primitive arrays are filled by the caller.
nlohmann::json entity(const std::string& id, double stamp_s);
nlohmann::json cube(const Point& centre, const Point& size, const Rgba& c, double yaw_rad = 0.0);
nlohmann::json sphere(const Point& centre, double diameter, const Rgba& c);
// A cylinder (axis along z) standing from z0 to z1 at (x, y).
nlohmann::json upright_cylinder(const Point& base, double diameter, double height, const Rgba& c);
// A cylinder from a to b.
nlohmann::json cylinder_between(const Point& a, const Point& b, double diameter, const Rgba& c);
nlohmann::json text(const Point& at, const std::string& words, double size_px, const Rgba& c);
// A LINE_STRIP (type 0) or LINE_LIST (type 2) with one colour.
enum class LineType { strip = 0, loop = 1, list = 2 };
nlohmann::json line(LineType type, nlohmann::json points, double thickness_px, const Rgba& c);

nlohmann::json scene_update(nlohmann::json entities,
                            nlohmann::json deletions = nlohmann::json::array());
// {"type": 0, "id": ...}: delete one entity.
nlohmann::json deletion(const std::string& id, double stamp_s);

// The colour of a cable at `fraction` of its tension limit: blue when slack, through purple,
// to red at the limit (no green: the rods' orange stays theirs alone).
Rgba tension_color(double fraction);
// A colour per robot for its path and track (never orange).
Rgba robot_color(std::uint32_t robot_id);
inline constexpr Rgba kRodColor{1.0, 0.55, 0.0, 1.0};

}  // namespace icosa::components::viewer::foxglove
