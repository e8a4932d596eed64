#include <gtest/gtest.h>

#include <random>

#include "components/sensing/estimation/state_estimator.hpp"
#include "estimation_run.hpp"
#include "roll_script.hpp"

namespace icosa::components::sensing::estimation {
namespace {

sim::model::TensegrityModel model_for_health() {
  return sim::model::load_model_preset("superball");
}
const std::vector<Eigen::Vector3d> kHealthBeacons{{-5, -5, 2}, {8, -4, 0.5}, {6, 9, 3}, {-4, 7, 1}};

struct Rolling {
  sim::model::TensegrityModel model = model_for_health();
  HullGeometry hull{model};
  testing::RollScript script =
      testing::roll_script(hull, 1, 0.3, model.rods[0].radius_m, 4, Eigen::Vector3d::UnitX());
  double duration() const { return script.flops.back().end_s + 1.0; }
};

testing::RunResult run_rolling(const Rolling& rolling, EstimatorConfig config,
                               testing::RunOptions options) {
  testing::SyntheticRobot robot(rolling.model, rolling.script.trajectory(), 21);
  StateEstimator estimator(rolling.model, robot.mountings(), config);
  options.duration_s = rolling.duration();
  return testing::run_estimation(estimator, robot, options);
}

double final_position_error(const Rolling& rolling, const testing::RunResult& result) {
  return (to_eigen(result.last.position_m) - rolling.script.at(rolling.duration()).centre).norm();
}

TEST(EstimatorHealth, AllWellReportsNothing) {
  const Rolling rolling;
  const auto result = run_rolling(rolling, EstimatorConfig{}, {});
  for (const EndCapHealth& h : result.last.health) {
    EXPECT_EQ(h.imu, SensorCondition::ok);
    EXPECT_EQ(h.contact, SensorCondition::ok);
    EXPECT_EQ(h.tension[0], SensorCondition::ok);
    EXPECT_EQ(h.missing_fraction, 0.0);
  }
}

TEST(EstimatorHealth, ADeadImuIsNamedAndIgnored) {
  const Rolling rolling;
  testing::RunOptions options;
  options.tamper = [](sim::sensors::EndCapSample& s) {
    if (s.end_cap == 4 && s.time_s >= 1.0) {
      s.imu_ok = false;
      s.imu = {};  // the firmware reads 0
    }
    return true;
  };
  const auto result = run_rolling(rolling, EstimatorConfig{}, options);
  EXPECT_EQ(result.last.health[4].imu, SensorCondition::dead);
  EXPECT_EQ(result.last.health[5].imu, SensorCondition::ok);
  EXPECT_LT(result.orientation_rms_deg, 1.5);
  EXPECT_LT(final_position_error(rolling, result), 0.05);
}

TEST(EstimatorHealth, ASilentEndCapIsDeadAndMissing) {
  const Rolling rolling;
  testing::RunOptions options;
  options.tamper = [](sim::sensors::EndCapSample& s) {
    return !(s.end_cap == 9 && s.time_s >= 2.0);
  };
  const auto result = run_rolling(rolling, EstimatorConfig{}, options);
  const EndCapHealth& h = result.last.health[9];
  EXPECT_EQ(h.imu, SensorCondition::dead);
  EXPECT_EQ(h.contact, SensorCondition::dead);
  EXPECT_NEAR(h.missing_fraction, 1.0 - 2.0 / rolling.duration(), 0.02);
  EXPECT_LT(result.orientation_rms_deg, 1.5);
}

TEST(EstimatorHealth, AStuckImuIsNamed) {
  const Rolling rolling;
  testing::RunOptions options;
  auto held = std::make_shared<sim::sensors::ImuReading>();
  options.tamper = [held](sim::sensors::EndCapSample& s) {
    if (s.end_cap == 2 && s.time_s == 1.0) *held = s.imu;
    if (s.end_cap == 2 && s.time_s > 1.0) s.imu.angular_rate_rad_s = held->angular_rate_rad_s;
    return true;
  };
  const auto result = run_rolling(rolling, EstimatorConfig{}, options);
  EXPECT_EQ(result.last.health[2].imu, SensorCondition::stuck);
  EXPECT_LT(result.orientation_rms_deg, 1.5);
}

// An IMU whose frame is 25 degrees off its mounting (knocked loose): inconsistent.
TEST(EstimatorHealth, AnImuThatDisagreesIsInconsistent) {
  const Rolling rolling;
  testing::RunOptions options;
  const Eigen::Quaterniond knock(
      Eigen::AngleAxisd(0.45, Eigen::Vector3d(0.2, 1.0, -0.4).normalized()));
  options.tamper = [knock](sim::sensors::EndCapSample& s) {
    if (s.end_cap != 7) return true;
    s.imu.specific_force_m_s2 = to_vec3(knock * to_eigen(s.imu.specific_force_m_s2));
    s.imu.angular_rate_rad_s = to_vec3(knock * to_eigen(s.imu.angular_rate_rad_s));
    s.imu.magnetic_field_ut = to_vec3(knock * to_eigen(s.imu.magnetic_field_ut));
    return true;
  };
  const auto result = run_rolling(rolling, EstimatorConfig{}, options);
  EXPECT_EQ(result.last.health[7].imu, SensorCondition::inconsistent);
  for (std::size_t n = 0; n < 12; ++n) {
    if (n != 7) {
      EXPECT_EQ(result.last.health[n].imu, SensorCondition::ok) << n;
    }
  }
  EXPECT_LT(result.orientation_rms_deg, 2.0);
}

// A rod that vibrates (the world's stiff cables ring): its ends' specific forces swing 2 m/s^2
// apart at 23 Hz, aliased by the 100 Hz samples. Both IMUs are good: neither is inconsistent.
TEST(EstimatorHealth, ARingingRodIsNotAnInconsistentImu) {
  const Rolling rolling;
  ASSERT_EQ(rolling.hull.rod_of_node(6), rolling.hull.rod_of_node(7));
  testing::RunOptions options;
  options.tamper = [](sim::sensors::EndCapSample& s) {
    if (s.end_cap != 7 && s.end_cap != 6) return true;
    const double swing = 2.0 * std::sin(2.0 * M_PI * 23.0 * s.time_s);
    s.imu.specific_force_m_s2.y += s.end_cap == 7 ? swing : -swing;
    return true;
  };
  const auto result = run_rolling(rolling, EstimatorConfig{}, options);
  for (const RobotEstimate& e : result.estimates) {
    ASSERT_NE(e.health[6].imu, SensorCondition::inconsistent) << e.time_s;
    ASSERT_NE(e.health[7].imu, SensorCondition::inconsistent) << e.time_s;
  }
}

// A switch stuck pressed (never under the robot after the first face) and one stuck released:
// named, and left out (the others and gravity's face say which end caps touch).
TEST(EstimatorHealth, StuckSwitchesAreNamedAndLeftOut) {
  const Rolling rolling;
  for (bool pressed : {true, false}) {
    // A node of the first base face for the released case; one far above it for the pressed.
    const auto& base = rolling.hull.face_nodes(rolling.script.flops.front().from_face);
    std::uint32_t victim = base[0];
    if (pressed) {
      for (std::uint32_t n = 0; n < 12; ++n) {
        if (std::count(base.begin(), base.end(), static_cast<int>(n)) == 0) victim = n;
      }
    }
    testing::RunOptions options;
    options.tamper = [victim, pressed](sim::sensors::EndCapSample& s) {
      if (s.end_cap == victim) s.contact = pressed;
      return true;
    };
    const auto result = run_rolling(rolling, EstimatorConfig{}, options);
    EXPECT_EQ(result.last.health[victim].contact, SensorCondition::stuck) << "pressed " << pressed;
    EXPECT_EQ(result.last.base_face, rolling.script.flops.back().to_face);
    EXPECT_EQ(result.last.base_face_source, BaseFaceSource::contacts);
    const auto& last = rolling.hull.face_nodes(rolling.script.flops.back().to_face);
    EXPECT_EQ(result.last.node_in_contact[victim],
              std::count(last.begin(), last.end(), static_cast<int>(victim)) > 0);
    EXPECT_LT(final_position_error(rolling, result), 0.05);
  }
}

// Resting against a wall: a switch pressed beside the base is the wall, not a fault, however
// long it lasts; one pressed in the robot's top, where nothing beside it reaches, is stuck.
TEST(EstimatorHealth, ASwitchPressedBesideTheBaseIsAnObstacleNotAFault) {
  const Rolling rolling;
  testing::RollScript resting;
  resting.start =
      testing::resting_pose(rolling.hull, 1, 0.3, 0.0, 0.0, rolling.model.rods[0].radius_m);
  const auto levers = testing::rigid_levers(rolling.hull, resting.start.orientation);
  double lowest = 1e9, highest = -1e9;
  for (const auto& lever : levers) {
    lowest = std::min(lowest, lever.z());
    highest = std::max(highest, lever.z());
  }
  std::uint32_t beside = 12, top = 12;
  for (std::uint32_t n = 0; n < 12; ++n) {
    const double height = (levers[n].z() - lowest) / (highest - lowest);
    if (height > 0.2 && height < 0.5) beside = n;
    if (height > 0.9) top = n;
  }
  ASSERT_LT(beside, 12u);
  ASSERT_LT(top, 12u);
  for (const std::uint32_t victim : {beside, top}) {
    testing::SyntheticRobot robot(rolling.model, resting.trajectory(), 21);
    StateEstimator estimator(rolling.model, robot.mountings(), EstimatorConfig{});
    testing::RunOptions options;
    options.duration_s = 10.0;
    options.tamper = [victim](sim::sensors::EndCapSample& s) {
      if (s.end_cap == victim) s.contact = true;
      return true;
    };
    const auto result = testing::run_estimation(estimator, robot, options);
    EXPECT_EQ(result.last.health[victim].contact,
              victim == top ? SensorCondition::stuck : SensorCondition::ok)
        << "end cap " << victim;
    EXPECT_EQ(result.last.base_face, 1);
  }
}

TEST(EstimatorHealth, TenPercentDroppedIsCountedAndAbsorbed) {
  const Rolling rolling;
  testing::RunOptions options;
  auto random = std::make_shared<std::mt19937>(8);
  options.tamper = [random](sim::sensors::EndCapSample&) {
    return std::uniform_real_distribution<double>(0.0, 1.0)(*random) >= 0.1;
  };
  const auto result = run_rolling(rolling, EstimatorConfig{}, options);
  for (const EndCapHealth& h : result.last.health) {
    EXPECT_NEAR(h.missing_fraction, 0.1, 0.03);
    EXPECT_EQ(h.imu, SensorCondition::ok);
  }
  EXPECT_LT(result.orientation_rms_deg, 1.0);
  EXPECT_LT(final_position_error(rolling, result), 0.05);
}

TEST(EstimatorHealth, ALostBeaconIsNamedAndTheOthersCarryOn) {
  const Rolling rolling;
  testing::RunOptions options;
  options.beacons = kHealthBeacons;
  options.tamper_ranges = [](sim::sensors::BeaconRangeSample& s) {
    if (s.time_s >= 2.0) s.ranges.erase(s.ranges.begin() + 2);
    return true;
  };
  const auto result = run_rolling(rolling, testing::config_with_beacons(kHealthBeacons), options);
  EXPECT_EQ(result.last.beacons_heard, 3u);
  EXPECT_EQ(result.last.silent_beacons, 1u << 2);
  EXPECT_LT(result.position_rms_m, 0.15);
}

TEST(EstimatorHealth, ADeadTransducerIsNamed) {
  const Rolling rolling;
  testing::RunOptions options;
  options.tamper = [](sim::sensors::EndCapSample& s) {
    if (s.end_cap == 0) s.cables[1].tension_ok = false;
    return true;
  };
  const auto result = run_rolling(rolling, EstimatorConfig{}, options);
  EXPECT_EQ(result.last.health[0].tension[1], SensorCondition::dead);
  EXPECT_EQ(result.last.health[0].tension[0], SensorCondition::ok);
}

// Everything at once while rolling: one IMU dead, one switch stuck, 10 % dropped, a beacon lost.
TEST(EstimatorHealth, AllFaultsAtOnceStayWithinBounds) {
  const Rolling rolling;
  testing::RunOptions options;
  options.beacons = kHealthBeacons;
  auto random = std::make_shared<std::mt19937>(3);
  options.tamper = [random](sim::sensors::EndCapSample& s) {
    if (s.end_cap == 6) s.imu_ok = false;
    if (s.end_cap == 10) s.contact = true;
    return std::uniform_real_distribution<double>(0.0, 1.0)(*random) >= 0.1;
  };
  options.tamper_ranges = [](sim::sensors::BeaconRangeSample& s) {
    s.ranges.erase(s.ranges.begin());
    return true;
  };
  const auto result = run_rolling(rolling, testing::config_with_beacons(kHealthBeacons), options);
  EXPECT_EQ(result.last.health[6].imu, SensorCondition::dead);
  EXPECT_EQ(result.last.health[10].contact, SensorCondition::stuck);
  EXPECT_EQ(result.last.silent_beacons, 1u);
  EXPECT_LT(result.orientation_rms_deg, 1.5);
  EXPECT_LT(result.position_rms_m, 0.15);
}

}  // namespace
}  // namespace icosa::components::sensing::estimation
