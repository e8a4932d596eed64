#pragma once

#include <algorithm>

#include "sim/geometry/segment_closest.hpp"

// Kept C++17-clean: robot_forces.cpp (a Simbody file) includes it.
namespace icosa::sim::world {

// The normal force law of every contact in the world: Hunt-Crossley with a
// linear spring, Fn = k d (1 + 1.5 c v_in) for penetration d and approach
// speed v_in, never pulling.
inline double hunt_crossley_force(double stiffness_n_m, double dissipation_s_m, double depth_m,
                                  double approach_m_s) {
  if (depth_m <= 0.0) return 0.0;
  return std::max(0.0, stiffness_n_m * depth_m * (1.0 + 1.5 * dissipation_s_m * approach_m_s));
}

// Two capsules (segments p and q swept by radii rp and rq) that overlap:
// where, how deep, and the unit normal pointing from q toward p.
struct CapsuleOverlap {
  bool touching = false;
  double depth_m = 0.0;
  geometry::Vec3 normal{0.0, 0.0, 1.0};
  geometry::Vec3 on_p;  // the closest point on p's axis
  geometry::Vec3 on_q;  // the closest point on q's axis
};

inline CapsuleOverlap capsule_overlap(const geometry::Vec3& p0, const geometry::Vec3& p1, double rp,
                                      const geometry::Vec3& q0, const geometry::Vec3& q1,
                                      double rq) {
  CapsuleOverlap out;
  const geometry::SegmentClosest c = closest_points(p0, p1, q0, q1);
  out.depth_m = rp + rq - c.distance;
  if (out.depth_m <= 0.0) return out;
  out.touching = true;
  out.on_p = c.on_p;
  out.on_q = c.on_q;
  if (c.distance > 1e-12) {
    out.normal = (1.0 / c.distance) * (c.on_p - c.on_q);
  } else {
    // Axes that cross: push apart along the normal of both axes.
    const geometry::Vec3 n = cross(p1 - p0, q1 - q0);
    const double size = norm(n);
    if (size > 1e-12) out.normal = (1.0 / size) * n;
  }
  return out;
}

}  // namespace icosa::sim::world
