// Mean and standard error of a sample, against values worked out by hand.
#include "coordination/experiments/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace icosa::coordination::experiments {
namespace {

TEST(EstimateMean, HandComputedMeanAndStandardError) {
  // mean 2.5; squared deviations 2.25 + 0.25 + 0.25 + 2.25 = 5; s = sqrt(5/3); se = s / 2.
  const std::vector<double> values{1.0, 2.0, 3.0, 4.0};
  const Estimate e = estimate_mean(values);
  EXPECT_DOUBLE_EQ(e.mean, 2.5);
  EXPECT_DOUBLE_EQ(e.standard_error, std::sqrt(5.0 / 3.0) / 2.0);
  EXPECT_EQ(e.n, 4u);
}

TEST(EstimateMean, SecondHandComputedSample) {
  // {2, 4, 4, 4, 5, 5, 7, 9}: mean 5, squared deviations sum 32, s = sqrt(32/7), se = s/sqrt(8).
  const std::vector<double> values{2, 4, 4, 4, 5, 5, 7, 9};
  const Estimate e = estimate_mean(values);
  EXPECT_DOUBLE_EQ(e.mean, 5.0);
  EXPECT_NEAR(e.standard_error, std::sqrt(32.0 / 7.0) / std::sqrt(8.0), 1e-15);
}

TEST(EstimateMean, ConstantSampleHasZeroError) {
  const std::vector<double> values{3.25, 3.25, 3.25};
  const Estimate e = estimate_mean(values);
  EXPECT_DOUBLE_EQ(e.mean, 3.25);
  EXPECT_DOUBLE_EQ(e.standard_error, 0.0);
}

TEST(EstimateMean, LargeOffsetKeepsPrecision) {
  // A naive sum-of-squares formula loses all digits here.
  const std::vector<double> values{1e9 + 1.0, 1e9 + 2.0, 1e9 + 3.0, 1e9 + 4.0};
  EXPECT_NEAR(estimate_mean(values).standard_error, std::sqrt(5.0 / 3.0) / 2.0, 1e-9);
}

TEST(EstimateMean, OneValueHasZeroErrorAndNoneIsNaN) {
  const std::vector<double> one{7.0};
  EXPECT_DOUBLE_EQ(estimate_mean(one).mean, 7.0);
  EXPECT_DOUBLE_EQ(estimate_mean(one).standard_error, 0.0);
  EXPECT_EQ(estimate_mean(one).n, 1u);
  const std::vector<double> none;
  EXPECT_TRUE(std::isnan(estimate_mean(none).mean));
  EXPECT_EQ(estimate_mean(none).n, 0u);
}

TEST(EstimateMean, NonFiniteValuesAreLeftOut) {
  const std::vector<double> values{1.0, std::numeric_limits<double>::quiet_NaN(), 3.0,
                                   std::numeric_limits<double>::infinity()};
  const Estimate e = estimate_mean(values);
  EXPECT_EQ(e.n, 2u);
  EXPECT_DOUBLE_EQ(e.mean, 2.0);
  EXPECT_DOUBLE_EQ(e.standard_error, 1.0);  // s = sqrt(2), se = sqrt(2)/sqrt(2)
}

}  // namespace
}  // namespace icosa::coordination::experiments
