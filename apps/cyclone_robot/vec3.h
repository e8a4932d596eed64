/* Small vector and rotation arithmetic for the Cyclone robot's rigid-body kinematics. */
#ifndef ICOSA_CYCLONE_ROBOT_VEC3_H
#define ICOSA_CYCLONE_ROBOT_VEC3_H

#include <math.h>

typedef struct {
  double x, y, z;
} vec3;

/* A rotation matrix: m[row][column]; its columns are the turned frame's axes. */
typedef struct {
  double m[3][3];
} mat3;

static inline vec3 v3(double x, double y, double z) {
  vec3 v = {x, y, z};
  return v;
}
static inline vec3 v3_add(vec3 a, vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline vec3 v3_sub(vec3 a, vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline vec3 v3_scale(double s, vec3 a) { return v3(s * a.x, s * a.y, s * a.z); }
static inline double v3_dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline double v3_norm(vec3 a) { return sqrt(v3_dot(a, a)); }
static inline vec3 v3_unit(vec3 a) { return v3_scale(1.0 / v3_norm(a), a); }
static inline vec3 v3_cross(vec3 a, vec3 b) {
  return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

/* M v, and M^T v (a world vector in the frame M). */
static inline vec3 m3_apply(const mat3* r, vec3 v) {
  return v3(r->m[0][0] * v.x + r->m[0][1] * v.y + r->m[0][2] * v.z,
            r->m[1][0] * v.x + r->m[1][1] * v.y + r->m[1][2] * v.z,
            r->m[2][0] * v.x + r->m[2][1] * v.y + r->m[2][2] * v.z);
}
static inline vec3 m3_apply_t(const mat3* r, vec3 v) {
  return v3(r->m[0][0] * v.x + r->m[1][0] * v.y + r->m[2][0] * v.z,
            r->m[0][1] * v.x + r->m[1][1] * v.y + r->m[2][1] * v.z,
            r->m[0][2] * v.x + r->m[1][2] * v.y + r->m[2][2] * v.z);
}

/* a b: turn by b, then by a. */
mat3 m3_mul(const mat3* a, const mat3* b);
mat3 m3_columns(vec3 x, vec3 y, vec3 z);
/* The rotation by angle (rad) about the unit axis u (Rodrigues). */
mat3 m3_axis_angle(vec3 u, double angle);
/* The shortest rotation that turns unit a onto unit b. */
mat3 m3_between(vec3 a, vec3 b);
/* Unit quaternion (w, x, y, z), w >= 0, and back. */
void m3_to_quaternion(const mat3* r, double q[4]);
mat3 m3_from_quaternion(const double q[4]);

#endif
