#pragma once

#include "icosa/msg/common.h"
#include "sim/geometry/icosahedron.hpp"

// A sim vector as a message's Vector3 and back: the one conversion every component uses.
namespace icosa::components {

inline msg::Vector3 vector_message(const sim::geometry::Vec3& v) {
  msg::Vector3 out;
  out.x(v.x);
  out.y(v.y);
  out.z(v.z);
  return out;
}

inline sim::geometry::Vec3 vec_of(const msg::Vector3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace icosa::components
