#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "sim/geometry/vec3_math.hpp"
#include "sim/model/node_pair.hpp"
#include "sim/model/tensegrity_model.hpp"

namespace icosa::sim::model {
namespace {

// The same cyclic order, starting at the smallest index (so faces compare equal).
std::array<int, 3> canonical(std::array<int, 3> face) {
  while (face[0] > face[1] || face[0] > face[2]) face = {face[1], face[2], face[0]};
  return face;
}

}  // namespace

// Brute force over all node triples: with a dozen nodes this is ~200 planes
// times 12 points, and it needs no hull library. A triple is a face when every
// other node lies strictly on one side of its plane; nodes in general position
// are assumed (four coplanar hull nodes would give no face there).
std::vector<HullFace> compute_hull_faces(const TensegrityModel& model) {
  const auto& nodes = model.nodes;
  const int count = static_cast<int>(nodes.size());
  double scale = 0.0;
  for (const auto& a : nodes) {
    for (const auto& b : nodes) scale = std::max(scale, distance(a, b));
  }
  const double tolerance = 1e-9 * scale;

  std::set<std::pair<int, int>> muscles;
  for (const auto& muscle : model.muscles) muscles.insert(node_pair(muscle.node_a, muscle.node_b));

  std::vector<HullFace> faces;
  for (int i = 0; i < count; ++i) {
    for (int j = i + 1; j < count; ++j) {
      for (int k = j + 1; k < count; ++k) {
        const geometry::Vec3 normal = cross(nodes[j] - nodes[i], nodes[k] - nodes[i]);
        const double length = std::sqrt(dot(normal, normal));
        if (length <= 1e-12 * scale * scale) continue;  // collinear
        int above = 0;
        int below = 0;
        for (int m = 0; m < count; ++m) {
          if (m == i || m == j || m == k) continue;
          const double side = dot(normal, nodes[m] - nodes[i]) / length;
          if (side > tolerance) {
            ++above;
          } else if (side < -tolerance) {
            ++below;
          } else {
            above = below = 1;  // on the plane: not strictly one side
            break;
          }
        }
        if (above > 0 && below > 0) continue;
        // Outward: the right-hand normal must point away from the other nodes.
        HullFace face;
        face.nodes =
            canonical(above == 0 ? std::array<int, 3>{i, j, k} : std::array<int, 3>{i, k, j});
        for (int e = 0; e < 3; ++e) {
          face.muscle_edges +=
              static_cast<int>(muscles.count(node_pair(face.nodes[e], face.nodes[(e + 1) % 3])));
        }
        faces.push_back(face);
      }
    }
  }
  std::sort(faces.begin(), faces.end(),
            [](const HullFace& a, const HullFace& b) { return a.nodes < b.nodes; });
  return faces;
}

}  // namespace icosa::sim::model
