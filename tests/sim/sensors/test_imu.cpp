// The IMU model against the world's motion: gravity, rotation and the field, each in the
// frame the mounting gives.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/sensors/mounting.hpp"
#include "sim/sensors/sensor_spec.hpp"
#include "tests/sim/sensors/sensor_fixtures.hpp"

namespace icosa::sim::sensors {
namespace {

using geometry::Vec3;
using testing::one_superball;
using testing::outward;

TEST(Imu, FirstSampleReadsGravityUpInTheMountingFrameTurnedByThePlacement) {
  const world::WorldSpec spec = one_superball(2.0);
  world::World world(spec);
  RobotSensors sensors(spec.robots[0].model, ideal_sensor_spec(), 1);
  sensors.measure(world, 0);
  const auto samples = sensors.take_end_caps(0.0);
  ASSERT_EQ(samples.size(), 12u);
  const auto& placement = spec.robots[0].orientation;
  for (const EndCapSample& s : samples) {
    // At time 0 every rod is where the placement turned the model: R_ground_sensor = R_place M.
    const auto frame =
        world::testing::compose(placement, imu_mounting(spec.robots[0].model, s.end_cap));
    const Vec3 expected = geometry::unrotate(frame, {0.0, 0.0, 9.81});
    EXPECT_NEAR(s.imu.specific_force_m_s2.x, expected.x, 1e-9) << "end cap " << s.end_cap;
    EXPECT_NEAR(s.imu.specific_force_m_s2.y, expected.y, 1e-9);
    EXPECT_NEAR(s.imu.specific_force_m_s2.z, expected.z, 1e-9);
    const Vec3 field = geometry::unrotate(frame, {20.0, 0.0, -44.0});
    EXPECT_NEAR(s.imu.magnetic_field_ut.x, field.x, 1e-9);
    EXPECT_NEAR(s.imu.magnetic_field_ut.z, field.z, 1e-9);
    EXPECT_TRUE(s.imu_ok);
  }
}

TEST(Imu, RestingRobotReadsPlusGUpAlongEachRod) {
  world::World world(one_superball());
  world.advance(10.0);  // the vertical ringing of a landing dies out (docs/sim.md)
  const model::TensegrityModel& model = world.spec().robots[0].model;
  RobotSensors sensors(model, ideal_sensor_spec(), 1);
  sensors.measure(world, 0);
  world.advance(0.01);
  sensors.measure(world, 0);  // the second has an acceleration: the velocity change
  const world::RobotReading reading = world.read(0);
  const auto samples = sensors.take_end_caps(world.time_s());
  ASSERT_EQ(samples.size(), 24u);
  for (std::size_t i = 12; i < 24; ++i) {
    const EndCapSample& s = samples[i];
    const Vec3 u = outward(model, reading, static_cast<int>(s.end_cap));
    EXPECT_NEAR(geometry::norm(s.imu.specific_force_m_s2), 9.81, 0.05) << "end cap " << s.end_cap;
    // x is along the rod, outward: it sees the part of +g up along the rod.
    EXPECT_NEAR(s.imu.specific_force_m_s2.x, 9.81 * u.z, 0.05) << "end cap " << s.end_cap;
    EXPECT_NEAR(s.imu.magnetic_field_ut.x, geometry::dot(Vec3{20.0, 0.0, -44.0}, u), 1e-6);
    EXPECT_NEAR(geometry::norm(s.imu.angular_rate_rad_s), 0.0, 0.01) << "at rest";
  }
}

TEST(Imu, GyroReadsTheRodsSpinInTheSensorFrame) {
  world::World world(one_superball(3.0, false));
  world::WorldState state = world.save_state();
  const Vec3 w{0.4, -1.1, 2.3};
  for (world::RodState& rod : state.robots[0].rods) {
    rod.angular_velocity_rad_s = w;  // the whole robot spinning rigidly about its centre
    rod.velocity_m_s = geometry::cross(w, rod.position_m - Vec3{0.0, 0.0, 3.0});
  }
  world.restore_state(state);
  const model::TensegrityModel& model = world.spec().robots[0].model;
  RobotSensors sensors(model, ideal_sensor_spec(), 1);
  sensors.measure(world, 0);
  const world::RobotReading reading = world.read(0);
  const Vec3 field{20.0, 0.0, -44.0};
  for (const EndCapSample& s : sensors.take_end_caps(0.0)) {
    const Vec3 rate = s.imu.angular_rate_rad_s;
    EXPECT_NEAR(geometry::norm(rate), geometry::norm(w), 1e-9);
    EXPECT_NEAR(rate.x, geometry::dot(w, outward(model, reading, static_cast<int>(s.end_cap))),
                1e-9);
    // one rotation turns rate and field: their dot product is the world's
    EXPECT_NEAR(geometry::dot(rate, s.imu.magnetic_field_ut), geometry::dot(w, field), 1e-9);
    // no gravity, first sample: no specific force
    EXPECT_NEAR(geometry::norm(s.imu.specific_force_m_s2), 0.0, 1e-12);
  }
}

// The velocity of end cap `node` from the world's rods and node positions (v_c + w x r).
Vec3 end_cap_velocity(const model::TensegrityModel& model, const std::vector<world::RodState>& rods,
                      const world::RobotReading& reading, int node) {
  for (std::size_t k = 0; k < model.rods.size(); ++k) {
    if (model.rods[k].node_a != node && model.rods[k].node_b != node) continue;
    return rods[k].velocity_m_s + geometry::cross(rods[k].angular_velocity_rad_s,
                                                  reading.nodes_m[node] - rods[k].position_m);
  }
  return {};
}

TEST(Imu, SpinningEndCapsReadTheirVelocityChangeOverThePeriod) {
  world::World world(one_superball(3.0, false));
  world::WorldState state = world.save_state();
  const Vec3 w{0.0, 0.0, 2.0};
  for (world::RodState& rod : state.robots[0].rods) {
    rod.angular_velocity_rad_s = w;
    rod.velocity_m_s = geometry::cross(w, rod.position_m - Vec3{0.0, 0.0, 3.0});
  }
  world.restore_state(state);
  const model::TensegrityModel& model = world.spec().robots[0].model;
  RobotSensors sensors(model, ideal_sensor_spec(), 1);
  sensors.measure(world, 0);
  const std::vector<world::RodState> rods_before = world.rods(0);
  const world::RobotReading before = world.read(0);
  world.advance(0.01);
  sensors.measure(world, 0);
  const std::vector<world::RodState> rods_after = world.rods(0);
  const world::RobotReading after = world.read(0);
  const auto samples = sensors.take_end_caps(1.0);
  ASSERT_EQ(samples.size(), 24u);
  for (std::size_t i = 12; i < samples.size(); ++i) {
    const int n = static_cast<int>(samples[i].end_cap);
    // no gravity: the specific force is the mean acceleration over the period
    const Vec3 a = 100.0 * (end_cap_velocity(model, rods_after, after, n) -
                            end_cap_velocity(model, rods_before, before, n));
    const Vec3 f = samples[i].imu.specific_force_m_s2;
    EXPECT_NEAR(geometry::norm(f), geometry::norm(a), 1e-6) << "end cap " << n;
    EXPECT_NEAR(f.x, geometry::dot(a, outward(model, after, n)), 1e-6) << "end cap " << n;
    // the cap swings about its rod's centre: w^2 times its distance from the spin axis there
    EXPECT_GT(geometry::norm(f), 1.0) << "end cap " << n;
  }
}

}  // namespace
}  // namespace icosa::sim::sensors
