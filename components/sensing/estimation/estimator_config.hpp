#pragma once

#include <array>
#include <vector>

#include "sim/geometry/icosahedron.hpp"

// What the state estimator may use and what it assumes about the sensors (docs/estimation.md).
// The noise defaults are those of the world's sensor models (sim/sensors/sensor_spec.hpp).
namespace icosa::components::sensing::estimation {

// Standard deviations of one sample, per axis, in the sensor's units: the white noise and the
// residual bias of sim/sensors/sensor_spec.hpp's parts together (a bias differs from IMU to
// IMU, so over the twelve it behaves as noise): MPU-9150 gyro hypot(6.17e-4, 1.7e-3),
// accelerometer hypot(0.0277, 0.02), AK8975 hypot(0.3, 1.0), DW1000 ranges 0.1 m.
struct NoiseAssumptions {
  double gyro_rad_s = 0.0018;
  double accelerometer_m_s2 = 0.034;
  double magnetometer_ut = 1.05;
  double range_m = 0.1;
  // Rods turn relative to the body as the robot deforms: how far (rad, one sigma) a rod's
  // direction may sit from the rest shape's, in the fit of the body to the rods.
  double mounting_rad = 0.03;
};

// The rules that mark a sensor degraded (docs/estimation.md, "Health").
struct HealthRules {
  double silent_after_s = 0.5;       // no sample for this long: dead
  int stuck_after_samples = 25;      // bit-identical readings in a row: stuck
  double inconsistent_sigmas = 5.0;  // disagreeing with the other IMUs by more: inconsistent
  int inconsistent_after_samples = 10;
  // On a settled base, for contact_disagree_s: a switch of the base released within
  // contact_height_m of the lowest end cap while the base's other two press, or one pressed
  // in the robot's top (above contact_top_fraction of its height: no obstacle beside it
  // reaches there): stuck. Pressed beside the base (higher than contact_height_m, under the
  // top: a wall may press it) on contact_aside_faces distinct faces in a row: stuck.
  double contact_height_m = 0.08;
  double contact_top_fraction = 0.9;
  double contact_disagree_s = 1.0;
  int contact_aside_faces = 3;
  // The base counts as settled for the switch check once gravity has held its face this long
  // (longer than the base face's settle_s: a flop in progress must not mark a switch).
  double contact_settle_s = 0.3;
};

struct Beacon {
  sim::geometry::Vec3 position_m;
};

struct EstimatorConfig {
  double rate_hz = 100.0;  // the end caps' sample rate
  // Samples may arrive this late; the estimate at t fuses what was measured up to t, and
  // samples measured before t - latency_s are committed (later arrivals are dropped).
  double latency_s = 0.02;           // the radios' 5 ms, with room
  bool use_contact_switches = true;  // false: base face and contacts from gravity alone
  bool use_magnetometers = true;
  std::vector<Beacon> beacons;  // empty: odometry alone
  double gravity_m_s2 = 9.81;
  sim::geometry::Vec3 magnetic_field_ut{20.0, 0.0, -44.0};  // the world's field (north = +x)
  double ground_height_m = 0.0;                             // flat ground
  NoiseAssumptions noise;
  HealthRules health;
  // Base face from gravity: a face counts when its outward normal lies within this angle of
  // straight down, for settle_s. The shipped gait lands and leaves a face within 0.1-0.3 s, so
  // the settle is short; the tolerance is above half the dihedral's supplement (0.365 rad), so
  // a face counts from the moment the robot has tipped past the edge (docs/estimation.md).
  double face_tolerance_rad = 0.45;
  double settle_s = 0.05;
  // More than three end caps touching for this long: leaning (a flop lands on four for up to
  // 0.16 s).
  double lean_after_s = 0.5;
  // One sigma of position error per metre rolled: the simulated flop gait's end caps slide
  // some 10 % of the distance (docs/estimation.md, "Limits").
  double odometry_noise_per_m = 0.1;
  // The current shape from the rods' directions and the cables' lengths (shape_reconstruction.hpp),
  // held to the rest shape with this sigma (m); false: the rest shape, turned.
  bool reconstruct_shape = true;
  double shape_prior_m = 0.01;
};

// Where the robot starts: its centre's horizontal position and, when known, its orientation
// (w, x, y, z; otherwise the first samples determine it, and yaw comes from the magnetometers).
struct InitialPose {
  double x_m = 0.0;
  double y_m = 0.0;
  bool orientation_known = false;
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};
};

}  // namespace icosa::components::sensing::estimation
