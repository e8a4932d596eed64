/* What the end caps' sensors read on the kinematic roller: the rigid-body truth in each IMU's
 * frame, with a datasheet's white noise and resolution (docs/sensing.md's defaults). */
#ifndef ICOSA_CYCLONE_ROBOT_END_CAP_READINGS_H
#define ICOSA_CYCLONE_ROBOT_END_CAP_READINGS_H

#include <stdint.h>

#include "roller.h"

typedef struct {
  vec3 specific_force_m_s2, angular_rate_rad_s, magnetic_field_ut;
} imu_reading;

typedef struct {
  double tension_n, rest_length_m;
} cable_reading;

/* A random stream (splitmix64: the generator icosa's sim/config/seed_mix.hpp mixes seeds with). */
typedef struct {
  uint64_t state;
} noise_stream;

/* End cap n's IMU: specific force (acceleration minus gravity, +9.81 m/s^2 up at rest),
 * the body's angular rate and the world's field, in the IMU frame, with noise. */
imu_reading end_cap_imu(const roller_motion* motion, int n, noise_stream* noise);
/* Muscle m, carried by an end cap: the rest shape's tension and the motor's rest length. */
cable_reading end_cap_cable(int m, noise_stream* noise);

#endif
