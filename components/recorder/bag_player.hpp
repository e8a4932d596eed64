#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "components/runtime/participant.hpp"

namespace icosa::recorder {

class BagReader;
class RawTopicWriter;

struct PlayOptions {
  double rate = 1.0;                // 2: twice as fast
  bool loop = false;                // start again at the end, until stopped
  std::vector<std::string> topics;  // empty: every topic of the bag
  double start_offset_s = 0.0;      // skip this much of the bag's start
  // Replay the recorded `clock` samples. Off by default: a bag played beside a live world (or
  // any clock source) would make its sim time jump back and forth.
  bool clock = false;
  double delay_s = 0.5;  // after creating the writers, for discovery to match readers
};

struct PlayProgress {
  double position_s = 0.0;  // in the bag, from its first message
  double duration_s = 0.0;
  std::uint64_t published = 0;
  int pass = 1;  // with loop: which time through the bag
};

struct PlayStats {
  std::uint64_t published = 0;
  // How late each sample went out against its recorded time (scaled by the rate) [us]; with
  // --loop, over the last pass through the bag.
  double lateness_median_us = 0.0;
  double lateness_p99_us = 0.0;
  double lateness_max_us = 0.0;
};

// Republishes a bag's samples with their recorded spacing. Topics are published with their
// catalog presets; latched topics' samples before the start offset go out first, so late
// joiners still get the mission's POIs and world map.
class BagPlayer {
 public:
  // Throws std::runtime_error for a bag that cannot be read, a --topics name the bag lacks, or
  // --clock with no recorded clock.
  BagPlayer(runtime::Participant& participant, const std::filesystem::path& bag,
            PlayOptions options);
  ~BagPlayer();

  // Plays to the end (with loop: until `stop`); `stop` is polled at least every 50 ms and
  // `progress` called every 250 ms.
  PlayStats play(const std::function<bool()>& stop,
                 const std::function<void(const PlayProgress&)>& progress);

  double duration_s() const;
  // Topics it publishes, and bag topics it cannot (not in the catalog, or another type).
  std::vector<std::string> played_topics() const;
  const std::vector<std::string>& skipped_topics() const { return skipped_; }

 private:
  std::uint64_t publish_latched_before(std::int64_t before_ns);
  RawTopicWriter& writer_of(std::int64_t bag_topic_id) const;

  std::unique_ptr<BagReader> reader_;
  PlayOptions options_;
  std::vector<std::unique_ptr<RawTopicWriter>> writers_;
  std::vector<RawTopicWriter*> writer_of_;  // by bag topic id; null for topics not played
  std::vector<std::int64_t> played_ids_, latched_ids_;
  std::vector<std::string> skipped_;
  std::int64_t start_ns_ = 0, end_ns_ = 0;
};

}  // namespace icosa::recorder
