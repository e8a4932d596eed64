// InformationMask: exact random fractions, seeded; set/count.
#include "coordination/rewards/information_mask.hpp"

#include <gtest/gtest.h>

namespace icosa::coordination::rewards {
namespace {

TEST(InformationMask, RandomHasTheExactFractionAndIsSeeded) {
  std::mt19937_64 a(3), b(3);
  for (const double fraction : {0.0, 0.1, 0.25, 0.5, 1.0}) {
    const auto m = InformationMask::random(130, fraction, a);
    EXPECT_EQ(m.visible_count(), static_cast<std::size_t>(std::llround(fraction * 130)));
    EXPECT_NEAR(m.fraction(), fraction, 0.5 / 130);
    EXPECT_EQ(m, InformationMask::random(130, fraction, b));
  }
  // Over many draws every location is visible about `fraction` of the time.
  std::vector<int> hits(20, 0);
  for (int k = 0; k < 2000; ++k) {
    const auto m = InformationMask::random(20, 0.3, a);
    for (std::size_t l = 0; l < 20; ++l) hits[l] += m.visible(l);
  }
  for (const int h : hits) EXPECT_NEAR(h / 2000.0, 0.3, 0.05);
}

TEST(InformationMask, SetAndAll) {
  InformationMask m(70);
  m.set(0);
  m.set(69);
  m.set(64);
  m.set(64, false);
  EXPECT_EQ(m.visible_locations(), (std::vector<std::size_t>{0, 69}));
  EXPECT_EQ(InformationMask(70, true).visible_count(), 70u);
  EXPECT_DOUBLE_EQ(InformationMask(70, true).fraction(), 1.0);
}

}  // namespace
}  // namespace icosa::coordination::rewards
