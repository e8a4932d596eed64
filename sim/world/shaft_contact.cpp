// Rod shafts against the ground and obstacles: Terrain::shaft_contact and
// CompositeTerrain::shaft_contact (declared in terrain.hpp).
#include <algorithm>
#include <cmath>

#include "sim/geometry/vec3_math.hpp"
#include "sim/world/terrain.hpp"

namespace icosa::sim::world {
namespace {

constexpr double kSampleSpacingM = 0.1;
constexpr int kGoldenIterations = 30;  // brackets shrink 0.618^30 ~ 5e-7

// The s in [lo, hi] that maximises a unimodal `depth(s)`.
template <class Depth>
double golden_maximum(const Depth& depth, double lo, double hi) {
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
  double f1 = depth(x1), f2 = depth(x2);
  for (int i = 0; i < kGoldenIterations; ++i) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + ratio * (hi - lo);
      f2 = depth(x2);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - ratio * (hi - lo);
      f1 = depth(x1);
    }
  }
  return 0.5 * (lo + hi);
}

// The contact at s if it is a shaft contact: touching, deeper than both ends,
// and away from them. Within one radius of an end the end's sphere covers the
// shaft, so a shaft contact there would push twice on one spot; from one to two
// radii its depth fades in linearly, so the force never jumps as the deepest
// point moves along the rod.
template <class Contact>
std::optional<ShaftContact> if_interior(const Contact& contact_at, double s, double length,
                                        double radius) {
  const double from_end = std::min(s, 1.0 - s) * length;
  const double weight = std::clamp((from_end - radius) / radius, 0.0, 1.0);
  if (weight <= 0.0) return std::nullopt;
  SurfaceContact c = contact_at(s);
  const double ends = std::max(contact_at(0.0).depth, contact_at(1.0).depth);
  if (c.depth <= 0.0 || c.depth <= ends + 1e-9) return std::nullopt;
  c.depth *= weight;
  return ShaftContact{s, c};
}

}  // namespace

std::optional<ShaftContact> Terrain::shaft_contact(const geometry::Vec3& a, const geometry::Vec3& b,
                                                   double radius) const {
  const geometry::Vec3 axis = b - a;
  auto contact_at = [&](double s) { return contact(a + s * axis, radius); };
  auto depth_at = [&](double s) { return contact_at(s).depth; };
  const int samples = std::max(2, static_cast<int>(std::ceil(norm(axis) / kSampleSpacingM)));
  int best = 0;
  double deepest = depth_at(0.0);
  for (int i = 1; i <= samples; ++i) {
    const double d = depth_at(static_cast<double>(i) / samples);
    if (d > deepest) {
      deepest = d;
      best = i;
    }
  }
  // Apart by more than the sag between samples, or deepest at an end.
  if (deepest < -1e-3 || best == 0 || best == samples) return std::nullopt;
  const double s = golden_maximum(depth_at, static_cast<double>(best - 1) / samples,
                                  static_cast<double>(best + 1) / samples);
  return if_interior(contact_at, s, norm(axis), radius);
}

std::optional<ShaftContact> CompositeTerrain::shaft_contact(const geometry::Vec3& a,
                                                            const geometry::Vec3& b,
                                                            double radius) const {
  std::optional<ShaftContact> best = base_->shaft_contact(a, b, radius);
  const geometry::Vec3 axis = b - a;
  const double low = std::min(a.z, b.z) - radius;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Placed& placed = placed_[i];
    if (low > placed.top) continue;  // wholly above it
    // Wholly beside it: the axis's horizontal distance from the footprint's
    // centre exceeds the footprint's reach plus the radius.
    const double cx = obstacles_[i].x_m, cy = obstacles_[i].y_m;
    const double hx = axis.x, hy = axis.y, h2 = hx * hx + hy * hy;
    const double t =
        h2 > 1e-18 ? std::clamp(((cx - a.x) * hx + (cy - a.y) * hy) / h2, 0.0, 1.0) : 0.0;
    const double reach = placed.reach + radius;
    if (std::hypot(a.x + t * hx - cx, a.y + t * hy - cy) > reach) continue;
    auto contact_at = [&](double s) { return obstacle_contact(i, a + s * axis, radius); };
    const double s = golden_maximum([&](double x) { return contact_at(x).depth; }, 0.0, 1.0);
    const auto found = if_interior(contact_at, s, norm(axis), radius);
    if (found && (!best || found->contact.depth > best->contact.depth)) best = found;
  }
  return best;
}

}  // namespace icosa::sim::world
