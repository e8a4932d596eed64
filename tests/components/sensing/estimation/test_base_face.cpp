#include <gtest/gtest.h>

#include <algorithm>

#include "components/sensing/estimation/base_face_detector.hpp"
#include "components/sensing/estimation/state_estimator.hpp"
#include "estimation_run.hpp"
#include "roll_script.hpp"

namespace icosa::components::sensing::estimation {
namespace {

using testing::resting_pose;

sim::model::TensegrityModel superball() { return sim::model::load_model_preset("superball"); }

TEST(HullGeometry, FacesByNodesAndByGravity) {
  const auto model = superball();
  const HullGeometry hull(model);
  ASSERT_EQ(hull.face_count(), 20u);
  for (std::size_t f = 0; f < hull.face_count(); ++f) {
    auto nodes = hull.face_nodes(f);
    std::swap(nodes[0], nodes[2]);
    EXPECT_EQ(hull.face_of(nodes), static_cast<int>(f));
    const auto pose = resting_pose(hull, f, 0.7, 0.0, 0.0, 0.0175);
    const auto [face, angle] = hull.lowest_face(pose.orientation);
    EXPECT_EQ(face, static_cast<int>(f));
    EXPECT_LT(angle, 1e-6);
  }
  EXPECT_EQ(hull.face_of({0, 1, 2}), -1);
}

TEST(BaseFaceDetector, GravityWaitsForTheFaceToSettle) {
  const auto model = superball();
  const HullGeometry hull(model);
  BaseFaceDetector detector(hull, 0.35, 0.2);
  const auto pose = resting_pose(hull, 4, 0.0, 0.0, 0.0, 0.0175);
  const std::array<bool, kEndCaps> none{};
  EXPECT_EQ(detector.update(0.0, pose.orientation, none, false).face, -1);
  EXPECT_EQ(detector.update(0.1, pose.orientation, none, false).face, -1);
  const BaseFaceReading settled = detector.update(0.2, pose.orientation, none, false);
  EXPECT_EQ(settled.face, 4);
  EXPECT_EQ(settled.source, BaseFaceSource::gravity);
  for (int n : hull.face_nodes(4)) EXPECT_TRUE(settled.node_in_contact[n]);
  // Tipped 30 degrees past the tolerance over an edge: no face.
  const Eigen::Quaterniond tipped =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX())) * pose.orientation;
  EXPECT_EQ(detector.update(0.3, tipped, none, false).face, -1);
}

TEST(BaseFaceDetector, SwitchesNameTheFaceAndASustainedLean) {
  const auto model = superball();
  const HullGeometry hull(model);
  BaseFaceDetector detector(hull, 0.45, 0.05, 0.5);
  const auto pose = resting_pose(hull, 7, 0.0, 0.0, 0.0, 0.0175);
  std::array<bool, kEndCaps> pressed{};
  for (int n : hull.face_nodes(7)) pressed[n] = true;
  BaseFaceReading reading = detector.update(0.0, pose.orientation, pressed, true);
  EXPECT_EQ(reading.face, 7);
  EXPECT_EQ(reading.source, BaseFaceSource::contacts);
  EXPECT_FALSE(reading.leaning);
  // A fourth end cap pressed (against an obstacle): gravity's settled face holds three of the
  // four, so it is the face at once; held for longer than a flop takes, leaning too.
  for (std::size_t n = 0; n < kEndCaps; ++n) {
    if (!pressed[n]) {
      pressed[n] = true;
      break;
    }
  }
  reading = detector.update(0.1, pose.orientation, pressed, true);
  EXPECT_FALSE(reading.leaning);
  EXPECT_EQ(reading.face, 7);
  EXPECT_EQ(reading.source, BaseFaceSource::gravity);
  EXPECT_EQ(std::count(reading.node_in_contact.begin(), reading.node_in_contact.end(), true), 3)
      << "the controller sees the face's three end caps";
  reading = detector.update(0.6, pose.orientation, pressed, true);
  EXPECT_TRUE(reading.leaning);
  EXPECT_EQ(reading.face, 7);
  // Two of the face's switches (the third missed a light contact): gravity's face.
  pressed = {};
  pressed[hull.face_nodes(7)[0]] = pressed[hull.face_nodes(7)[1]] = true;
  reading = detector.update(0.7, pose.orientation, pressed, true);
  EXPECT_EQ(reading.face, 7);
  EXPECT_FALSE(reading.leaning);
  // Two pressed, tipped past the tolerance (mid-flop): no face.
  const Eigen::Quaterniond tipped =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitX())) * pose.orientation;
  EXPECT_EQ(detector.update(0.8, tipped, pressed, true).face, -1);
  // Two pressed and two others: nothing says which face.
  BaseFaceDetector fresh(hull, 0.45, 0.05, 0.5);
  int others = 0;
  for (std::size_t n = 0; n < kEndCaps && others < 2; ++n) {
    const auto& v = hull.face_nodes(7);
    if (std::count(v.begin(), v.end(), static_cast<int>(n)) == 0) {
      pressed[n] = true;
      ++others;
    }
  }
  fresh.update(0.0, pose.orientation, pressed, true);
  EXPECT_EQ(fresh.update(0.1, pose.orientation, pressed, true).face, -1);
}

