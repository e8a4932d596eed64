#include "vec3.h"

mat3 m3_mul(const mat3* a, const mat3* b) {
  mat3 c;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      c.m[i][j] = a->m[i][0] * b->m[0][j] + a->m[i][1] * b->m[1][j] + a->m[i][2] * b->m[2][j];
    }
  }
  return c;
}

mat3 m3_columns(vec3 x, vec3 y, vec3 z) {
  mat3 r = {{{x.x, y.x, z.x}, {x.y, y.y, z.y}, {x.z, y.z, z.z}}};
  return r;
}

mat3 m3_axis_angle(vec3 u, double angle) {
  const double c = cos(angle), s = sin(angle), k = 1.0 - c;
  mat3 r = {{{c + k * u.x * u.x, k * u.x * u.y - s * u.z, k * u.x * u.z + s * u.y},
             {k * u.y * u.x + s * u.z, c + k * u.y * u.y, k * u.y * u.z - s * u.x},
             {k * u.z * u.x - s * u.y, k * u.z * u.y + s * u.x, c + k * u.z * u.z}}};
  return r;
}

mat3 m3_between(vec3 a, vec3 b) {
  const vec3 axis = v3_cross(a, b);
  const double s = v3_norm(axis), c = v3_dot(a, b);
  if (s > 1e-12) return m3_axis_angle(v3_scale(1.0 / s, axis), atan2(s, c));
  if (c > 0.0) return m3_axis_angle(v3(1.0, 0.0, 0.0), 0.0);
  /* Opposite: a half turn about any axis across a. */
  const vec3 across = fabs(a.x) < 0.9 ? v3(1.0, 0.0, 0.0) : v3(0.0, 1.0, 0.0);
  return m3_axis_angle(v3_unit(v3_cross(a, across)), M_PI);
}

/* Shepperd's method, as sim/sensors/mounting.cpp: the largest of the four candidates keeps it
 * well conditioned; w >= 0 picks one of the two signs, always the same. */
void m3_to_quaternion(const mat3* r, double q[4]) {
  const double(*m)[3] = r->m;
  const double trace = m[0][0] + m[1][1] + m[2][2];
  double s;
  if (trace > 0.0) {
    s = 2.0 * sqrt(1.0 + trace);
    q[0] = 0.25 * s, q[1] = (m[2][1] - m[1][2]) / s, q[2] = (m[0][2] - m[2][0]) / s;
    q[3] = (m[1][0] - m[0][1]) / s;
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    s = 2.0 * sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]);
    q[0] = (m[2][1] - m[1][2]) / s, q[1] = 0.25 * s, q[2] = (m[0][1] + m[1][0]) / s;
    q[3] = (m[0][2] + m[2][0]) / s;
  } else if (m[1][1] > m[2][2]) {
    s = 2.0 * sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]);
    q[0] = (m[0][2] - m[2][0]) / s, q[1] = (m[0][1] + m[1][0]) / s, q[2] = 0.25 * s;
    q[3] = (m[1][2] + m[2][1]) / s;
  } else {
    s = 2.0 * sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]);
    q[0] = (m[1][0] - m[0][1]) / s, q[1] = (m[0][2] + m[2][0]) / s;
    q[2] = (m[1][2] + m[2][1]) / s, q[3] = 0.25 * s;
  }
  const double sign = q[0] < 0.0 ? -1.0 : 1.0;
  const double n = sign / sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int i = 0; i < 4; ++i) q[i] *= n;
}

mat3 m3_from_quaternion(const double q[4]) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  mat3 r = {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
             {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
             {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
  return r;
}
