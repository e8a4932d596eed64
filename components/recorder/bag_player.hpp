#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "components/recorder/bag_timeline.hpp"
#include "components/recorder/bag_types.hpp"
#include "components/runtime/participant.hpp"

namespace icosa::components::runtime {
struct TopicInfo;
}  // namespace icosa::components::runtime

namespace icosa::components::recorder {

class BagReader;
class RawTopicWriter;

struct PlayOptions {
  double rate = 1.0;                // 2: twice as fast
  bool loop = false;                // start again at the end, until stopped
  std::vector<std::string> topics;  // empty: every topic of the bag
  double start_offset_s = 0.0;      // skip this much of the bag's start (in play time)
  // Replay the recorded `clock` samples. Off by default: a bag played beside a live world (or
  // any clock source) would make its sim time jump back and forth.
  bool clock = false;
  double delay_s = 0.5;  // after creating the writers, for discovery to match readers
  // A gap between two consecutive messages of the bag longer than this [s of bag time] plays
  // as this (BagTimeline): a bag whose timestamps jump neither stalls nor bursts.
  double max_gap_s = kDefaultMaxGapS;
};

struct PlayProgress {
  double position_s = 0.0;  // in play time, from the bag's first message
  double duration_s = 0.0;  // play time of the bag (its long gaps shortened)
  std::uint64_t published = 0;
  std::uint64_t undecodable = 0;
  int pass = 1;  // with loop: which time through the bag
};

struct PlayStats {
  std::uint64_t published = 0;
  // Samples whose bytes are no sample of their topic's type (truncated, no CDR, garbage): not
  // published; in all, and per topic name. With --loop, over every pass.
  std::uint64_t undecodable = 0;
  std::map<std::string, std::uint64_t> undecodable_by_topic;
  std::uint64_t refused = 0;  // decoded, but Fast DDS did not write them
  // How late each sample went out against its recorded time (scaled by the rate) [us]; with
  // --loop, over the last pass through the bag.
  double lateness_median_us = 0.0;
  double lateness_p99_us = 0.0;
  double lateness_max_us = 0.0;
};

// A bag topic the player does not publish: not an icosa topic, another type than icosa's, or
// not CDR. Its samples are counted, not read.
struct SkippedTopic {
  std::string name;
  std::string type;
  std::string reason;  // "not an icosa topic", "serialized as 'json', not 'cdr'"
  std::uint64_t samples = 0;
};

// Republishes a bag's samples with their recorded spacing, on the bag's timeline (BagTimeline:
// time order, long gaps shortened to --max-gap). Topics are published with their catalog
// presets; latched topics' samples before the start offset go out first, so late joiners still
// get the mission's POIs and world map. A sample that does not decode is dropped and counted,
// never published half-read.
class BagPlayer {
 public:
  // Throws BagError for a bag that cannot be read (BagReader), a --topics name the bag lacks or
  // that it has in a type or format icosa cannot play, a bag with nothing playable, --clock
  // with no recorded clock, and a rate, offset, delay or max gap that is no finite number in
  // range.
  BagPlayer(runtime::Participant& participant, const std::filesystem::path& bag,
            PlayOptions options);
  ~BagPlayer();

  // Plays to the end (with loop: until `stop`); `stop` is polled at least every 50 ms and
  // `progress` called every 250 ms. `warn` gets one line (naming the bag) the first time a
  // topic's sample does not decode.
  PlayStats play(const std::function<bool()>& stop,
                 const std::function<void(const PlayProgress&)>& progress,
                 const std::function<void(const std::string&)>& warn = {});

  // Play time of the whole bag [s].
  double duration_s() const;
  const BagTimeline& timeline() const { return timeline_; }
  // Topics it publishes, and bag topics it cannot (not in the catalog, or another type).
  std::vector<std::string> played_topics() const;
  const std::vector<SkippedTopic>& skipped_topics() const { return skipped_; }
  // One line each (naming the bag) about what it will not play as recorded: skipped topics and
  // shortened gaps (the first few, then how many more).
  std::vector<std::string> warnings() const;

 private:
  struct Played {
    RawTopicWriter* writer;
    std::string name;
  };
  // A bag topic chosen for play, with icosa's topic of its name.
  struct PlayedTopic {
    const BagTopic* topic;
    const runtime::TopicInfo* info;
  };
  class ProgressReport;

  // Throws BagError for an option out of range, a --topics name or the clock the bag lacks.
  void check_options() const;
  // The topics to play (options_.topics, or all but the clock); the others go to skipped_.
  std::vector<PlayedTopic> choose_topics();
  // Waits delay_s for discovery; false when `stop` asked first.
  bool wait_for_discovery(const std::function<bool()>& stop) const;
  // One pass through the bag from from_ns: whether it played any message, none when `stop`
  // asked while it waited.
  std::optional<bool> play_pass(std::int64_t from_ns, std::int64_t offset_ns,
                                const std::function<bool()>& stop,
                                const std::function<void(const std::string&)>& warn,
                                ProgressReport& report, PlayStats& stats,
                                std::vector<double>& lateness_us);
  static PlayStats with_lateness(PlayStats stats, std::vector<double>& lateness_us);
  std::uint64_t publish_latched_before(const std::optional<std::int64_t>& before_ns,
                                       PlayStats& stats,
                                       const std::function<void(const std::string&)>& warn);
  // Publishes one message; true when it went out.
  bool publish(const BagMessage& message, PlayStats& stats,
               const std::function<void(const std::string&)>& warn);
  std::string topic_name(std::int64_t bag_topic_id) const;

  std::filesystem::path bag_;
  std::unique_ptr<BagReader> reader_;
  PlayOptions options_;
  BagTimeline timeline_;
  std::vector<std::unique_ptr<RawTopicWriter>> writers_;
  // By bag topic id (any int64): the topics it plays.
  std::unordered_map<std::int64_t, Played> played_;
  std::vector<std::int64_t> played_ids_, latched_ids_;
  std::vector<SkippedTopic> skipped_;
};

}  // namespace icosa::components::recorder
