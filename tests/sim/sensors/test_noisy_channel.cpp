// The error model of one channel: its statistics are what its configuration says.
#include "sim/sensors/noisy_channel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace icosa::sim::sensors {
namespace {

struct Moments {
  double mean = 0.0;
  double sigma = 0.0;
};

Moments moments_of(const std::vector<double>& values) {
  Moments m;
  for (const double v : values) m.mean += v;
  m.mean /= static_cast<double>(values.size());
  for (const double v : values) m.sigma += (v - m.mean) * (v - m.mean);
  m.sigma = std::sqrt(m.sigma / static_cast<double>(values.size() - 1));
  return m;
}

TEST(NoisyChannel, WhiteNoiseHasItsSigmaAndNoMean) {
  NoisyChannel channel(ChannelNoise{0.3, 0.0, 0.0, 0.0}, 7);
  std::vector<double> reads;
  for (int i = 0; i < 40000; ++i) reads.push_back(channel.read(5.0, 0.01) - 5.0);
  const Moments m = moments_of(reads);
  EXPECT_NEAR(m.sigma, 0.3, 0.3 * 0.02);  // sigma's relative error ~ 1/sqrt(2n) = 0.35 %
  EXPECT_NEAR(m.mean, 0.0, 4 * 0.3 / 200.0);
  double lag = 0.0;  // white: successive errors uncorrelated
  for (std::size_t i = 1; i < reads.size(); ++i) lag += reads[i] * reads[i - 1];
  EXPECT_NEAR(lag / static_cast<double>(reads.size()) / (0.3 * 0.3), 0.0, 0.03);
}

TEST(NoisyChannel, BiasIsConstantPerChannelAndHasItsSigmaAcrossChannels) {
  std::vector<double> biases;
  for (std::uint64_t seed = 0; seed < 4000; ++seed) {
    NoisyChannel channel(ChannelNoise{0.0, 0.5, 0.0, 0.0}, channel_seed(3, seed, 0));
    const double first = channel.read(0.0, 0.01);  // a true 0: the error exactly
    for (int i = 0; i < 5; ++i) ASSERT_EQ(channel.read(0.0, 0.01), first);
    EXPECT_EQ(first, channel.bias());
    EXPECT_EQ(channel.read(2.0, 0.01), 2.0 + first);
    biases.push_back(first);
  }
  EXPECT_NEAR(moments_of(biases).sigma, 0.5, 0.5 * 0.05);
}

TEST(NoisyChannel, DriftVarianceGrowsLinearlyWithTime) {
  const double drift = 0.2, dt = 0.01;
  std::vector<double> at_1s, at_4s;
  for (std::uint64_t seed = 0; seed < 3000; ++seed) {
    NoisyChannel channel(ChannelNoise{0.0, 0.0, drift, 0.0}, channel_seed(9, seed, 1));
    for (int i = 1; i <= 400; ++i) {
      const double error = channel.read(0.0, dt);
      if (i == 100) at_1s.push_back(error);
      if (i == 400) at_4s.push_back(error);
    }
  }
  const double var1 = std::pow(moments_of(at_1s).sigma, 2),
               var4 = std::pow(moments_of(at_4s).sigma, 2);
  EXPECT_NEAR(var1, drift * drift * 1.0, 0.08 * drift * drift);
  EXPECT_NEAR(var4, drift * drift * 4.0, 0.3 * drift * drift);
  EXPECT_NEAR(var4 / var1, 4.0, 0.5);
}

TEST(NoisyChannel, QuantisesToWholeSteps) {
  const double lsb = 0.25;
  NoisyChannel channel(ChannelNoise{0.4, 0.0, 0.0, lsb}, 11);
  bool saw_several = false;
  double first = channel.read(1.1, 0.01);
  for (int i = 0; i < 1000; ++i) {
    const double v = channel.read(1.1, 0.01);
    EXPECT_NEAR(v / lsb, std::round(v / lsb), 1e-12) << v;
    saw_several = saw_several || v != first;
  }
  EXPECT_TRUE(saw_several);
  NoisyChannel exact(ChannelNoise{0.0, 0.0, 0.0, lsb}, 1);
  EXPECT_DOUBLE_EQ(exact.read(1.1, 0.01), 1.0);
  EXPECT_DOUBLE_EQ(exact.read(1.13, 0.01), 1.25);
  EXPECT_DOUBLE_EQ(quantise(-0.3, 0.25), -0.25);
}

TEST(NoisyChannel, TheSameSeedTheSameDrawsOtherSeedsOthers) {
  const ChannelNoise noise{0.1, 0.1, 0.1, 0.0};
  NoisyChannel a(noise, channel_seed(5, 2, 3)), b(noise, channel_seed(5, 2, 3));
  NoisyChannel other_channel(noise, channel_seed(5, 2, 4)), other_cap(noise, channel_seed(5, 3, 3));
  for (int i = 0; i < 100; ++i) {
    const double va = a.read(0.0, 0.01);
    EXPECT_EQ(va, b.read(0.0, 0.01));
    EXPECT_NE(va, other_channel.read(0.0, 0.01));
    EXPECT_NE(va, other_cap.read(0.0, 0.01));
  }
}

TEST(NoiseStream, UniformCoversTheUnitInterval) {
  NoiseStream stream(42);
  double low = 1.0, high = 0.0, sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = stream.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    low = std::min(low, u), high = std::max(high, u), sum += u;
  }
  EXPECT_LT(low, 1e-3);
  EXPECT_GT(high, 1.0 - 1e-3);
  EXPECT_NEAR(sum / 100000.0, 0.5, 0.005);
}

}  // namespace
}  // namespace icosa::sim::sensors
