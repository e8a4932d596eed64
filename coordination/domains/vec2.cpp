#include "coordination/domains/vec2.hpp"

#include <cmath>

namespace icosa::coordination::domains {

double norm(Vec2 a) { return std::hypot(a.x, a.y); }
double distance(Vec2 a, Vec2 b) { return norm(a - b); }
double distance_squared(Vec2 a, Vec2 b) {
  const Vec2 d = a - b;
  return d.x * d.x + d.y * d.y;
}

}  // namespace icosa::coordination::domains
