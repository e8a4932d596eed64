#include "components/recorder/bag_timeline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>

#include "components/recorder/bag_error.hpp"
#include "components/recorder/bag_reader.hpp"

namespace icosa::components::recorder {
namespace {

constexpr std::int64_t kInt64Max = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kNsPerS = 1'000'000'000;

// b - a for a <= b, exact for any two int64.
std::uint64_t distance(std::int64_t a, std::int64_t b) {
  return static_cast<std::uint64_t>(b) - static_cast<std::uint64_t>(a);
}

// a + b, saturated at int64's max (a >= 0).
std::int64_t saturating_add(std::int64_t a, std::uint64_t b) {
  const auto room = static_cast<std::uint64_t>(kInt64Max - a);
  return b >= room ? kInt64Max : a + static_cast<std::int64_t>(b);
}

}  // namespace

BagTimeline::BagTimeline(std::int64_t max_gap_ns)
    : max_gap_ns_(std::max<std::int64_t>(max_gap_ns, 1)) {}

BagTimeline BagTimeline::of(BagReader& reader, std::int64_t max_gap_ns) {
  BagTimeline timeline(max_gap_ns);
  auto cursor = reader.timestamps();
  while (auto message = cursor.next()) timeline.add(message->topic_id, message->timestamp_ns);
  return timeline;
}

void BagTimeline::add(std::int64_t topic_id, std::int64_t timestamp_ns) {
  if (messages_++ == 0) {
    first_ns_ = last_ns_ = timestamp_ns;
    last_topic_id_ = topic_id;
    segments_.push_back({timestamp_ns, 0});
    return;
  }
  timestamp_ns = std::max(timestamp_ns, last_ns_);
  const std::uint64_t gap = distance(last_ns_, timestamp_ns);
  longest_gap_ns_ = std::max(longest_gap_ns_, gap);
  if (gap > static_cast<std::uint64_t>(max_gap_ns_)) {
    end_play_ns_ = saturating_add(end_play_ns_, static_cast<std::uint64_t>(max_gap_ns_));
    segments_.push_back({timestamp_ns, end_play_ns_});
    gaps_.push_back({topic_id, timestamp_ns, gap, last_topic_id_});
  } else {
    end_play_ns_ = saturating_add(end_play_ns_, gap);
  }
  last_ns_ = timestamp_ns;
  last_topic_id_ = topic_id;
}

std::uint64_t BagTimeline::span_ns() const { return distance(first_ns_, last_ns_); }

std::int64_t BagTimeline::play_ns(std::int64_t timestamp_ns) const {
  if (messages_ == 0 || timestamp_ns <= first_ns_) return 0;
  if (timestamp_ns > last_ns_) {
    return saturating_add(end_play_ns_, std::min(distance(last_ns_, timestamp_ns),
                                                 static_cast<std::uint64_t>(max_gap_ns_)));
  }
  // The last segment that starts at or before the timestamp.
  const auto after = std::upper_bound(
      segments_.begin(), segments_.end(), timestamp_ns,
      [](std::int64_t t, const Segment& segment) { return t < segment.timestamp_ns; });
  const auto segment = std::prev(after);
  const std::int64_t at =
      saturating_add(segment->play_ns, distance(segment->timestamp_ns, timestamp_ns));
  // A timestamp inside a shortened gap (no message has it) plays no later than the gap's end.
  return after == segments_.end() ? std::min(at, end_play_ns_) : std::min(at, after->play_ns);
}

std::optional<std::int64_t> BagTimeline::timestamp_at(std::int64_t play_ns) const {
  if (messages_ == 0 || play_ns > end_play_ns_) return std::nullopt;
  if (play_ns <= 0) return first_ns_;
  // The last segment that starts playing at or before play_ns.
  const auto after =
      std::upper_bound(segments_.begin(), segments_.end(), play_ns,
                       [](std::int64_t p, const Segment& segment) { return p < segment.play_ns; });
  const auto segment = std::prev(after);
  const auto into = static_cast<std::uint64_t>(play_ns - segment->play_ns);
  // Where this segment ends: its last message, the gap before the next segment back from that
  // segment's start (segment k > 0 follows gap k - 1).
  const std::int64_t end_ns =
      after == segments_.end()
          ? last_ns_
          : static_cast<std::int64_t>(
                static_cast<std::uint64_t>(after->timestamp_ns) -
                gaps_[static_cast<std::size_t>(after - segments_.begin()) - 1].length_ns);
  if (into <= distance(segment->timestamp_ns, end_ns)) {
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(segment->timestamp_ns) + into);
  }
  // Inside the shortened gap after this segment: from the next segment's first message.
  return after == segments_.end() ? std::nullopt : std::optional(after->timestamp_ns);
}

std::int64_t max_gap_ns_of(double max_gap_s) {
  if (!(max_gap_s > 0.0) || !(max_gap_s <= kMaxMaxGapS)) {
    char text[160];
    std::snprintf(text, sizeof text, "--max-gap must be more than 0 and at most %.0f s (not %g)",
                  kMaxMaxGapS, max_gap_s);
    throw BagError(text);
  }
  return std::max<std::int64_t>(1, std::llround(max_gap_s * 1e9));
}

std::string bag_time_text(std::int64_t ns) {
  // Floor division for the calendar (the fraction counts forward from a whole second) ...
  std::int64_t seconds = ns / kNsPerS;
  std::int64_t fraction = ns % kNsPerS;
  if (fraction < 0) {
    fraction += kNsPerS;
    --seconds;
  }
  char calendar[64] = "?";
  const std::time_t t = static_cast<std::time_t>(seconds);
  std::tm local{};
  if (localtime_r(&t, &local) != nullptr) {
    std::strftime(calendar, sizeof calendar, "%b %e %Y %H:%M:%S", &local);
  }
  // ... a sign and the magnitude for the number, as a user writes it.
  const std::uint64_t magnitude =
      ns < 0 ? 0 - static_cast<std::uint64_t>(ns) : static_cast<std::uint64_t>(ns);
  char text[160];
  std::snprintf(text, sizeof text, "%s.%09lld (%s%llu.%09llu)", calendar,
                static_cast<long long>(fraction), ns < 0 ? "-" : "",
                static_cast<unsigned long long>(magnitude / kNsPerS),
                static_cast<unsigned long long>(magnitude % kNsPerS));
  return text;
}

std::string gap_text(std::uint64_t ns) {
  const double seconds = static_cast<double>(ns) * 1e-9;
  char text[64];
  if (seconds < 1e5) {
    std::snprintf(text, sizeof text, "%.1f s", seconds);
  } else {
    std::snprintf(text, sizeof text, "%.3g s (%.0f years)", seconds, seconds / 31'557'600.0);
  }
  return text;
}

}  // namespace icosa::components::recorder
