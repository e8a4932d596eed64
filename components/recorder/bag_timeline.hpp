#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace icosa::components::recorder {

class BagReader;

// How long a gap between two consecutive messages of a bag may play, unless --max-gap says
// otherwise [s of bag time].
inline constexpr double kDefaultMaxGapS = 10.0;
// The largest --max-gap [s]: ~31.7 years, so that it fits in int64 ns with room to add.
inline constexpr double kMaxMaxGapS = 1e9;

// The time a bag plays in.
//
// A bag's timeline is its messages in timestamp order (ties in recording order), whatever the
// order of its rows. Timestamps are receive times from the recording machine's wall clock, so a
// clock step, a foreign tool, a hand edit or a damaged row can put a message decades away from
// the rest, after 2262 or before 1970 (any int64 is a valid timestamp). Played as recorded, such
// a gap stalls the player for years (or, with the old int64 arithmetic, overflowed into a burst).
//
// The rule: a gap between two consecutive messages longer than `max_gap` plays as `max_gap`;
// every other spacing plays as recorded. Shortening rather than refusing the bag keeps every
// sample playable and in order, and a real pause in a recording (a paused mission) still shows
// as a pause; the player prints one line per shortened gap (bag, topic and time of the message
// after it) and counts them at the end, and `icosa bag info` reports them before anyone plays.
// The gaps are those of the whole bag (all topics), so which topics are played does not change
// when a sample goes out.
//
// Play time is in ns from the first message. All arithmetic is unsigned or saturating: any
// int64 timestamps are safe.
class BagTimeline {
 public:
  struct Gap {
    std::int64_t topic_id = 0;           // of the message after the gap
    std::int64_t timestamp_ns = 0;       // that message's timestamp
    std::uint64_t length_ns = 0;         // the gap as recorded
    std::int64_t previous_topic_id = 0;  // of the message before it
    std::int64_t previous_ns() const {
      return static_cast<std::int64_t>(static_cast<std::uint64_t>(timestamp_ns) - length_ns);
    }
  };

  // `max_gap_ns` > 0.
  explicit BagTimeline(std::int64_t max_gap_ns);
  // Every message of `reader`.
  static BagTimeline of(BagReader& reader, std::int64_t max_gap_ns);

  // Adds the next message; timestamps must not decrease (one that does counts as a tie).
  void add(std::int64_t topic_id, std::int64_t timestamp_ns);

  std::uint64_t messages() const { return messages_; }
  std::int64_t max_gap_ns() const { return max_gap_ns_; }
  std::int64_t first_ns() const { return first_ns_; }
  std::int64_t last_ns() const { return last_ns_; }
  // last - first, as recorded.
  std::uint64_t span_ns() const;
  // Play time of the last message.
  std::int64_t duration_ns() const { return end_play_ns_; }
  // Play time of a message with this timestamp: 0 at or before the first; after the last (a bag
  // that grew since), the last's plus at most max_gap. Never decreases with the timestamp.
  std::int64_t play_ns(std::int64_t timestamp_ns) const;
  // The timestamp from which messages play at or after `play_ns` (for --start-offset); nullopt
  // past the last message.
  std::optional<std::int64_t> timestamp_at(std::int64_t play_ns) const;
  // The shortened gaps, in time order.
  const std::vector<Gap>& gaps() const { return gaps_; }
  // The longest gap as recorded (shortened or not).
  std::uint64_t longest_gap_ns() const { return longest_gap_ns_; }

 private:
  // A run of messages with no long gap: where it starts in the bag and in play time.
  struct Segment {
    std::int64_t timestamp_ns;
    std::int64_t play_ns;
  };
  std::int64_t max_gap_ns_;
  std::uint64_t messages_ = 0;
  std::int64_t first_ns_ = 0, last_ns_ = 0, end_play_ns_ = 0;
  std::int64_t last_topic_id_ = 0;
  std::uint64_t longest_gap_ns_ = 0;
  std::vector<Segment> segments_;
  std::vector<Gap> gaps_;
};

// Seconds [s] as --max-gap is given, in ns; throws BagError unless in (0, kMaxMaxGapS].
std::int64_t max_gap_ns_of(double max_gap_s);

// "Dec 17 2026 15:40:01.123456789 (1797608401.123456789)": local time as ros2 bag info shows
// it, then the seconds since the epoch; right for any int64, negative ones included.
std::string bag_time_text(std::int64_t ns);

// "0.5 s", "12.0 s", "7.22e+09 s (229 years)".
std::string gap_text(std::uint64_t ns);

}  // namespace icosa::components::recorder
