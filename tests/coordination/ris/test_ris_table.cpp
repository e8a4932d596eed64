// Algorithm 4 over a made-up effect function; lazy discovery.
#include "coordination/ris/ris_table.hpp"

#include <gtest/gtest.h>

#include <atomic>

namespace icosa::coordination::ris {
namespace {

TEST(RisTable, IncludesExactlyTheNonZeroEffectsAndIsLazy) {
  std::atomic<int> calls{0};
  // loc2 affects loc1 when they are at most 1 apart, or loc2 = 0.
  const RisTable table(6, [&](std::size_t a, std::size_t b) {
    ++calls;
    const auto gap = a > b ? a - b : b - a;
    return gap <= 1 ? 0.5 : (b == 0 ? -1e-3 : 0.0);
  });
  EXPECT_EQ(table.discovered(), 0u);
  EXPECT_EQ(calls.load(), 0);
  EXPECT_EQ(table.of(3).visible_locations(), (std::vector<std::size_t>{0, 2, 3, 4}));
  EXPECT_EQ(calls.load(), 6);
  EXPECT_TRUE(table.contains(3, 4));
  EXPECT_FALSE(table.contains(3, 5));
  EXPECT_EQ(calls.load(), 6) << "a discovered location is cached";
  table.discover_all();
  EXPECT_EQ(table.discovered(), 6u);
  EXPECT_EQ(table.evaluations(), 36u);
  EXPECT_EQ(table.of(0).visible_locations(), (std::vector<std::size_t>{0, 1}));
}

TEST(RisTable, ToleranceIgnoresRoundingNoise) {
  const RisTable table(3, [](std::size_t, std::size_t b) { return b == 1 ? 1e-15 : 0.0; });
  EXPECT_EQ(table.of(0).visible_count(), 0u);
}

}  // namespace
}  // namespace icosa::coordination::ris
