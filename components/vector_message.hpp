#pragma once

#include <array>

#include "icosa/msg/common.h"
#include "sim/geometry/icosahedron.hpp"

// A sim vector (or quaternion) as a message's and back: the one conversion every component
// uses.
namespace icosa::components {

inline msg::Vector3 vector_message(const sim::geometry::Vec3& v) {
  msg::Vector3 out;
  out.x(v.x);
  out.y(v.y);
  out.z(v.z);
  return out;
}

// A unit quaternion (w, x, y, z) as a message's Quaternion.
inline msg::Quaternion quaternion_message(const std::array<double, 4>& q) {
  msg::Quaternion out;
  out.w(q[0]);
  out.x(q[1]);
  out.y(q[2]);
  out.z(q[3]);
  return out;
}

inline sim::geometry::Vec3 vec_of(const msg::Vector3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace icosa::components
