/* The `superball` model's tables, as icosa loads them. Printed once from the project's own code
 * (a throw-away program against build/lib: sim::world::load_model_by_name("superball") for the
 * nodes, muscles and hull faces, sim::sensors::carried_cables for the carried cables, and
 * sim::sensors::imu_mounting, compared with hull_imu_mounting below) and checked against
 * config/robots/superball.yaml. If that model changes, these must change with it: the
 * estimator (components/sensing/estimation/hull_geometry.cpp) builds its hull from the model,
 * and the end caps' readings only mean something in the model's geometry. */
#include "superball_hull.h"

/* config/robots/superball.yaml's nodes: the symmetric icosahedron for 1.5 m struts
 * (a = 0.75, b = 0.375), every muscle 0.9186 m long. The rods' midpoints sum to zero, so the
 * centre of mass is the origin. */
const double hull_node_m[HULL_NODES][3] = {
    {-0.75, 0.0, 0.375}, {0.75, 0.0, 0.375}, {-0.75, 0.0, -0.375}, {0.75, 0.0, -0.375},
    {0.375, -0.75, 0.0}, {0.375, 0.75, 0.0}, {-0.375, -0.75, 0.0}, {-0.375, 0.75, 0.0},
    {0.0, 0.375, -0.75}, {0.0, 0.375, 0.75}, {0.0, -0.375, -0.75}, {0.0, -0.375, 0.75},
};

/* Muscles m0-m23, their two nodes (config/robots/superball.yaml). */
const int hull_muscle[HULL_MUSCLES][2] = {
    {0, 6},  {0, 7},  {0, 9}, {0, 11}, {1, 4},  {1, 5},  {1, 9}, {1, 11},
    {2, 6},  {2, 7},  {2, 8}, {2, 10}, {3, 4},  {3, 5},  {3, 8}, {3, 10},
    {4, 10}, {4, 11}, {5, 8}, {5, 9},  {6, 10}, {6, 11}, {7, 8}, {7, 9},
};

/* sim::sensors::carried_cables(superball): the two muscles whose transducers and motor each
 * end cap carries (an Euler circuit of the cable graph; cable[0] the lower-numbered). */
const int hull_carried[HULL_NODES][2] = {
    {0, 2},  {4, 7},  {9, 10},  {13, 15}, {12, 16}, {5, 19},
    {8, 21}, {1, 22}, {14, 18}, {6, 23},  {11, 20}, {3, 17},
};

/* The model's hull_faces, in the loader's order (sim/model/hull_faces.cpp): the index is
 * ground_truth's and robot_state's base_face. Faces 1, 3, 7, 9, 10, 12, 13 and 14 are the
 * equilateral ones (three muscles), the others isosceles (two muscles and a 0.75 m gap). */
const int hull_face[HULL_FACES][3] = {
    {0, 2, 6}, {0, 6, 11}, {0, 7, 2},  {0, 9, 7},  {0, 11, 9}, {1, 3, 5},  {1, 4, 3},
    {1, 5, 9}, {1, 9, 11}, {1, 11, 4}, {2, 7, 8},  {2, 8, 10}, {2, 10, 6}, {3, 4, 10},
    {3, 8, 5}, {3, 10, 8}, {4, 6, 10}, {4, 11, 6}, {5, 7, 9},  {5, 8, 7},
};

vec3 hull_node(int n) { return v3(hull_node_m[n][0], hull_node_m[n][1], hull_node_m[n][2]); }

int hull_rod_partner(int n) { return n ^ 1; }

/* sim/sensors/mounting.cpp: x along the rod, outward (from the rod's other node to this one);
 * y = x cross a, normalised, with a the model axis least parallel to the rod (the first of
 * equals); z = x cross y. The world's IMU turns with its rod (R_ground_rod R_model_rod^T
 * imu_mounting); on a rigid hull that is the body's orientation times this. */
mat3 hull_imu_mounting(int n) {
  const vec3 x = v3_unit(v3_sub(hull_node(n), hull_node(hull_rod_partner(n))));
  const double ax[3] = {fabs(x.x), fabs(x.y), fabs(x.z)};
  int least = 0;
  for (int i = 1; i < 3; ++i) {
    if (ax[i] < ax[least]) least = i;
  }
  const vec3 a = v3(least == 0, least == 1, least == 2);
  const vec3 y = v3_unit(v3_cross(x, a));
  return m3_columns(x, y, v3_cross(x, y));
}

vec3 hull_face_normal(int f) {
  const vec3 a = hull_node(hull_face[f][0]), b = hull_node(hull_face[f][1]);
  const vec3 c = hull_node(hull_face[f][2]);
  const vec3 normal = v3_unit(v3_cross(v3_sub(b, a), v3_sub(c, a)));
  /* Outward: away from the centre, as hull_geometry.cpp decides it. */
  return v3_dot(normal, v3_add(v3_add(a, b), c)) < 0.0 ? v3_scale(-1.0, normal) : normal;
}

static int face_has(int f, int node) {
  return hull_face[f][0] == node || hull_face[f][1] == node || hull_face[f][2] == node;
}

int hull_neighbour(int f, int a, int b) {
  for (int g = 0; g < HULL_FACES; ++g) {
    if (g != f && face_has(g, a) && face_has(g, b)) return g;
  }
  return -1;
}

double hull_rest_tension_n(int m) {
  const double length = v3_norm(v3_sub(hull_node(hull_muscle[m][0]), hull_node(hull_muscle[m][1])));
  return HULL_STIFFNESS_N_M * (length - HULL_REST_LENGTH_M);
}
