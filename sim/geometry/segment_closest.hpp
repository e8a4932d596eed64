#pragma once

#include "sim/geometry/vec3_math.hpp"

namespace icosa::sim::geometry {

// The closest points of segments p0-p1 and q0-q1: p0 + s (p1 - p0) and
// q0 + t (q1 - q0) with s, t in [0, 1]. Parallel segments get the pair at the
// middle of their overlap, so the answer moves continuously as they turn.
struct SegmentClosest {
  double s = 0.0;
  double t = 0.0;
  Vec3 on_p;
  Vec3 on_q;
  double distance = 0.0;
};

SegmentClosest closest_points(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

}  // namespace icosa::sim::geometry
