#include "components/recorder/bag_player.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "components/recorder/bag_error.hpp"
#include "components/recorder/bag_reader.hpp"
#include "components/recorder/raw_topic_writer.hpp"

namespace icosa::recorder {
namespace {

using SteadyClock = std::chrono::steady_clock;
constexpr auto kPollPeriod = std::chrono::milliseconds(50);
constexpr auto kProgressPeriod = std::chrono::milliseconds(250);

std::string bag_topic_names(const BagReader& reader) {
  std::string names;
  for (const auto& topic : reader.topics()) names += (names.empty() ? "" : ", ") + topic.name;
  return names.empty() ? "none" : names;
}

double percentile(std::vector<double>& values, double fraction) {
  if (values.empty()) return 0.0;
  const auto index = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(index), values.end());
  return values[index];
}

}  // namespace

BagPlayer::BagPlayer(runtime::Participant& participant, const std::filesystem::path& bag,
                     PlayOptions options)
    : reader_(std::make_unique<BagReader>(bag)), options_(std::move(options)) {
  if (!(options_.rate > 0.0) || !std::isfinite(options_.rate)) {
    throw BagError("--rate must be positive");
  }
  for (const auto& name : options_.topics) {
    if (reader_->find_topic(name) == nullptr) {
      throw BagError(bag.string() + ": has no topic '" + name + "' (it has " +
                     bag_topic_names(*reader_) + ")");
    }
  }
  if (options_.clock && reader_->find_topic("clock") == nullptr) {
    throw BagError(bag.string() + ": --clock: the bag has no recorded clock topic");
  }
  for (const auto& topic : reader_->topics()) {
    const bool chosen = options_.topics.empty() ||
                        std::find(options_.topics.begin(), options_.topics.end(), topic.name) !=
                            options_.topics.end();
    if (!chosen || (topic.name == "clock" && !options_.clock)) continue;
    const runtime::TopicInfo* info = runtime::find_topic(topic.name);
    if (info == nullptr || info->type_name != topic.type || topic.serialization_format != "cdr") {
      skipped_.push_back(topic.name + " (" + topic.type + ")");
      continue;
    }
    writers_.push_back(std::make_unique<RawTopicWriter>(participant, *info));
    const auto id = static_cast<std::size_t>(topic.id);
    if (writer_of_.size() <= id) writer_of_.resize(id + 1, nullptr);
    writer_of_[id] = writers_.back().get();
    played_ids_.push_back(topic.id);
    if (info->qos == runtime::QosPreset::latched) latched_ids_.push_back(topic.id);
  }
  const BagSummary summary = reader_->summary();
  start_ns_ = summary.start_ns;
  end_ns_ = summary.end_ns;
}

BagPlayer::~BagPlayer() = default;

double BagPlayer::duration_s() const { return static_cast<double>(end_ns_ - start_ns_) * 1e-9; }

std::vector<std::string> BagPlayer::played_topics() const {
  std::vector<std::string> names;
  for (const auto& writer : writers_) names.emplace_back(writer->topic().name);
  return names;
}

std::uint64_t BagPlayer::publish_latched_before(std::int64_t before_ns) {
  if (latched_ids_.empty()) return 0;
  std::uint64_t published = 0;
  auto cursor = reader_->messages_before(before_ns, latched_ids_);
  while (auto message = cursor.next())
    published += writer_of(message->topic_id).write(message->data);
  return published;
}

RawTopicWriter& BagPlayer::writer_of(std::int64_t bag_topic_id) const {
  return *writer_of_[static_cast<std::size_t>(bag_topic_id)];
}

PlayStats BagPlayer::play(const std::function<bool()>& stop,
                          const std::function<void(const PlayProgress&)>& progress) {
  PlayStats stats;
  if (played_ids_.empty()) return stats;
  std::this_thread::sleep_for(std::chrono::duration<double>(options_.delay_s));

  std::vector<double> lateness_us;  // of this pass (a looping player must not grow)
  const auto finish = [&] {
    stats.lateness_max_us =
        lateness_us.empty() ? 0.0 : *std::max_element(lateness_us.begin(), lateness_us.end());
    stats.lateness_p99_us = percentile(lateness_us, 0.99);
    stats.lateness_median_us = percentile(lateness_us, 0.5);
    return stats;
  };
  const auto offset_ns = static_cast<std::int64_t>(options_.start_offset_s * 1e9);
  const std::int64_t from_ns = start_ns_ + offset_ns;
  PlayProgress where{0.0, duration_s(), 0, 1};
  auto next_progress = SteadyClock::now();
  const auto report = [&](std::int64_t bag_ns) {
    if (SteadyClock::now() < next_progress) return;
    next_progress = SteadyClock::now() + kProgressPeriod;
    where.position_s = static_cast<double>(bag_ns - start_ns_) * 1e-9;
    where.published = stats.published;
    if (progress) progress(where);
  };
  for (bool again = true; again && !stop(); ++where.pass) {
    lateness_us.clear();
    stats.published += publish_latched_before(from_ns);
    const auto wall_start = SteadyClock::now();
    auto cursor = reader_->messages(from_ns, played_ids_);
    while (auto message = cursor.next()) {
      const auto due =
          wall_start + std::chrono::nanoseconds(static_cast<std::int64_t>(
                           static_cast<double>(message->timestamp_ns - from_ns) / options_.rate));
      while (SteadyClock::now() < due) {
        if (stop()) return finish();
        report(message->timestamp_ns);
        std::this_thread::sleep_until(std::min(due, SteadyClock::now() + kPollPeriod));
      }
      if (writer_of(message->topic_id).write(message->data)) {
        ++stats.published;
        lateness_us.push_back(
            std::chrono::duration<double, std::micro>(SteadyClock::now() - due).count());
      }
      report(message->timestamp_ns);
    }
    again = options_.loop;
  }
  where.position_s = duration_s();
  where.published = stats.published;
  if (progress) progress(where);
  return finish();
}

}  // namespace icosa::recorder
