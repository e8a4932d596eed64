/* The rigid SUPERball hull the Cyclone robot rolls: the `superball` model at its rest shape
 * (config/robots/superball.yaml), as icosa's estimator sees it. Tables and where they come
 * from: superball_hull.c. */
#ifndef ICOSA_CYCLONE_ROBOT_SUPERBALL_HULL_H
#define ICOSA_CYCLONE_ROBOT_SUPERBALL_HULL_H

#include "vec3.h"

enum { HULL_NODES = 12, HULL_RODS = 6, HULL_MUSCLES = 24, HULL_FACES = 20 };

/* The model's constants (config/robots/superball.yaml). */
#define HULL_ROD_MASS_KG 3.0
#define HULL_END_CAP_RADIUS_M 0.0175 /* rod radius: the end caps' contact spheres */
#define HULL_STIFFNESS_N_M 3000.0
#define HULL_REST_LENGTH_M 0.9

extern const double hull_node_m[HULL_NODES][3];
extern const int hull_muscle[HULL_MUSCLES][2];
extern const int hull_carried[HULL_NODES][2];
extern const int hull_face[HULL_FACES][3];

/* Node n in the model frame, from the centre of mass (the model's origin). */
vec3 hull_node(int n);
/* The other end of node n's rod (rod r joins nodes 2r and 2r + 1). */
int hull_rod_partner(int n);
/* End cap n's IMU frame in the model frame: sim::sensors::imu_mounting's rule. */
mat3 hull_imu_mounting(int n);
/* Face f's outward unit normal in the model frame (as the estimator's hull_geometry.cpp). */
vec3 hull_face_normal(int f);
/* The face other than f that has the edge (a, b); -1 when none has. */
int hull_neighbour(int f, int a, int b);
/* Muscle m's tension at the rest shape: k (l - rest length), 55.7 N. */
double hull_rest_tension_n(int m);

#endif
