// The estimator on the Simbody world's robot through the world's sensor models (datasheet
// noise and biases, quantisation, 5 ms latency, 1 % drop-outs): resting on every face, rolling
// with a flop gait, and with faults.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "sim/world/placement.hpp"
#include "tests/sim/world/flop_roller.hpp"
#include "tests/sim/world/world_fixtures.hpp"
#include "world_drive.hpp"

namespace icosa::components::sensing::estimation {
namespace {

using sim::world::World;

EstimatorConfig gravity_only() {
  EstimatorConfig config;
  config.use_contact_switches = false;
  return config;
}

const std::vector<sim::geometry::Vec3> kWorldBeacons{
    {-6, -6, 2}, {12, -5, 1}, {10, 10, 3}, {-5, 9, 0.5}};

EstimatorConfig with_world_beacons() {
  EstimatorConfig config;
  for (const auto& b : kWorldBeacons) config.beacons.push_back(Beacon{b});
  return config;
}

sim::world::WorldSpec resting_world(const sim::model::TensegrityModel& model, std::size_t face,
                                    double yaw) {
  sim::world::WorldSpec spec;
  const auto orientation =
      sim::world::with_yaw(sim::world::face_down_orientation(model, face), yaw);
  spec.robots.push_back(sim::world::RobotPlacement{model, {0.0, 0.0, 0.7}, orientation});
  return spec;
}

// Resting on each face, any heading: the face (from the switches, and from gravity alone), the
// orientation within the magnetometers' biases (1 uT per axis, rod by rod: up to 2.6 degrees,
// and through the fit over whole rod directions into the tilt up to 1.6), the centre within
// the sag the cables' lengths reveal.
TEST(EstimationInWorld, RestingOnEachOfTheTwentyFaces) {
  const auto model = sim::world::testing::superball(300.0);
  ASSERT_EQ(model.hull_faces.size(), 20u);
  for (std::size_t f = 0; f < model.hull_faces.size(); ++f) {
    World world(resting_world(model, f, 0.37 * static_cast<double>(f)));
    world.advance(1.5);  // dropped from 0.7 m: settled
    sim::sensors::RobotSensors sensors(model, sim::sensors::SensorSpec{}, 100 + f);
    const sim::world::RobotReading start = world.read(0);
    const InitialPose initial{start.centre_of_mass_m.x, start.centre_of_mass_m.y};
    StateEstimator switches(model, testing::mountings_of(model), EstimatorConfig{}, initial);
    StateEstimator gravity(model, testing::mountings_of(model), gravity_only(), initial);
    testing::WorldDrive drive;
    drive.seconds = 1.5;
    drive.score_from_s = 2.0;
    const auto scores = testing::drive_world(world, sensors, {&switches, &gravity}, drive);
    const int truth = world.read(0).base_face;
    ASSERT_EQ(truth, static_cast<int>(f));
    for (const auto& s : scores) {
      EXPECT_EQ(s.last.base_face, truth) << "face " << f;
      EXPECT_LT(s.tilt_max_deg, 2.0) << "face " << f;
      EXPECT_LT(s.orientation_max_deg, 3.0) << "face " << f;
      EXPECT_LT(s.position_rms_m(), 0.05) << "face " << f;
    }
    EXPECT_EQ(scores[0].last.base_face_source, BaseFaceSource::contacts);
    EXPECT_EQ(scores[1].last.base_face_source, BaseFaceSource::gravity);
  }
}

struct RollingWorld {
  sim::model::TensegrityModel model = sim::world::testing::superball_preset();
  std::map<int, std::vector<sim::world::testing::Flop>> table =
      sim::world::testing::load_flop_table(std::string(ICOSA_SOURCE_DIR) +
                                           "/tests/sim/world/fixtures/flops_superball.txt");
  World world{sim::world::testing::single_robot_world(model, 0.7)};
  sim::world::RobotReading start;
  RollingWorld() {
    world.advance(1.0);
    start = world.read(0);
  }
  InitialPose initial() const { return {start.centre_of_mass_m.x, start.centre_of_mass_m.y}; }
  testing::WorldDrive drive(double seconds) {
    testing::WorldDrive out;
    out.seconds = seconds;
    out.score_from_s = 1.5;
    out.control = sim::world::testing::flop_roller(table, model.motor.min_rest_length_m);
    return out;
  }
  double rolled() const {
    const auto end = world.read(0).centre_of_mass_m;
    return std::hypot(end.x - start.centre_of_mass_m.x, end.y - start.centre_of_mass_m.y);
  }
  double drift(const testing::WorldScore& s) const {
    return (to_eigen(s.last.position_m) - to_eigen(world.read(0).centre_of_mass_m)).norm();
  }
};

// 30 s of flop and roll (some 8 m over 20-odd faces; the robot deforms by up to 15 cm and its
// loaded end caps slide some 5 m in all): orientation within 3 degrees RMS of
// best_fit_orientation (measured 1.96), the base face tracked, odometry's drift within 15 %
// of the distance (measured 11 %: the sliding bounds it, docs/estimation.md), and with beacons
// within 0.15 m RMS (measured 0.07).
TEST(EstimationInWorld, RollingWithAFlopGait) {
  RollingWorld rolling;
  sim::sensors::SensorSpec spec;
  spec.beacons = kWorldBeacons;
  sim::sensors::RobotSensors sensors(rolling.model, spec, 7);
  const auto mounts = testing::mountings_of(rolling.model);
  StateEstimator switches(rolling.model, mounts, EstimatorConfig{}, rolling.initial());
  StateEstimator gravity(rolling.model, mounts, gravity_only(), rolling.initial());
  StateEstimator beacons(rolling.model, mounts, with_world_beacons(), rolling.initial());
  const auto scores = testing::drive_world(rolling.world, sensors, {&switches, &gravity, &beacons},
                                           rolling.drive(30.0));
  ASSERT_GT(rolling.rolled(), 5.0);
  const char* names[] = {"switches", "gravity", "beacons"};
  for (std::size_t i = 0; i < scores.size(); ++i) {
    const auto& s = scores[i];
    RecordProperty(std::string(names[i]) + "_orientation_rms_deg",
                   std::to_string(s.orientation_rms_deg()));
    RecordProperty(std::string(names[i]) + "_position_rms_m", std::to_string(s.position_rms_m()));
    RecordProperty(std::string(names[i]) + "_drift_percent",
                   std::to_string(100.0 * rolling.drift(s) / rolling.rolled()));
    RecordProperty(std::string(names[i]) + "_face_agreement", std::to_string(s.face_agreement()));
    RecordProperty(std::string(names[i]) + "_velocity_rms_m_s",
                   std::to_string(s.velocity_rms_m_s()));
    EXPECT_LT(s.orientation_rms_deg(), 3.0) << names[i];
    EXPECT_GT(s.face_agreement(), 0.9) << names[i];
  }
  EXPECT_LT(rolling.drift(scores[0]), 0.15 * rolling.rolled());
  EXPECT_LT(rolling.drift(scores[1]), 0.15 * rolling.rolled());
  EXPECT_LT(scores[2].position_rms_m(), 0.15);
  EXPECT_LT(scores[0].velocity_rms_m_s(), 0.3);  // measured 0.19: sliding and bouncing
}

// Rolling with an IMU dead, a switch stuck, 10 % of the packets dropped and a beacon lost:
// health names each, and the estimate stays within the bounds of the healthy run.
TEST(EstimationInWorld, RollingWithFaults) {
  RollingWorld rolling;
  sim::sensors::SensorSpec spec;
  spec.beacons = kWorldBeacons;
  spec.drop_probability = 0.1;
  spec.faults.push_back({0, 3, sim::sensors::SensedPart::imu, sim::sensors::FaultKind::dead, 2.0});
  // Stuck as it reads at the start: pressed, under the first face.
  const auto& first = rolling.model.hull_faces[sim::world::first_equilateral_face(rolling.model)];
  const std::uint32_t stuck = static_cast<std::uint32_t>(first.nodes[0]);
  spec.faults.push_back(
      {0, stuck, sim::sensors::SensedPart::contact, sim::sensors::FaultKind::stuck, 1.0});
  sim::sensors::RobotSensors sensors(rolling.model, spec, 9);
  StateEstimator estimator(rolling.model, testing::mountings_of(rolling.model),
                           with_world_beacons(), rolling.initial());
  testing::WorldDrive drive = rolling.drive(20.0);
  drive.tamper_ranges = [](sim::sensors::BeaconRangeSample& s) {
    if (s.time_s > 8.0) std::erase_if(s.ranges, [](const auto& r) { return r.beacon == 1; });
  };
  const auto s = testing::drive_world(rolling.world, sensors, {&estimator}, drive)[0];
  EXPECT_EQ(s.last.health[3].imu, SensorCondition::dead);
  EXPECT_EQ(s.last.health[stuck].contact, SensorCondition::stuck);
  EXPECT_EQ(s.last.silent_beacons, 1u << 1);
  for (const EndCapHealth& h : s.last.health) EXPECT_NEAR(h.missing_fraction, 0.1, 0.04);
  RecordProperty("faults_orientation_rms_deg", std::to_string(s.orientation_rms_deg()));
  RecordProperty("faults_position_rms_m", std::to_string(s.position_rms_m()));
  EXPECT_LT(s.orientation_rms_deg(), 3.0);  // measured 1.0
  EXPECT_LT(s.position_rms_m(), 0.15);
}

}  // namespace
}  // namespace icosa::components::sensing::estimation
