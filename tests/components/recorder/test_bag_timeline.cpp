// The time a bag plays in (BagTimeline): time order, gaps longer than --max-gap shortened, and
// arithmetic that stays in range for any int64 timestamps. No SQLite, no DDS.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "components/recorder/bag_error.hpp"
#include "components/recorder/bag_timeline.hpp"

namespace icosa::components::recorder {
namespace {

constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();

BagTimeline timeline_of(std::int64_t max_gap_ns, std::initializer_list<std::int64_t> times) {
  BagTimeline timeline(max_gap_ns);
  for (const auto t : times) timeline.add(1, t);
  return timeline;
}

TEST(BagTimeline, KeepsEverySpacingUpToTheBound) {
  const auto timeline = timeline_of(100, {1000, 1000, 1100, 1150});
  EXPECT_EQ(timeline.duration_ns(), 150);
  EXPECT_EQ(timeline.span_ns(), 150u);
  EXPECT_TRUE(timeline.gaps().empty());
  EXPECT_EQ(timeline.play_ns(1000), 0);
  EXPECT_EQ(timeline.play_ns(1100), 100);
  EXPECT_EQ(timeline.play_ns(1150), 150);
  EXPECT_EQ(timeline.longest_gap_ns(), 100u);
}

TEST(BagTimeline, PlaysALongerGapAsTheBound) {
  const auto timeline = timeline_of(10, {0, 5, 1000, 1003});
  ASSERT_EQ(timeline.gaps().size(), 1u);
  EXPECT_EQ(timeline.gaps()[0].timestamp_ns, 1000);
  EXPECT_EQ(timeline.gaps()[0].length_ns, 995u);
  EXPECT_EQ(timeline.duration_ns(), 18);
  EXPECT_EQ(timeline.play_ns(0), 0);
  EXPECT_EQ(timeline.play_ns(5), 5);
  EXPECT_EQ(timeline.play_ns(1000), 15);
  EXPECT_EQ(timeline.play_ns(1003), 18);
  // A time inside the shortened gap plays no later than the gap's end: never backwards.
  EXPECT_EQ(timeline.play_ns(500), 15);
  // Past the last message (a bag that grew): at most one bound later.
  EXPECT_EQ(timeline.play_ns(1005), 20);
  EXPECT_EQ(timeline.play_ns(kMax), 28);
  EXPECT_EQ(timeline.play_ns(kMin), 0);
  // --start-offset: from which timestamp a play time on plays.
  EXPECT_EQ(timeline.timestamp_at(0), 0);
  EXPECT_EQ(timeline.timestamp_at(5), 5);
  EXPECT_EQ(timeline.timestamp_at(7), 1000);  // inside the gap: its end
  EXPECT_EQ(timeline.timestamp_at(15), 1000);
  EXPECT_EQ(timeline.timestamp_at(16), 1001);
  EXPECT_EQ(timeline.timestamp_at(18), 1003);
  EXPECT_EQ(timeline.timestamp_at(19), std::nullopt);
}

TEST(BagTimeline, AnyInt64TimestampsStayInRange) {
  // The most negative, one before the epoch, the epoch and the most positive: both gaps are
  // longer than int64's range can subtract.
  const auto timeline = timeline_of(1'000'000'000, {kMin, -5, 0, kMax});
  EXPECT_EQ(timeline.span_ns(), std::numeric_limits<std::uint64_t>::max());
  ASSERT_EQ(timeline.gaps().size(), 2u);
  EXPECT_EQ(timeline.gaps()[0].length_ns, static_cast<std::uint64_t>(kMax) - 4);
  EXPECT_EQ(timeline.gaps()[1].length_ns, static_cast<std::uint64_t>(kMax));
  EXPECT_EQ(timeline.gaps()[0].previous_ns(), kMin);
  EXPECT_EQ(timeline.gaps()[1].previous_ns(), 0);
  EXPECT_EQ(timeline.longest_gap_ns(), static_cast<std::uint64_t>(kMax));
  EXPECT_EQ(timeline.duration_ns(), 2'000'000'005);
  EXPECT_EQ(timeline.play_ns(-5), 1'000'000'000);
  EXPECT_EQ(timeline.play_ns(kMax), 2'000'000'005);
  EXPECT_EQ(timeline.timestamp_at(1'000'000'003), -2);
  EXPECT_EQ(timeline.timestamp_at(1'500'000'000), kMax);
}

TEST(BagTimeline, PlayTimeSaturatesInsteadOfOverflowing) {
  const auto timeline = timeline_of(kMax, {kMin, -1, kMax});
  EXPECT_EQ(timeline.play_ns(-1), kMax);
  EXPECT_EQ(timeline.duration_ns(), kMax);
  EXPECT_EQ(timeline.play_ns(kMax), kMax);
}

TEST(BagTimeline, AnEarlierTimestampCountsAsATie) {
  const auto timeline = timeline_of(100, {50, 10, 60});
  EXPECT_EQ(timeline.duration_ns(), 10);
  EXPECT_EQ(timeline.messages(), 3u);
}

TEST(BagTimeline, MaxGapMustBeAFiniteNumberInRange) {
  EXPECT_EQ(max_gap_ns_of(10.0), 10'000'000'000);
  EXPECT_EQ(max_gap_ns_of(kMaxMaxGapS), 1'000'000'000'000'000'000);
  for (const double bad : {0.0, -1.0, 2e9, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(max_gap_ns_of(bad), BagError) << bad;
  }
}

TEST(BagTimeline, TimesAreWrittenRightForAnyInt64) {
  const auto ends_with = [](const std::string& text, const std::string& end) {
    return text.size() >= end.size() &&
           text.compare(text.size() - end.size(), end.size(), end) == 0;
  };
  EXPECT_TRUE(ends_with(bag_time_text(kMin), "(-9223372036.854775808)")) << bag_time_text(kMin);
  EXPECT_TRUE(ends_with(bag_time_text(kMax), "(9223372036.854775807)")) << bag_time_text(kMax);
  EXPECT_TRUE(ends_with(bag_time_text(-1), ".999999999 (-0.000000001)")) << bag_time_text(-1);
  EXPECT_TRUE(ends_with(bag_time_text(1'500'000'000), ".500000000 (1.500000000)"));
  EXPECT_EQ(gap_text(2'500'000'000), "2.5 s");
  EXPECT_EQ(gap_text(static_cast<std::uint64_t>(kMax)), "9.22e+09 s (292 years)");
}

}  // namespace
}  // namespace icosa::components::recorder
