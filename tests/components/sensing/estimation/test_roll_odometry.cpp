#include <gtest/gtest.h>

#include "components/sensing/estimation/roll_odometry.hpp"
#include "components/sensing/estimation/state_estimator.hpp"
#include "estimation_run.hpp"
#include "roll_script.hpp"

namespace icosa::components::sensing::estimation {
namespace {

sim::model::TensegrityModel superball_model() { return sim::model::load_model_preset("superball"); }

// Distance the true centre travelled over the script's flops (horizontal).
double rolled_distance(const testing::RollScript& script) {
  double d = 0.0;
  for (const auto& flop : script.flops) {
    const Eigen::Vector3d a = script.at(flop.start_s).centre, b = script.at(flop.end_s).centre;
    d += std::hypot(b.x() - a.x(), b.y() - a.y());
  }
  return d;
}

// With the true orientation the unfolding is exact: the centre follows the truth to rounding
// over ten flops while resting, and within a few mm mid-flop (the end cap that lifts off
// fades out of the pivot over its first centimetres).
TEST(RollOdometry, UnfoldingFollowsAScriptedRollExactly) {
  const auto model = superball_model();
  const HullGeometry hull(model);
  const double radius = model.rods[0].radius_m;
  const auto script = testing::roll_script(hull, 3, 0.4, radius, 10, Eigen::Vector3d::UnitX());
  RollOdometry odometry(hull, radius);
  odometry.start(0.0, 0.0, testing::rigid_levers(hull, script.at(0.0).orientation));
  Eigen::Vector3d centre = odometry.centre();
  const double end = script.flops.back().end_s + 0.5;
  for (double t = 0.0; t < end; t += 0.01) {
    const testing::Pose truth = script.at(t);
    std::vector<bool> touching;
    for (std::size_t n = 0; n < hull.node_count(); ++n) {
      touching.push_back((truth.centre + truth.orientation * hull.node_from_centre(n)).z() <
                         radius + 1e-9);
    }
    centre += odometry.update(script.face_at(t), touching,
                              testing::rigid_levers(hull, truth.orientation));
    const double tolerance = script.face_at(t) >= 0 ? 1e-9 : 3e-3;
    ASSERT_LT((centre - truth.centre).norm(), tolerance) << "t " << t;
  }
  EXPECT_EQ(odometry.rolls(), 10);
  EXPECT_GT(rolled_distance(script), 4.0);
}

// A flop onto a face that shares no edge (the robot was carried): re-anchored, no jump.
TEST(RollOdometry, AJumpToAFarFaceReanchorsWithoutAMove) {
  const auto model = superball_model();
  const HullGeometry hull(model);
  RollOdometry odometry(hull, 0.0175);
  const auto a = testing::resting_pose(hull, 0, 0.0, 0.0, 0.0, 0.0175);
  odometry.start(0.0, 0.0, testing::rigid_levers(hull, a.orientation));
  std::vector<bool> base(12, false);
  for (int n : hull.face_nodes(0)) base[n] = true;
  odometry.update(0, base, testing::rigid_levers(hull, a.orientation));
  std::size_t far = 1;
  while (hull.shared_nodes(0, far) > 0) ++far;
  const auto b = testing::resting_pose(hull, far, 0.0, 0.0, 0.0, 0.0175);
  std::vector<bool> far_base(12, false);
  for (int n : hull.face_nodes(far)) far_base[n] = true;
  EXPECT_LT(
      odometry.update(static_cast<int>(far), far_base, testing::rigid_levers(hull, b.orientation))
          .norm(),
      1e-12);
  EXPECT_EQ(odometry.rolls(), 0);
}

// The whole estimator on a scripted roll from sensor readings: the position follows the
// truth up to noise, drift far under 5 % of the distance, orientation within 3 degrees RMS
// while rolling, with switches and from gravity alone.
TEST(StateEstimatorRolling, ScriptedFlopsFromSwitchesAndFromGravity) {
  const auto model = superball_model();
  const HullGeometry hull(model);
  const auto script = testing::roll_script(hull, 5, -0.6, model.rods[0].radius_m, 8,
                                           Eigen::Vector3d(0.6, 0.8, 0.0));
  for (bool switches : {true, false}) {
    testing::SyntheticRobot robot(model, script.trajectory(), 11);
    EstimatorConfig config;
    config.use_contact_switches = switches;
    StateEstimator estimator(model, robot.mountings(), config);
    testing::RunOptions options;
    options.duration_s = script.flops.back().end_s + 1.0;
    const testing::RunResult result = testing::run_estimation(estimator, robot, options);
    const double distance = rolled_distance(script);
    const double drift =
        (to_eigen(result.last.position_m) - script.at(options.duration_s).centre).norm();
    const std::string mode = switches ? "switches_" : "gravity_";
    RecordProperty(mode + "drift_percent", std::to_string(100.0 * drift / distance));
    RecordProperty(mode + "orientation_rms_deg", std::to_string(result.orientation_rms_deg));
    RecordProperty(mode + "position_rms_m", std::to_string(result.position_rms_m));
    EXPECT_LT(drift, 0.02 * distance) << "rolled " << distance << " m";
    EXPECT_LT(result.orientation_rms_deg, 1.0);
    EXPECT_LT(result.orientation_max_deg, 3.0);
    EXPECT_LT(result.angular_velocity_rms, 0.05);
    RecordProperty(mode + "velocity_rms_m_s", std::to_string(result.velocity_rms));
    EXPECT_LT(result.velocity_rms, 0.08);  // the low-pass lags: 0.056 measured
    EXPECT_EQ(result.last.base_face, script.flops.back().to_face);
  }
}

}  // namespace
}  // namespace icosa::components::sensing::estimation
