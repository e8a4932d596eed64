#include <gtest/gtest.h>

#include <cmath>

#include "components/sensing/estimation/orientation_filter.hpp"
#include "components/sensing/estimation/rotation_math.hpp"

namespace icosa::components::sensing::estimation {
namespace {

const Eigen::Quaterniond kKnown(Eigen::AngleAxisd(1.1,
                                                  Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
const Eigen::Vector3d kUpWorld(0, 0, 1), kFieldWorld(20, 0, -44);

TEST(OrientationFilter, TwoDirectionsGiveAKnownRotation) {
  const Eigen::Quaterniond q = OrientationFilter::from_directions(
      kKnown.conjugate() * kUpWorld, kUpWorld, kKnown.conjugate() * kFieldWorld, kFieldWorld);
  EXPECT_LT(angle_between(q, kKnown), 1e-9);
}

TEST(OrientationFilter, CorrectionsPullA15DegreeErrorIn) {
  const Eigen::Quaterniond wrong = kKnown * rotation_exp(Eigen::Vector3d(0.15, -0.2, 0.1));
  OrientationFilter filter(wrong, 0.3);
  for (int k = 0; k < 200; ++k) {
    filter.propagate(Eigen::Vector3d::Zero(), 0.01, 0.001);
    filter.correct(kKnown.conjugate() * kUpWorld, kUpWorld, 0.01, 1e9);
    filter.correct(kKnown.conjugate() * kFieldWorld, kFieldWorld, 0.01, 1e9);
  }
  EXPECT_LT(angle_between(filter.orientation(), kKnown), 1e-3);
  // The covariance shrank from 0.3 rad to about the measurement's sigma over 200 epochs.
  EXPECT_LT(std::sqrt(filter.world_covariance().trace() / 3.0), 0.005);
}

TEST(OrientationFilter, GravityAloneLeavesTheHeadingOpen) {
  OrientationFilter filter(Eigen::Quaterniond::Identity(), 0.1);
  for (int k = 0; k < 100; ++k) filter.correct(kUpWorld, kUpWorld, 0.01, 1e9);
  const Eigen::Matrix3d p = filter.world_covariance();
  EXPECT_LT(p(0, 0), 1e-4);
  EXPECT_NEAR(p(2, 2), 0.01, 1e-9) << "the vertical axis is not observed by gravity";
}

TEST(OrientationFilter, PropagationTurnsByTheBodyRate) {
  OrientationFilter filter(kKnown, 0.01);
  const Eigen::Vector3d rate(0.3, -0.2, 0.5);
  for (int k = 0; k < 100; ++k) filter.propagate(rate, 0.01, 0.0);
  EXPECT_LT(angle_between(filter.orientation(), kKnown * rotation_exp(rate * 1.0)), 1e-9);
}

TEST(OrientationFilter, TheGateRejectsAnOutlier) {
  OrientationFilter filter(Eigen::Quaterniond::Identity(), 0.01);
  EXPECT_FALSE(filter.correct(Eigen::Vector3d::UnitX(), kUpWorld, 0.01, 5.0));
  EXPECT_LT(angle_between(filter.orientation(), Eigen::Quaterniond::Identity()), 1e-12);
}

}  // namespace
}  // namespace icosa::components::sensing::estimation
