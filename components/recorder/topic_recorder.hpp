#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "components/runtime/participant.hpp"

namespace icosa::components::recorder {

class BagWriter;
class RawTopicReader;

// How often the recorder commits a batch: a killed recorder loses at most about this much.
inline constexpr double kCommitPeriodS = 0.2;

// The offered QoS of a preset as YAML (a bag's topics.offered_qos_profiles).
std::string qos_yaml(runtime::QosPreset preset);

// Records catalog topics into a new bag. DDS listener threads only copy each sample's bytes
// into a queue; one writer thread drains it into SQLite and commits every kCommitPeriodS, so a
// slow disk delays commits, never the listeners.
class TopicRecorder {
 public:
  struct TopicCount {
    std::string name;
    std::uint64_t samples = 0;
  };

  TopicRecorder(runtime::Participant& participant,
                const std::vector<const runtime::TopicInfo*>& topics,
                const std::filesystem::path& bag, bool overwrite = false);
  // Stops (see stop()).
  ~TopicRecorder();
  TopicRecorder(const TopicRecorder&) = delete;
  TopicRecorder& operator=(const TopicRecorder&) = delete;

  // Stops reading, writes what is queued, stores the metadata and closes the bag.
  void stop();
  // Samples received per topic so far, in the order of the topics given.
  std::vector<TopicCount> counts() const;
  std::uint64_t samples_written() const { return written_.load(); }

 private:
  struct Pending {
    std::int64_t topic_id;
    std::int64_t receive_ns;
    std::vector<std::uint8_t> data;
  };
  void enqueue(std::size_t topic_index, std::int64_t receive_ns, const std::uint8_t* data,
               std::size_t size);
  void drain_loop();
  std::string metadata_json() const;

  std::unique_ptr<BagWriter> writer_;
  std::vector<std::string> names_;
  std::vector<std::int64_t> topic_ids_;
  std::unique_ptr<std::atomic<std::uint64_t>[]> received_;
  std::atomic<std::uint64_t> written_{0};
  std::int64_t first_ns_ = 0, last_ns_ = 0;  // earliest and latest receive time written
  bool any_written_ = false;

  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<Pending> queue_;
  bool stopping_ = false;
  bool stopped_ = false;
  std::thread drainer_;
  std::vector<std::unique_ptr<RawTopicReader>> readers_;
};

}  // namespace icosa::components::recorder
