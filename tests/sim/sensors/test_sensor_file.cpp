// The `sensors:` mapping of a world file: defaults, every key, errors naming their field.
#include "sim/sensors/sensor_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/world/world_file.hpp"

namespace icosa::sim::sensors {
namespace {

SensorSpec sensors_from(const std::string& text) {
  return read_sensor_spec(config::YamlField::load_string(text, "w.yaml").child("sensors"));
}

std::string error_of(const std::string& text) {
  try {
    sensors_from(text);
  } catch (const config::ConfigError& error) {
    return error.what();
  }
  return "no error";
}

TEST(SensorFile, AbsentKeysKeepTheDatasheetDefaults) {
  const SensorSpec spec = sensors_from("robots: []\n");
  EXPECT_EQ(spec.rate_hz, 100.0);
  EXPECT_EQ(spec.accelerometer.quantum, 9.80665 / 16384.0);
  EXPECT_EQ(spec.battery.capacity_wh, 70.0);
  EXPECT_TRUE(spec.beacons.empty());
  EXPECT_GT(spec.tension.white_sigma, 0.0) << "realistic defaults, not ideal ones";
}

TEST(SensorFile, ReadsEveryKey) {
  const SensorSpec spec = sensors_from(R"(sensors:
  rate_hz: 50
  latency_s: 0.01
  drop_probability: 0.2
  seed: 9
  magnetic_field_ut: [1, 2, 3]
  accelerometer: {white_sigma: 0.1, bias_sigma: 0.2, bias_drift_sigma: 0.3, quantum: 0.4}
  gyroscope: {white_sigma: 0.01}
  magnetometer: {quantum: 0}
  tension: {bias_sigma: 1.5}
  encoder: {quantum: 0.001}
  torque: {white_sigma: 0.2}
  spool_radius_m: 0.02
  contact: {threshold_n: 8}
  battery: {capacity_wh: 50, drive_efficiency: 0.5, holding_loss_w_per_n_m2: 1, idle_w: 3, rate_hz: 2}
  beacons: [[1, 2, 3], [4, 5, 6]]
  beacon_range: {white_sigma: 0.05, rate_hz: 5, max_range_m: 30}
  faults:
    - {robot: 1, end_cap: 3, sensor: motor1, kind: stuck, from_s: 2.5}
    - {robot: 0, end_cap: 11, sensor: imu, kind: dead}
)");
  EXPECT_EQ(spec.rate_hz, 50.0);
  EXPECT_EQ(spec.latency_s, 0.01);
  EXPECT_EQ(spec.drop_probability, 0.2);
  EXPECT_EQ(spec.seed, 9u);
  EXPECT_EQ(spec.magnetic_field_ut.z, 3.0);
  EXPECT_EQ(spec.accelerometer.bias_drift_sigma, 0.3);
  EXPECT_EQ(spec.accelerometer.quantum, 0.4);
  EXPECT_EQ(spec.gyroscope.white_sigma, 0.01);
  EXPECT_EQ(spec.gyroscope.quantum, kMpu9150Gyroscope.quantum) << "an absent key stays";
  EXPECT_EQ(spec.magnetometer.quantum, 0.0);
  EXPECT_EQ(spec.tension.bias_sigma, 1.5);
  EXPECT_EQ(spec.encoder.quantum, 0.001);
  EXPECT_EQ(spec.torque.white_sigma, 0.2);
  EXPECT_EQ(spec.spool_radius_m, 0.02);
  EXPECT_EQ(spec.contact.threshold_n, 8.0);
  EXPECT_EQ(spec.battery.capacity_wh, 50.0);
  EXPECT_EQ(spec.battery.drive_efficiency, 0.5);
  EXPECT_EQ(spec.battery.holding_loss_w_per_n_m2, 1.0);
  EXPECT_EQ(spec.battery.idle_w, 3.0);
  EXPECT_EQ(spec.battery.rate_hz, 2.0);
  ASSERT_EQ(spec.beacons.size(), 2u);
  EXPECT_EQ(spec.beacons[1].y, 5.0);
  EXPECT_EQ(spec.beacon_range.noise.white_sigma, 0.05);
  EXPECT_EQ(spec.beacon_range.rate_hz, 5.0);
  EXPECT_EQ(spec.beacon_range.max_range_m, 30.0);
  ASSERT_EQ(spec.faults.size(), 2u);
  EXPECT_EQ(spec.faults[0].robot, 1u);
  EXPECT_EQ(spec.faults[0].end_cap, 3u);
  EXPECT_EQ(spec.faults[0].part, SensedPart::motor1);
  EXPECT_EQ(spec.faults[0].kind, FaultKind::stuck);
  EXPECT_EQ(spec.faults[0].from_s, 2.5);
  EXPECT_EQ(spec.faults[1].part, SensedPart::imu);
  EXPECT_EQ(spec.faults[1].from_s, 0.0);
}

TEST(SensorFile, ErrorsNameTheFileLineAndField) {
  const std::string unknown = error_of("sensors:\n  rate_hz: 100\n  latncy_s: 0.1\n");
  EXPECT_NE(unknown.find("w.yaml:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("latncy_s"), std::string::npos) << unknown;
  const std::string nested = error_of("sensors:\n  gyroscope: {white_sigma: -1}\n");
  EXPECT_NE(nested.find("w.yaml:2"), std::string::npos) << nested;
  EXPECT_NE(nested.find("sensors.gyroscope.white_sigma"), std::string::npos) << nested;
  const std::string bad_key = error_of("sensors:\n  battery: {idle: 2}\n");
  EXPECT_NE(bad_key.find("idle"), std::string::npos) << bad_key;
  const std::string part =
      error_of("sensors:\n  faults:\n    - {robot: 0, end_cap: 1, sensor: lidar, kind: dead}\n");
  EXPECT_NE(part.find("w.yaml:3"), std::string::npos) << part;
  EXPECT_NE(part.find("sensor"), std::string::npos) << part;
  EXPECT_NE(part.find("lidar"), std::string::npos) << part;
  const std::string kind =
      error_of("sensors:\n  faults:\n    - {robot: 0, end_cap: 1, sensor: imu, kind: broken}\n");
  EXPECT_NE(kind.find("broken"), std::string::npos) << kind;
  const std::string missing =
      error_of("sensors:\n  faults:\n    - {robot: 0, sensor: imu, kind: dead}\n");
  EXPECT_NE(missing.find("end_cap"), std::string::npos) << missing;
  EXPECT_NE(error_of("sensors:\n  drop_probability: 1.5\n").find("drop_probability"),
            std::string::npos);
  EXPECT_NE(error_of("sensors:\n  beacons: [[1, 2]]\n").find("beacons"), std::string::npos);
  EXPECT_NE(error_of("sensors:\n  battery: {drive_efficiency: 0}\n").find("drive_efficiency"),
            std::string::npos);
}

TEST(SensorFile, AWorldFileWithSensorsLoadsForTheWorldAndTheSensors) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("icosa_sensor_file_" +
                     std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".yaml");
  std::ofstream(file) << "robots:\n  - model: superball\nsensors:\n  latency_s: 0.03\n";
  EXPECT_EQ(world::load_world(file).robots.size(), 1u) << "the world lets `sensors:` through";
  EXPECT_EQ(load_sensor_spec(file).latency_s, 0.03);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace icosa::sim::sensors
