#include "roller.h"

#include <string.h>

/* The share of a step spent resting on the base face, all three switches pressed: the shipped
 * gait holds a face 0.1-0.3 s (docs/estimation.md); at 1 m/s this rests about 0.12 s. */
static const double kRestFraction = 0.25;

static const vec3 kUp = {0.0, 0.0, 1.0};

static vec3 node_in_world(const mat3* orientation, vec3 centre, int n) {
  return v3_add(m3_apply(orientation, hull_node(n)), centre);
}

static vec3 horizontal(vec3 v) { return v3(v.x, v.y, 0.0); }

/* Rounding over hundreds of flops must not tilt or sink the body: the orientation is made a
 * rotation again and the base face's end caps put back on the ground. */
static void settle(roller* r) {
  double q[4];
  m3_to_quaternion(&r->orientation, q);
  r->orientation = m3_from_quaternion(q);
  double lowest = 1e300;
  for (int k = 0; k < 3; ++k) {
    const vec3 p = node_in_world(&r->orientation, r->centre_m, hull_face[r->face][k]);
    if (p.z < lowest) lowest = p.z;
  }
  r->centre_m.z += HULL_END_CAP_RADIUS_M - lowest;
}

void roller_init(roller* r, double x, double y) {
  memset(r, 0, sizeof *r);
  r->face = 1;
  r->orientation = m3_between(hull_face_normal(r->face), v3(0.0, 0.0, -1.0));
  r->centre_m = v3(x, y, 0.0);
  settle(r); /* lifts the centre until the face's three end caps touch the ground */
}

/* Edge k of the base face (nodes a, b, the third c) and its outward direction on the ground:
 * across the edge, away from the third end cap. */
static vec3 edge_outward(const roller* r, int k, int* a, int* b) {
  const int* f = hull_face[r->face];
  *a = f[k];
  *b = f[(k + 1) % 3];
  const vec3 pa = node_in_world(&r->orientation, r->centre_m, *a);
  const vec3 pb = node_in_world(&r->orientation, r->centre_m, *b);
  const vec3 pc = node_in_world(&r->orientation, r->centre_m, f[(k + 2) % 3]);
  const vec3 along = v3_unit(horizontal(v3_sub(pb, pa)));
  const vec3 away = horizontal(v3_sub(pa, pc));
  return v3_unit(v3_sub(away, v3_scale(v3_dot(away, along), along)));
}

/* The edge whose outward direction points most nearly at the goal. */
static vec3 best_edge(const roller* r, vec3 to_goal, int* a, int* b) {
  vec3 best = v3(0.0, 0.0, 0.0);
  double score = -2.0;
  for (int k = 0; k < 3; ++k) {
    int ka, kb;
    const vec3 out = edge_outward(r, k, &ka, &kb);
    if (v3_dot(out, to_goal) > score) {
      score = v3_dot(out, to_goal), best = out, *a = ka, *b = kb;
    }
  }
  return best;
}

/* Plans the flop over the best edge, starting at start_s; 0 when no flop brings the centre
 * closer to the goal (it would rock back and forth about the goal). */
static int start_step(roller* r, vec3 goal, double speed, double start_s) {
  const vec3 to_goal = horizontal(v3_sub(goal, r->centre_m));
  int a = 0, b = 0;
  const vec3 out = best_edge(r, v3_unit(to_goal), &a, &b);
  const int landing = hull_neighbour(r->face, a, b);
  if (landing < 0) return 0;
  const vec3 pivot = node_in_world(&r->orientation, r->centre_m, a);
  /* A positive turn about z x out lifts the body over the edge toward out; it lands once the
   * neighbour's outward normal points down: the angle between the two faces' normals. */
  const vec3 axis = v3_unit(v3_cross(kUp, out));
  const double angle =
      acos(fmin(1.0, v3_dot(hull_face_normal(r->face), hull_face_normal(landing))));
  const mat3 turn = m3_axis_angle(axis, angle);
  const vec3 landed = v3_add(pivot, m3_apply(&turn, v3_sub(r->centre_m, pivot)));
  const double travel = v3_norm(horizontal(v3_sub(landed, r->centre_m)));
  if (v3_norm(horizontal(v3_sub(goal, landed))) >= v3_norm(to_goal) || !(travel > 0.0)) return 0;
  const double duration = travel / speed;
  r->stepping = 1;
  r->start_s = start_s;
  r->tip_s = start_s + kRestFraction * duration;
  r->land_s = start_s + duration;
  r->hinge[0] = a, r->hinge[1] = b, r->landing_face = landing;
  r->pivot_m = pivot, r->axis = axis, r->angle_rad = angle;
  return 1;
}

