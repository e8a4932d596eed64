#pragma once

// A point or displacement in the plane of the coordination domains.

namespace icosa::coordination::domains {

struct Vec2 {
  double x = 0.0, y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(Vec2 a, double s) { return {a.x * s, a.y * s}; }
inline Vec2 operator*(double s, Vec2 a) { return {a.x * s, a.y * s}; }
inline bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }

double norm(Vec2 a);
double distance(Vec2 a, Vec2 b);
double distance_squared(Vec2 a, Vec2 b);

}  // namespace icosa::coordination::domains