// A flop over an edge as the switches see it: the new face's third end cap lands before the
// old one's lifts, four pressed for 0.15 s (the shipped gait's longest is 0.16 s). Not a lean:
// the face is the new one as soon as gravity has settled on it (never the old one, never a
// face the four do not share), and stays so once three remain.
TEST(BaseFaceDetector, AFlopLandingOnFourIsNotALean) {
  const auto model = superball();
  const HullGeometry hull(model);
  BaseFaceDetector detector(hull, 0.45, 0.05, 0.5);
  std::size_t to = 0;
  for (std::size_t f = 1; f < hull.face_count(); ++f) {
    if (hull.shared_nodes(0, f) == 2) to = f;
  }
  ASSERT_GT(to, 0u);
  const auto from_pose = resting_pose(hull, 0, 0.0, 0.0, 0.0, 0.0175);
  const auto to_pose = resting_pose(hull, to, 0.0, 0.0, 0.0, 0.0175);
  std::array<bool, kEndCaps> from{}, both{}, onto{};
  for (int n : hull.face_nodes(0)) from[n] = both[n] = true;
  for (int n : hull.face_nodes(to)) onto[n] = both[n] = true;
  ASSERT_EQ(std::count(both.begin(), both.end(), true), 4);
  double t = 0.0;
  for (; t < 1.0; t += 0.01) {
    EXPECT_EQ(detector.update(t, from_pose.orientation, from, true).face, 0);
  }
  const double landed_s = t;
  for (const double end = t + 0.15; t < end; t += 0.01) {
    const BaseFaceReading reading = detector.update(t, to_pose.orientation, both, true);
    EXPECT_FALSE(reading.leaning) << t;
    EXPECT_EQ(reading.face, t - landed_s < 0.05 - 1e-9 ? -1 : static_cast<int>(to)) << t;
  }
  const BaseFaceReading landed = detector.update(t, to_pose.orientation, onto, true);
  EXPECT_EQ(landed.face, static_cast<int>(to));
  EXPECT_FALSE(landed.leaning);
}

// A switch left out (stuck): the others and gravity's face say which end caps touch.
TEST(BaseFaceDetector, ADegradedSwitchIsLeftOut) {
  const auto model = superball();
  const HullGeometry hull(model);
  BaseFaceDetector detector(hull, 0.45, 0.05, 0.5);
  const auto pose = resting_pose(hull, 5, 0.0, 0.0, 0.0, 0.0175);
  const auto& face = hull.face_nodes(5);
  std::size_t off = 0;
  while (std::count(face.begin(), face.end(), static_cast<int>(off))) ++off;
  for (const std::size_t victim : {static_cast<std::size_t>(face[0]), off}) {
    std::array<bool, kEndCaps> pressed{}, usable{};
    usable.fill(true);
    for (int n : face) pressed[n] = true;
    pressed[victim] = !pressed[victim];  // stuck the wrong way
    usable[victim] = false;
    BaseFaceReading reading{};
    for (double t = 0.0; t < 0.2; t += 0.01)
      reading = detector.update(t, pose.orientation, pressed, usable);
    EXPECT_EQ(reading.face, 5) << victim;
    EXPECT_EQ(reading.source, BaseFaceSource::contacts);
    for (std::size_t n = 0; n < kEndCaps; ++n) {
      EXPECT_EQ(reading.node_in_contact[n], std::count(face.begin(), face.end(), int(n)) > 0);
    }
    EXPECT_FALSE(reading.leaning);
  }
}

// A resting robot on each of the 20 faces, any heading: the face, from the switches and, with
// them switched off, from gravity, and the orientation within the noise.
TEST(StateEstimatorResting, EveryFaceFromSwitchesAndFromGravity) {
  const auto model = superball();
  const HullGeometry hull(model);
  for (bool switches : {true, false}) {
    for (std::size_t f = 0; f < hull.face_count(); ++f) {
      const double yaw = 0.3 * static_cast<double>(f) - 2.0;
      const testing::Pose pose = resting_pose(hull, f, yaw, 1.0, -2.0, model.rods[0].radius_m);
      testing::SyntheticRobot robot(
          model, [pose](double) { return pose; }, 7 + f);
      EstimatorConfig config;
      config.use_contact_switches = switches;
      StateEstimator estimator(model, robot.mountings(), config, InitialPose{1.0, -2.0});
      testing::RunOptions options;
      options.duration_s = 1.0;
      const testing::RunResult result = testing::run_estimation(estimator, robot, options);
      EXPECT_EQ(result.last.base_face, static_cast<int>(f)) << "switches " << switches;
      EXPECT_EQ(result.last.base_face_source,
                switches ? BaseFaceSource::contacts : BaseFaceSource::gravity);
      EXPECT_LT(result.orientation_max_deg, 1.0) << "face " << f;
      EXPECT_LT(result.position_max_m, 0.03) << "face " << f;
      for (int n : hull.face_nodes(f)) EXPECT_TRUE(result.last.node_in_contact[n]);
      EXPECT_FALSE(result.last.leaning);
    }
  }
}

}  // namespace
}  // namespace icosa::components::sensing::estimation