/* The step has landed: the body rests on the landing face from land_s. */
static void land(roller* r) {
  const mat3 turn = m3_axis_angle(r->axis, r->angle_rad);
  r->orientation = m3_mul(&turn, &r->orientation);
  r->centre_m = v3_add(r->pivot_m, m3_apply(&turn, v3_sub(r->centre_m, r->pivot_m)));
  r->face = r->landing_face;
  r->stepping = 0;
  r->rest_since_s = r->land_s;
  ++r->flops;
  settle(r);
}

void roller_update(roller* r, double goal_x, double goal_y, double tolerance_m, double speed,
                   double t_s) {
  const vec3 goal = v3(goal_x, goal_y, 0.0);
  /* A few steps at most: more only after a stall of the mission's clock. */
  for (int guard = 0; guard < 1000; ++guard) {
    if (r->stepping) {
      if (t_s < r->land_s) return;
      land(r);
      continue;
    }
    const int far = v3_norm(horizontal(v3_sub(goal, r->centre_m))) > tolerance_m;
    /* Straight on from the last landing keeps the average speed; after a halt, from now. */
    const double start_s = r->rolling ? r->rest_since_s : t_s;
    r->rolling = far && start_step(r, goal, speed, start_s);
    if (!r->rolling) return;
  }
}

/* The minimum-jerk profile 10u^3 - 15u^4 + 6u^5 and its first two derivatives. */
static void profile(double u, double s[3]) {
  s[0] = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
  s[1] = 30.0 * u * u * (1.0 - u) * (1.0 - u);
  s[2] = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u);
}

static void resting(const roller* r, roller_motion* out) {
  out->orientation = r->orientation;
  out->centre_m = r->centre_m;
  out->pivot_m = r->centre_m;
  out->base_face = r->face;
  for (int k = 0; k < 3; ++k) out->in_contact[hull_face[r->face][k]] = 1;
  out->contacts = 3;
}

void roller_at(const roller* r, double t_s, roller_motion* out) {
  memset(out, 0, sizeof *out);
  if (!r->stepping || t_s <= r->tip_s) {
    resting(r, out);
    return;
  }
  const double span = r->land_s - r->tip_s;
  const double u = fmin(1.0, (t_s - r->tip_s) / span);
  double s[3];
  profile(u, s);
  const mat3 turn = m3_axis_angle(r->axis, r->angle_rad * s[0]);
  out->orientation = m3_mul(&turn, &r->orientation);
  out->centre_m = v3_add(r->pivot_m, m3_apply(&turn, v3_sub(r->centre_m, r->pivot_m)));
  out->angular_velocity_rad_s = v3_scale(r->angle_rad * s[1] / span, r->axis);
  out->angular_acceleration_rad_s2 = v3_scale(r->angle_rad * s[2] / (span * span), r->axis);
  out->velocity_m_s = v3_cross(out->angular_velocity_rad_s, v3_sub(out->centre_m, r->pivot_m));
  out->pivot_m = r->pivot_m;
  out->base_face = -1;
  out->in_contact[r->hinge[0]] = out->in_contact[r->hinge[1]] = 1;
  out->contacts = 2;
}

vec3 roller_node_position(const roller_motion* motion, int n) {
  return node_in_world(&motion->orientation, motion->centre_m, n);
}

/* A point of a body turning about a fixed axis: alpha x r + w x (w x r), r from the axis. */
vec3 roller_node_acceleration(const roller_motion* motion, int n) {
  const vec3 arm = v3_sub(roller_node_position(motion, n), motion->pivot_m);
  const vec3 w = motion->angular_velocity_rad_s;
  return v3_add(v3_cross(motion->angular_acceleration_rad_s2, arm), v3_cross(w, v3_cross(w, arm)));
}
