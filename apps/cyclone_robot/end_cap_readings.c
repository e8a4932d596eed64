#include "end_cap_readings.h"

/* The world's gravity and field as icosa's estimator assumes them when it is configured from a
 * model (sim/sensors/sensor_spec.hpp's magnetic_field_ut default: ~23 uT north, ~43 uT down,
 * x taken as north; components/sensing/state_estimator_component.cpp's 9.81). */
static const double kGravity = 9.81;
static const vec3 kField = {20.0, 0.0, -44.0};

/* Per-sample white noise and resolution (LSB) of docs/sensing.md's datasheet defaults
 * (MPU-9150, AK8975, a 500 N load cell on a 24-bit ADC, a 4096-count encoder behind 33:1);
 * no bias: the robot is calibrated. Noise is not decoration: a reading repeated bit for bit
 * 25 times is a stuck sensor to the estimator (docs/estimation.md, Health), and an ideal IMU
 * at rest repeats itself. */
static const double kAccelSigma = 0.0277, kAccelLsb = 5.99e-4;
static const double kGyroSigma = 6.17e-4, kGyroLsb = 1.33e-4;
static const double kFieldSigma = 0.3, kFieldLsb = 0.3;
static const double kTensionSigma = 0.05, kTensionLsb = 6e-5;
static const double kEncoderLsb = 5.6e-7;

static uint64_t next_bits(noise_stream* s) {
  uint64_t z = (s->state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/* Uniform in (0, 1): 53 random bits, never 0 (Box-Muller takes its log). */
static double uniform(noise_stream* s) { return ((double)(next_bits(s) >> 11) + 0.5) * 0x1p-53; }

/* A standard normal draw (Box-Muller, one of the pair). */
static double gaussian(noise_stream* s) {
  const double u = uniform(s), v = uniform(s);
  return sqrt(-2.0 * log(u)) * cos(2.0 * M_PI * v);
}

/* reading = round((true + white) / lsb) * lsb, as sim/sensors' channels read. */
static double channel(double value, double sigma, double lsb, noise_stream* s) {
  return round((value + sigma * gaussian(s)) / lsb) * lsb;
}

static vec3 channel3(vec3 v, double sigma, double lsb, noise_stream* s) {
  const double x = channel(v.x, sigma, lsb, s), y = channel(v.y, sigma, lsb, s);
  return v3(x, y, channel(v.z, sigma, lsb, s));
}

imu_reading end_cap_imu(const roller_motion* motion, int n, noise_stream* noise) {
  /* The IMU is fixed to its rod and the hull is rigid: its frame in the world is the body's
   * orientation times its mounting. */
  const mat3 mounting = hull_imu_mounting(n);
  const mat3 sensor = m3_mul(&motion->orientation, &mounting);
  const vec3 force = v3_add(roller_node_acceleration(motion, n), v3(0.0, 0.0, kGravity));
  imu_reading r;
  r.specific_force_m_s2 = channel3(m3_apply_t(&sensor, force), kAccelSigma, kAccelLsb, noise);
  r.angular_rate_rad_s =
      channel3(m3_apply_t(&sensor, motion->angular_velocity_rad_s), kGyroSigma, kGyroLsb, noise);
  r.magnetic_field_ut = channel3(m3_apply_t(&sensor, kField), kFieldSigma, kFieldLsb, noise);
  return r;
}

cable_reading end_cap_cable(int m, noise_stream* noise) {
  cable_reading r;
  r.tension_n = channel(hull_rest_tension_n(m), kTensionSigma, kTensionLsb, noise);
  r.rest_length_m = channel(HULL_REST_LENGTH_M, 0.0, kEncoderLsb, noise);
  return r;
}
