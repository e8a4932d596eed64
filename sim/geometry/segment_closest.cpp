#include "sim/geometry/segment_closest.hpp"

#include <algorithm>

namespace icosa::sim::geometry {

SegmentClosest closest_points(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  const double c = dot(d1, r), b = dot(d1, d2);
  double s = 0.0, t = 0.0;
  if (a <= 1e-18 && e <= 1e-18) {
    // both points
  } else if (a <= 1e-18) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else if (e <= 1e-18) {
    s = std::clamp(-c / a, 0.0, 1.0);
  } else {
    const double denom = a * e - b * b;  // >= 0; 0 when parallel
    if (denom > 1e-12 * a * e) {
      s = std::clamp((b * f - c * e) / denom, 0.0, 1.0);
    } else {
      // Parallel: the middle of the overlap of q's projection onto p.
      const double lo = std::clamp(-c / a, 0.0, 1.0);
      const double hi = std::clamp((b - c) / a, 0.0, 1.0);
      s = 0.5 * (lo + hi);
    }
    t = (b * s + f) / e;
    if (t < 0.0) {
      t = 0.0;
      s = std::clamp(-c / a, 0.0, 1.0);
    } else if (t > 1.0) {
      t = 1.0;
      s = std::clamp((b - c) / a, 0.0, 1.0);
    }
  }
  SegmentClosest out;
  out.s = s;
  out.t = t;
  out.on_p = p0 + s * d1;
  out.on_q = q0 + t * d2;
  out.distance = norm(out.on_p - out.on_q);
  return out;
}

}  // namespace icosa::sim::geometry
