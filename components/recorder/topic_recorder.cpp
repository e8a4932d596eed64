#include "components/recorder/topic_recorder.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <nlohmann/json.hpp>

#include "components/recorder/bag_writer.hpp"
#include "components/recorder/raw_topic_reader.hpp"

namespace icosa::components::recorder {

std::string qos_yaml(runtime::QosPreset preset) {
  const runtime::QosDescription words = runtime::describe(preset);
  return "- preset: " + std::string(runtime::to_string(preset)) +
         "\n  reliability: " + words.reliability + "\n  durability: " + words.durability +
         "\n  history: " + words.history + "\n";
}

TopicRecorder::TopicRecorder(runtime::Participant& participant,
                             const std::vector<const runtime::TopicInfo*>& topics,
                             const std::filesystem::path& bag, bool overwrite)
    : writer_(std::make_unique<BagWriter>(bag, overwrite)),
      received_(std::make_unique<std::atomic<std::uint64_t>[]>(topics.size())) {
  for (const runtime::TopicInfo* topic : topics) {
    names_.emplace_back(topic->name);
    topic_ids_.push_back(writer_->add_topic(BagTopic{
        0, std::string(topic->name), std::string(topic->type_name), "cdr", qos_yaml(topic->qos)}));
  }
  writer_->commit();
  drainer_ = std::thread([this] { drain_loop(); });
  for (std::size_t i = 0; i < topics.size(); ++i) {
    readers_.push_back(std::make_unique<RawTopicReader>(
        participant, *topics[i],
        [this, i](std::int64_t receive_ns, std::span<const std::uint8_t> cdr) {
          enqueue(i, receive_ns, cdr.data(), cdr.size());
        }));
  }
}

TopicRecorder::~TopicRecorder() { stop(); }

void TopicRecorder::enqueue(std::size_t topic_index, std::int64_t receive_ns,
                            const std::uint8_t* data, std::size_t size) {
  received_[topic_index].fetch_add(1);
  std::lock_guard lock(mutex_);
  queue_.push_back(
      Pending{topic_ids_[topic_index], receive_ns, std::vector<std::uint8_t>(data, data + size)});
}

void TopicRecorder::drain_loop() {
  std::vector<Pending> batch;
  const auto period = std::chrono::duration<double>(kCommitPeriodS);
  for (bool last = false; !last;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait_for(lock, period, [this] { return stopping_; });
      last = stopping_;
      batch.swap(queue_);
    }
    for (const Pending& sample : batch) {
      writer_->write(sample.topic_id, sample.receive_ns, sample.data);
      // The earliest and the latest: the wall clock may step back while it records.
      first_ns_ = any_written_ ? std::min(first_ns_, sample.receive_ns) : sample.receive_ns;
      last_ns_ = any_written_ ? std::max(last_ns_, sample.receive_ns) : sample.receive_ns;
      any_written_ = true;
    }
    writer_->commit();
    written_.fetch_add(batch.size());
    batch.clear();
  }
}

void TopicRecorder::stop() {
  if (stopped_) return;
  stopped_ = true;
  readers_.clear();  // no listener runs once its reader is gone
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  drainer_.join();
  writer_->close(metadata_json());
}

std::vector<TopicRecorder::TopicCount> TopicRecorder::counts() const {
  std::vector<TopicCount> counts;
  for (std::size_t i = 0; i < names_.size(); ++i) {
    counts.push_back(TopicCount{names_[i], received_[i].load()});
  }
  return counts;
}

std::string TopicRecorder::metadata_json() const {
  nlohmann::ordered_json topics = nlohmann::ordered_json::array();
  for (const auto& count : counts()) {
    topics.push_back({{"name", count.name}, {"message_count", count.samples}});
  }
  // last >= first; unsigned, as any two int64 are at most 2^64 - 1 apart (capped to int64).
  const std::uint64_t span =
      static_cast<std::uint64_t>(last_ns_) - static_cast<std::uint64_t>(first_ns_);
  const auto duration_ns = static_cast<std::int64_t>(
      std::min<std::uint64_t>(span, std::numeric_limits<std::int64_t>::max()));
  return nlohmann::ordered_json{{"storage_identifier", "sqlite3"},  {"recorder", "icosa record"},
                                {"starting_time_ns", first_ns_},    {"duration_ns", duration_ns},
                                {"message_count", written_.load()}, {"topics", topics}}
      .dump(2);
}

}  // namespace icosa::components::recorder
