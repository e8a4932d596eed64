#include "sim/world/body_orientation.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace icosa::sim::world {
namespace {

using Mat4 = std::array<std::array<double, 4>, 4>;

geometry::Vec3 centroid(const std::vector<geometry::Vec3>& points) {
  geometry::Vec3 c;
  for (const geometry::Vec3& p : points) {
    c.x += p.x;
    c.y += p.y;
    c.z += p.z;
  }
  const double n = static_cast<double>(points.size());
  return {c.x / n, c.y / n, c.z / n};
}

// Eigenvector of the largest eigenvalue of a symmetric 4x4 matrix, by cyclic
// Jacobi rotations (converges in a handful of sweeps at this size).
std::array<double, 4> dominant_eigenvector(Mat4 a) {
  Mat4 v{};
  for (int i = 0; i < 4; ++i) v[i][i] = 1.0;
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = 0.0;
    for (int p = 0; p < 4; ++p)
      for (int q = p + 1; q < 4; ++q) off += a[p][q] * a[p][q];
    if (off < 1e-30) break;
    for (int p = 0; p < 4; ++p) {
      for (int q = p + 1; q < 4; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t =
            (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1.0 / std::sqrt(t * t + 1.0);
        const double s = t * c;
        for (int k = 0; k < 4; ++k) {  // a <- a J (columns p, q)
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 4; ++k) {  // a <- J^T a (rows p, q)
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 4; ++k) {  // v <- v J
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  int best = 0;
  for (int i = 1; i < 4; ++i) {
    if (a[i][i] > a[best][best]) best = i;
  }
  return {v[0][best], v[1][best], v[2][best], v[3][best]};
}

}  // namespace

std::array<double, 4> best_fit_orientation(const std::vector<geometry::Vec3>& model_nodes,
                                           const std::vector<geometry::Vec3>& world_nodes) {
  if (model_nodes.size() != world_nodes.size()) {
    throw std::invalid_argument("best_fit_orientation: node counts differ");
  }
  if (model_nodes.size() < 3) return {1.0, 0.0, 0.0, 0.0};
  const geometry::Vec3 pc = centroid(model_nodes);
  const geometry::Vec3 xc = centroid(world_nodes);
  // S[a][b] = sum of (p - pc)_a (x - xc)_b
  double s[3][3] = {};
  for (std::size_t i = 0; i < model_nodes.size(); ++i) {
    const double p[3] = {model_nodes[i].x - pc.x, model_nodes[i].y - pc.y, model_nodes[i].z - pc.z};
    const double x[3] = {world_nodes[i].x - xc.x, world_nodes[i].y - xc.y, world_nodes[i].z - xc.z};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) s[a][b] += p[a] * x[b];
  }
  const double sxx = s[0][0], sxy = s[0][1], sxz = s[0][2];
  const double syx = s[1][0], syy = s[1][1], syz = s[1][2];
  const double szx = s[2][0], szy = s[2][1], szz = s[2][2];
  // Horn (1987): the unit quaternion maximising sum x . (R p) is the dominant
  // eigenvector of this symmetric matrix.
  const Mat4 n{{{sxx + syy + szz, syz - szy, szx - sxz, sxy - syx},
                {syz - szy, sxx - syy - szz, sxy + syx, szx + sxz},
                {szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy},
                {sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz}}};
  std::array<double, 4> q = dominant_eigenvector(n);
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double sign = q[0] < 0.0 ? -1.0 : 1.0;
  for (double& component : q) component *= sign / norm;
  return q;
}

}  // namespace icosa::sim::world
