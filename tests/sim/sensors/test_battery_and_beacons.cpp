// The battery against a hand computation, the beacon ranges against the geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/sensors/mounting.hpp"
#include "tests/sim/sensors/sensor_fixtures.hpp"

namespace icosa::sim::sensors {
namespace {

using testing::one_superball;

// P = idle + sum over the two cables of max(0, T v) / eta + k (T r)^2, written out.
double hand_power(const world::RobotReading& reading, const std::array<int, 2>& cables) {
  double p = 2.0;  // idle_w
  for (const int m : cables) {
    const world::MuscleReading& muscle = reading.muscles[static_cast<std::size_t>(m)];
    const double torque = muscle.tension_n * 0.012;
    p += (muscle.motor_power_w > 0.0 ? muscle.motor_power_w / 0.6 : 0.0) + 0.4 * torque * torque;
  }
  return p;
}

TEST(Battery, EnergyIsTheTrapezoidOfTheHandComputedDraw) {
  world::World world(one_superball());
  const model::TensegrityModel& model = world.spec().robots[0].model;
  std::vector<double> shorter(model.muscles.size(), 0.7);  // reel in: the motors work
  world.set_targets(0, shorter);
  SensorSpec spec = ideal_sensor_spec();
  RobotSensors sensors(model, spec, 1);
  const auto carried = carried_cables(model);
  std::vector<double> energy(12, 0.0), last_power(12, 0.0);
  double motor_work = 0.0;
  for (int i = 0; i <= 100; ++i) {  // 0 .. 1 s at 100 Hz: one report, at 1 s
    sensors.measure(world, 0);
    const world::RobotReading reading = world.read(0);
    for (std::size_t n = 0; n < 12; ++n) {
      const double p = hand_power(reading, carried[n]);
      if (i > 0) energy[n] += 0.5 * (last_power[n] + p) * 0.01;
      last_power[n] = p;
    }
    for (const auto& muscle : reading.muscles) motor_work += std::max(0.0, muscle.motor_power_w);
    if (i < 100) world.advance(0.01);
  }
  EXPECT_GT(motor_work * 0.01, 1.0) << "the motors did work: the test sees more than idle";
  const auto reports = sensors.take_batteries(10.0);
  ASSERT_EQ(reports.size(), 12u);
  for (const BatterySample& b : reports) {
    EXPECT_NEAR(b.energy_used_j, energy[b.end_cap], 1e-9 * energy[b.end_cap]) << b.end_cap;
    EXPECT_GT(b.energy_used_j, 2.0 * 1.0) << "more than the idle draw's second";
    EXPECT_NEAR(b.time_s, 1.0, 1e-9);
    EXPECT_NEAR(b.power_w, energy[b.end_cap] / 1.0, 1e-9 * energy[b.end_cap]);
    EXPECT_NEAR(b.state_of_charge, 1.0 - energy[b.end_cap] / (70.0 * 3600.0), 1e-12);
  }
}

TEST(Battery, ReportsAtItsRateWithTheMeanPowerOfEachPeriod) {
  world::World world(one_superball(3.0, false));  // afloat: no landing back-drives a motor
  SensorSpec spec = ideal_sensor_spec();
  spec.battery.rate_hz = 2.0;
  spec.battery.holding_loss_w_per_n_m2 = 0.0;  // the idle draw alone: a constant
  spec.battery.idle_w = 3.0;
  RobotSensors sensors(world.spec().robots[0].model, spec, 1);
  for (int i = 0; i <= 150; ++i) {
    sensors.measure(world, 0);
    world.advance(0.01);
  }
  const auto reports = sensors.take_batteries(10.0);
  ASSERT_EQ(reports.size(), 36u) << "at 0.5, 1.0 and 1.5 s, 12 end caps each";
  for (const BatterySample& b : reports) {
    EXPECT_NEAR(b.power_w, 3.0, 1e-9);
    EXPECT_NEAR(b.energy_used_j, 3.0 * b.time_s, 1e-9);
  }
}

TEST(BeaconRanges, RangeIsTheDistanceFromTheEndCapWithinReachAtTheirRate) {
  world::World world(one_superball());
  SensorSpec spec = ideal_sensor_spec();
  spec.beacons = {{4.0, -3.0, 2.0}, {1000.0, 0.0, 0.0}};  // the second beyond max_range_m
  RobotSensors sensors(world.spec().robots[0].model, spec, 1);
  int reports = 0;
  for (int i = 0; i < 100; ++i) {  // 1 s at 100 Hz: ranges at 10 Hz
    sensors.measure(world, 0);
    const world::RobotReading reading = world.read(0);
    for (const BeaconRangeSample& s : sensors.take_beacon_ranges(world.time_s())) {
      ++reports;
      ASSERT_EQ(s.ranges.size(), 1u);
      EXPECT_EQ(s.ranges[0].beacon, 0u);
      const double d = geometry::norm(spec.beacons[0] - reading.nodes_m[s.end_cap]);
      EXPECT_NEAR(s.ranges[0].range_m, d, 1e-9) << "end cap " << s.end_cap;
    }
    world.advance(0.01);
  }
  EXPECT_EQ(reports, 10 * 12);
}

TEST(BeaconRanges, NoiseHasTheDw1000Sigma) {
  world::World world(one_superball());
  SensorSpec spec = ideal_sensor_spec();
  spec.beacons = {{2.0, 0.0, 0.5}};
  spec.beacon_range.noise = SensorSpec{}.beacon_range.noise;
  spec.beacon_range.rate_hz = 1000.0;  // every step
  RobotSensors sensors(world.spec().robots[0].model, spec, 1);
  double squares = 0.0;
  int n = 0;
  for (int i = 0; i < 300; ++i) {
    sensors.measure(world, 0);
    const world::RobotReading reading = world.read(0);
    for (const BeaconRangeSample& s : sensors.take_beacon_ranges(world.time_s())) {
      const double d = geometry::norm(spec.beacons[0] - reading.nodes_m[s.end_cap]);
      const double e = s.ranges.at(0).range_m - d;
      squares += e * e, ++n;
    }
    world.step();
  }
  ASSERT_EQ(n, 3600);
  EXPECT_NEAR(std::sqrt(squares / n), 0.1, 0.1 * 0.05);
}

}  // namespace
}  // namespace icosa::sim::sensors
