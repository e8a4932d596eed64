// The end cap sample as a whole: cables, contact, latency, drop-outs, faults, determinism.
#include "sim/sensors/robot_sensors.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/sensors/mounting.hpp"
#include "tests/sim/sensors/sensor_fixtures.hpp"

namespace icosa::sim::sensors {
namespace {

using testing::one_superball;

TEST(RobotSensors, CablesReadTheWorldsTensionsRestLengthsAndTorques) {
  world::World world(one_superball());
  world.advance(0.5);
  const model::TensegrityModel& model = world.spec().robots[0].model;
  SensorSpec spec = ideal_sensor_spec();
  spec.spool_radius_m = 0.02;
  RobotSensors sensors(model, spec, 1);
  sensors.measure(world, 0);
  const world::RobotReading reading = world.read(0);
  const auto carried = carried_cables(model);
  double total = 0.0;
  for (const EndCapSample& s : sensors.take_end_caps(1.0)) {
    for (std::size_t k = 0; k < 2; ++k) {
      const CableReading& c = s.cables[k];
      ASSERT_EQ(c.muscle, carried[s.end_cap][k]);
      const world::MuscleReading& m = reading.muscles[static_cast<std::size_t>(c.muscle)];
      EXPECT_DOUBLE_EQ(c.tension_n, m.tension_n);
      EXPECT_DOUBLE_EQ(c.rest_length_m, m.rest_length_m);
      EXPECT_DOUBLE_EQ(c.motor_torque_n_m, 0.02 * m.tension_n);
      EXPECT_TRUE(c.tension_ok && c.motor_ok);
      total += c.tension_n;
    }
  }
  EXPECT_GT(total, 100.0) << "a prestressed robot: the comparison is not of zeros";
}

TEST(RobotSensors, PressureSwitchesCloseUnderTheRestingContactsAboveTheThreshold) {
  world::World world(one_superball());
  world.advance(4.0);
  const world::RobotReading reading = world.read(0);
  for (const double threshold : {5.0, 1e6}) {
    SensorSpec spec = ideal_sensor_spec();
    spec.contact.threshold_n = threshold;
    RobotSensors sensors(world.spec().robots[0].model, spec, 1);
    sensors.measure(world, 0);
    int closed = 0;
    for (const EndCapSample& s : sensors.take_end_caps(10.0)) {
      const bool expected = reading.node_in_contact[s.end_cap] &&
                            reading.node_contact_force_n[s.end_cap] >= threshold;
      EXPECT_EQ(s.contact, expected) << "end cap " << s.end_cap;
      closed += s.contact ? 1 : 0;
    }
    EXPECT_EQ(closed, threshold < 10.0 ? 3 : 0) << "a robot resting on a face";
  }
}

TEST(RobotSensors, LatencyDelaysEverySampleByExactlyItsTime) {
  world::World world(one_superball());
  SensorSpec spec = ideal_sensor_spec();
  spec.latency_s = 0.02;
  RobotSensors sensors(world.spec().robots[0].model, spec, 1);
  sensors.measure(world, 0);
  world.advance(0.01);
  sensors.measure(world, 0);
  EXPECT_TRUE(sensors.take_end_caps(0.0199).empty());
  const auto first = sensors.take_end_caps(0.02);
  ASSERT_EQ(first.size(), 12u);
  for (const auto& s : first) EXPECT_EQ(s.time_s, 0.0);
  EXPECT_TRUE(sensors.take_end_caps(0.0299).empty()) << "each once, the next not yet";
  const auto second = sensors.take_end_caps(0.03);
  ASSERT_EQ(second.size(), 12u);
  EXPECT_DOUBLE_EQ(second[0].time_s, 0.01);
}

TEST(RobotSensors, DropsPacketsAtTheirProbability) {
  world::World world(one_superball());
  SensorSpec spec = ideal_sensor_spec();
  spec.drop_probability = 0.3;
  RobotSensors sensors(world.spec().robots[0].model, spec, 1);
  for (int i = 0; i < 500; ++i) sensors.measure(world, 0);
  const double kept = static_cast<double>(sensors.take_end_caps(1.0).size()) / 6000.0;
  EXPECT_NEAR(kept, 0.7, 4.0 * std::sqrt(0.21 / 6000.0));
}

TEST(RobotSensors, TensionNoiseHasItsConfiguredSigma) {
  world::World world(one_superball());
  world.advance(0.2);
  SensorSpec spec = ideal_sensor_spec();
  spec.tension.white_sigma = 0.5;
  RobotSensors sensors(world.spec().robots[0].model, spec, 1);
  for (int i = 0; i < 400; ++i) sensors.measure(world, 0);  // the same instant, 400 times
  const world::RobotReading reading = world.read(0);
  double sum = 0.0, squares = 0.0;
  int n = 0;
  for (const EndCapSample& s : sensors.take_end_caps(1.0)) {
    for (const CableReading& c : s.cables) {
      const double e = c.tension_n - reading.muscles[static_cast<std::size_t>(c.muscle)].tension_n;
      sum += e, squares += e * e, ++n;
    }
  }
  EXPECT_NEAR(std::sqrt(squares / n), 0.5, 0.5 * 0.03);
  EXPECT_NEAR(sum / n, 0.0, 4 * 0.5 / std::sqrt(n));
}

TEST(RobotSensors, StuckChannelsRepeatTheirValueFromTheFaultOn) {
  world::World world(one_superball());
  SensorSpec spec;  // the defaults: noisy
  spec.latency_s = 0.0;
  spec.drop_probability = 0.0;
  spec.faults = {{0, 3, SensedPart::accelerometer, FaultKind::stuck, 0.045},
                 {0, 3, SensedPart::tension0, FaultKind::stuck, 0.045},
                 {1, 4, SensedPart::accelerometer, FaultKind::stuck, 0.0}};  // another robot
  RobotSensors sensors(world.spec().robots[0].model, spec, 1);
  std::vector<EndCapSample> cap3, cap4;
  for (int i = 0; i <= 20; ++i) {
    sensors.measure(world, 0);
    for (const auto& s : sensors.take_end_caps(world.time_s())) {
      if (s.end_cap == 3) cap3.push_back(s);
      if (s.end_cap == 4) cap4.push_back(s);
    }
    world.advance(0.01);
  }
  ASSERT_EQ(cap3.size(), 21u);
  EXPECT_NE(cap3[3].imu.specific_force_m_s2.x, cap3[4].imu.specific_force_m_s2.x);
  for (std::size_t i = 6; i < cap3.size(); ++i) {
    EXPECT_EQ(cap3[i].imu.specific_force_m_s2.x, cap3[5].imu.specific_force_m_s2.x);
    EXPECT_EQ(cap3[i].imu.specific_force_m_s2.z, cap3[5].imu.specific_force_m_s2.z);
    EXPECT_EQ(cap3[i].cables[0].tension_n, cap3[5].cables[0].tension_n);
    EXPECT_TRUE(cap3[i].imu_ok) << "stuck is not flagged";
  }
  int gyro_moved = 0, cable1_moved = 0, cap4_moved = 0;  // noisy: most samples differ
  for (std::size_t i = 6; i < cap3.size(); ++i) {
    gyro_moved += cap3[i].imu.angular_rate_rad_s.x != cap3[5].imu.angular_rate_rad_s.x;
    cable1_moved += cap3[i].cables[1].tension_n != cap3[5].cables[1].tension_n;
    cap4_moved += cap4[i].imu.specific_force_m_s2.x != cap4[5].imu.specific_force_m_s2.x;
  }
  EXPECT_GT(gyro_moved, 10) << "the gyro is free";
  EXPECT_GT(cable1_moved, 10) << "cable 1 is free";
  EXPECT_GT(cap4_moved, 10) << "robot 1's fault is not robot 0's";
}

TEST(RobotSensors, DeadPartsAreFlaggedAndReadZero) {
  world::World world(one_superball());
  world.advance(4.0);  // at rest: three switches closed
  SensorSpec spec = ideal_sensor_spec();
  const world::RobotReading reading = world.read(0);
  std::uint32_t touching = 0;
  while (!reading.node_in_contact[touching]) ++touching;
  spec.faults = {{0, 2, SensedPart::imu, FaultKind::dead, 0.0},
                 {0, 5, SensedPart::tension1, FaultKind::dead, 0.0},
                 {0, 6, SensedPart::motor0, FaultKind::dead, 0.0},
                 {0, touching, SensedPart::contact, FaultKind::dead, 0.0},
                 {0, 7, SensedPart::gyroscope, FaultKind::dead, 100.0}};  // not yet
  RobotSensors sensors(world.spec().robots[0].model, spec, 1);
  sensors.measure(world, 0);
  for (const EndCapSample& s : sensors.take_end_caps(10.0)) {
    const auto n = s.end_cap;
    EXPECT_EQ(s.imu_ok, n != 2) << n;
    EXPECT_EQ(geometry::norm(s.imu.specific_force_m_s2) == 0.0, n == 2) << n;
    EXPECT_EQ(geometry::norm(s.imu.angular_rate_rad_s) == 0.0 &&
                  geometry::norm(s.imu.magnetic_field_ut) == 0.0,
              n == 2)
        << n;
    EXPECT_EQ(s.cables[1].tension_ok, n != 5) << n;
    EXPECT_EQ(s.cables[1].tension_n == 0.0, n == 5) << n;
    EXPECT_TRUE(s.cables[0].tension_ok);
    EXPECT_EQ(s.cables[0].motor_ok, n != 6) << n;
    EXPECT_EQ(s.cables[0].rest_length_m == 0.0 && s.cables[0].motor_torque_n_m == 0.0, n == 6);
    EXPECT_TRUE(s.cables[1].motor_ok);
    EXPECT_EQ(s.contact_ok, n != touching) << n;
    if (n == touching) {
      EXPECT_FALSE(s.contact) << "a dead switch reads open";
    }
  }
}

bool same_sample(const EndCapSample& a, const EndCapSample& b) {
  const auto same = [](const geometry::Vec3& u, const geometry::Vec3& v) {
    return u.x == v.x && u.y == v.y && u.z == v.z;
  };
  bool cables = true;
  for (std::size_t k = 0; k < 2; ++k) {
    cables = cables && a.cables[k].tension_n == b.cables[k].tension_n &&
             a.cables[k].rest_length_m == b.cables[k].rest_length_m &&
             a.cables[k].motor_torque_n_m == b.cables[k].motor_torque_n_m;
  }
  return a.end_cap == b.end_cap && a.time_s == b.time_s &&
         same(a.imu.specific_force_m_s2, b.imu.specific_force_m_s2) &&
         same(a.imu.angular_rate_rad_s, b.imu.angular_rate_rad_s) &&
         same(a.imu.magnetic_field_ut, b.imu.magnetic_field_ut) && cables && a.contact == b.contact;
}

// Samples of the default (noisy) sensors over 0.3 s of a falling robot.
std::vector<EndCapSample> noisy_run(const SensorSpec& spec, std::uint64_t seed) {
  world::World world(one_superball());
  RobotSensors sensors(world.spec().robots[0].model, spec, seed);
  std::vector<EndCapSample> out;
  for (int i = 0; i < 30; ++i) {
    sensors.measure(world, 0);
    world.advance(0.01);
    for (auto& s : sensors.take_end_caps(world.time_s())) out.push_back(s);
  }
  return out;
}

TEST(RobotSensors, DeterministicInTheSeedAndChannelsIndependent) {
  const SensorSpec spec;
  const auto a = noisy_run(spec, 5), b = noisy_run(spec, 5), other = noisy_run(spec, 6);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 300u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(same_sample(a[i], b[i])) << i;
  int differ = 0;
  for (std::size_t i = 0; i < std::min(a.size(), other.size()); ++i) {
    differ += a[i].imu.specific_force_m_s2.x != other[i].imu.specific_force_m_s2.x ? 1 : 0;
  }
  EXPECT_GT(differ, 100) << "another seed, other draws";
  SensorSpec with_beacon = spec;
  with_beacon.beacons = {{5.0, 0.0, 1.0}};  // new channels: the old ones draw as before
  const auto c = noisy_run(with_beacon, 5);
  ASSERT_EQ(a.size(), c.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(same_sample(a[i], c[i])) << i;
}

}  // namespace
}  // namespace icosa::sim::sensors
