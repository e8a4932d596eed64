/* A kinematic rolling icosahedron: the rigid SUPERball hull (superball_hull.h) rests on a face,
 * three end caps on flat ground (z = 0), and rolls toward a goal by flops. Each flop is one
 * step: a rest on the base face (a quarter of the step), then a rotation of the whole body
 * about the edge of the base triangle whose outward direction points most nearly at the
 * goal, until the neighbouring face over that edge lands. The hinge's two end caps stay put
 * (they roll without slipping, as the estimator's odometry assumes); the rotation follows a
 * minimum-jerk profile, so the angular rate and acceleration start and end at zero. A step
 * lasts the centre's horizontal travel over `speed`: the average speed is `speed`. */
#ifndef ICOSA_CYCLONE_ROBOT_ROLLER_H
#define ICOSA_CYCLONE_ROBOT_ROLLER_H

#include "superball_hull.h"

typedef struct {
  /* The body at rest, or at the start of the step in progress: the model frame's orientation
   * in the world and the centre of mass. */
  mat3 orientation;
  vec3 centre_m;
  int face; /* the base face */
  /* The step in progress (stepping): rest until tip_s, rotate until land_s. */
  int stepping;
  double start_s, tip_s, land_s;
  int hinge[2], landing_face;
  vec3 pivot_m, axis;
  double angle_rad;
  double rest_since_s; /* when the last step landed */
  int rolling;         /* the last step's landing goes straight on into the next */
  long flops;
} roller;

/* The body and its motion at one instant. */
typedef struct {
  mat3 orientation;
  vec3 centre_m, velocity_m_s;
  vec3 angular_velocity_rad_s, angular_acceleration_rad_s2; /* world frame */
  vec3 pivot_m;  /* a point of the rotation axis (where the accelerations are about) */
  int base_face; /* -1 while tipping */
  int in_contact[HULL_NODES];
  int contacts;
} roller_motion;

/* At rest on face 1 (an equilateral one) with its centre above (x, y). */
void roller_init(roller* r, double x, double y);
/* Moves on to time t_s: finishes the steps that have landed by then and starts the next ones
 * toward the goal, unless the centre is within tolerance_m of it or no flop brings it closer. */
void roller_update(roller* r, double goal_x, double goal_y, double tolerance_m, double speed,
                   double t_s);
/* Where the body is and how it moves at t_s (after roller_update to t_s). */
void roller_at(const roller* r, double t_s, roller_motion* out);
/* Node n in the world, and its acceleration (m/s^2), at that instant. */
vec3 roller_node_position(const roller_motion* motion, int n);
vec3 roller_node_acceleration(const roller_motion* motion, int n);

#endif
