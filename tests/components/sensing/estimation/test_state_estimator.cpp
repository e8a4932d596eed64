#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "components/sensing/estimation/state_estimator.hpp"
#include "estimation_run.hpp"
#include "roll_script.hpp"

namespace icosa::components::sensing::estimation {
namespace {

sim::model::TensegrityModel model_for_fusion() {
  return sim::model::load_model_preset("superball");
}
const std::vector<Eigen::Vector3d> kBeacons{{-5, -5, 2}, {8, -4, 0.5}, {6, 9, 3}, {-4, 7, 1}};

// A known rotation recovered within noise, with no prior orientation at all.
TEST(StateEstimatorFusion, AKnownRotationFromNoPrior) {
  const auto model = model_for_fusion();
  const HullGeometry hull(model);
  const Eigen::Quaterniond known(Eigen::AngleAxisd(2.2, Eigen::Vector3d(1, -2, 0.5).normalized()));
  testing::Pose pose{known, Eigen::Vector3d(0, 0, 3.0)};  // held in the air: no contacts
  testing::SyntheticRobot robot(
      model, [pose](double) { return pose; }, 3);
  StateEstimator estimator(model, robot.mountings(), EstimatorConfig{});
  testing::RunOptions options;
  options.duration_s = 2.0;
  const auto result = testing::run_estimation(estimator, robot, options);
  EXPECT_LT(result.orientation_max_deg, 0.5);
  EXPECT_EQ(result.last.base_face, -1);
  const Eigen::Matrix3d p = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
      result.last.orientation_covariance.data());
  EXPECT_LT(std::sqrt(p.trace()), 0.03);
  EXPECT_GT(p.trace(), 0.0);
}

// Before the first sample has arrived: the initial pose, and an orientation covariance that
// says it is unknown (the headless trials' t = 0 estimate, 125 degrees off, is this one).
TEST(StateEstimatorFusion, BeforeAnySampleTheOrientationIsUnknown) {
  const auto model = model_for_fusion();
  const HullGeometry hull(model);
  testing::SyntheticRobot robot(
      model, [](double) { return testing::Pose{}; }, 3);
  StateEstimator estimator(model, robot.mountings(), EstimatorConfig{}, InitialPose{1.5, -2.0});
  const RobotEstimate e = estimator.estimate_at(0.0);
  EXPECT_NEAR(e.orientation_covariance[0], M_PI * M_PI, 1e-12);
  EXPECT_NEAR(e.orientation_covariance[8], M_PI * M_PI, 1e-12);
  EXPECT_EQ(e.position_m.x, 1.5);
  EXPECT_EQ(e.position_m.y, -2.0);
  EXPECT_EQ(e.base_face, -1);
}

// Beacons pull a start half a metre off in; RMS within 0.15 m while rolling.
TEST(StateEstimatorFusion, BeaconsCorrectAWrongStartWhileRolling) {
  const auto model = model_for_fusion();
  const HullGeometry hull(model);
  const auto script =
      testing::roll_script(hull, 2, 0.2, model.rods[0].radius_m, 6, Eigen::Vector3d::UnitX());
  testing::SyntheticRobot robot(model, script.trajectory(), 5);
  StateEstimator estimator(model, robot.mountings(), testing::config_with_beacons(kBeacons),
                           InitialPose{0.4, -0.3});
  testing::RunOptions options;
  options.duration_s = script.flops.back().end_s + 1.0;
  options.beacons = kBeacons;
  options.score_from_s = 2.0;
  const auto result = testing::run_estimation(estimator, robot, options);
  RecordProperty("beacon_position_rms_m", std::to_string(result.position_rms_m));
  EXPECT_LT(result.position_rms_m, 0.15);
  EXPECT_LT((to_eigen(result.last.position_m) - script.at(options.duration_s).centre).norm(), 0.1);
  EXPECT_EQ(result.last.beacons_heard, 4u);
  EXPECT_EQ(result.last.silent_beacons, 0u);
  // Without beacons the same start stays as wrong as it began.
  testing::SyntheticRobot again(model, script.trajectory(), 5);
  StateEstimator blind(model, again.mountings(), EstimatorConfig{}, InitialPose{0.4, -0.3});
  options.beacons.clear();
  EXPECT_GT(testing::run_estimation(blind, again, options).position_rms_m, 0.3);
}

bool same_bits(const RobotEstimate& a, const RobotEstimate& b) {
  return std::memcmp(&a.orientation, &b.orientation, sizeof a.orientation) == 0 &&
         std::memcmp(&a.position_m, &b.position_m, sizeof a.position_m) == 0 &&
         std::memcmp(&a.orientation_covariance, &b.orientation_covariance,
                     sizeof a.orientation_covariance) == 0 &&
         std::memcmp(&a.velocity_m_s, &b.velocity_m_s, sizeof a.velocity_m_s) == 0 &&
         a.base_face == b.base_face && a.node_in_contact == b.node_in_contact;
}

// Samples arrive 5-15 ms late, in any order within what is due: the same estimates, bit for bit,
// as the same samples in order, and twice the same run gives the same bits.
TEST(StateEstimatorFusion, DeterministicWhateverTheArrivalOrder) {
  const auto model = model_for_fusion();
  const HullGeometry hull(model);
  const auto script =
      testing::roll_script(hull, 0, 1.0, model.rods[0].radius_m, 2, Eigen::Vector3d::UnitY());
  const auto run = [&](bool shuffled) {
    testing::SyntheticRobot robot(model, script.trajectory(), 9);
    StateEstimator estimator(model, robot.mountings(), testing::config_with_beacons(kBeacons));
    std::vector<sim::sensors::EndCapSample> in_flight;
    std::vector<RobotEstimate> out;
    std::mt19937 order(4);
    for (int k = 0; k < 700; ++k) {
      const double t = k * 0.01;
      for (std::size_t n = 0; n < 12; ++n) in_flight.push_back(robot.sample(n, t));
      // Due: everything measured 10 ms ago or earlier (the rest stays in flight).
      auto due = std::stable_partition(in_flight.begin(), in_flight.end(),
                                       [&](const auto& s) { return s.time_s <= t - 0.01 + 1e-9; });
      std::vector<sim::sensors::EndCapSample> batch(in_flight.begin(), due);
      in_flight.erase(in_flight.begin(), due);
      if (shuffled) std::shuffle(batch.begin(), batch.end(), order);
      for (const auto& s : batch) estimator.add(s);
      out.push_back(estimator.estimate_at(t));
    }
    return out;
  };
  const auto first = run(false), second = run(false), shuffled = run(true);
  for (std::size_t i = 0; i < first.size(); ++i) {
    ASSERT_TRUE(same_bits(first[i], second[i])) << "epoch " << i;
    ASSERT_TRUE(same_bits(first[i], shuffled[i])) << "epoch " << i;
  }
}

TEST(StateEstimatorFusion, ASampleLaterThanTheLatencyIsDropped) {
  const auto model = model_for_fusion();
  const HullGeometry hull(model);
  const auto pose = testing::resting_pose(hull, 0, 0.0, 0.0, 0.0, model.rods[0].radius_m);
  testing::SyntheticRobot robot(
      model, [pose](double) { return pose; }, 2);
  StateEstimator estimator(model, robot.mountings(), EstimatorConfig{});
  for (std::size_t n = 0; n < 12; ++n) estimator.add(robot.sample(n, 0.0));
  estimator.estimate_at(0.5);
  estimator.add(robot.sample(3, 0.1));
  EXPECT_EQ(estimator.late_samples(), 1);
}

}  // namespace
}  // namespace icosa::components::sensing::estimation
