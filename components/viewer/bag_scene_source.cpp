#include "components/viewer/bag_scene_source.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "components/recorder/bag_reader.hpp"
#include "components/viewer/sample_feed.hpp"
#include "components/viewer/scene_model.hpp"

namespace icosa::components::viewer {
namespace {
using SteadyClock = std::chrono::steady_clock;
constexpr auto kPollPeriod = std::chrono::milliseconds(20);
}  // namespace

BagSceneSource::BagSceneSource(const std::filesystem::path& bag, SceneModel& model,
                               std::mutex& model_mutex)
    : file_(bag),
      reader_(std::make_unique<recorder::BagReader>(bag)),
      timeline_(
          recorder::BagTimeline::of(*reader_, recorder::max_gap_ns_of(recorder::kDefaultMaxGapS))),
      feed_(std::make_unique<SampleFeed>(model)),
      model_mutex_(model_mutex),
      model_(model) {
  for (const auto& topic : reader_->topics()) topic_names_[topic.id] = topic.name;
  const auto summary = reader_->summary();
  start_ns_ = summary.start_ns;
  end_ns_ = summary.end_ns;
  position_ns_ = start_ns_;
  thread_ = std::thread([this] { run(); });
}

BagSceneSource::~BagSceneSource() {
  {
    std::lock_guard lock(command_mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void BagSceneSource::seek(double position_s) {
  if (std::isnan(position_s)) return;  // a client's nonsense: nothing to seek to
  // Clamped in seconds of play time before the cast: a huge position would overflow int64.
  const double duration_s = static_cast<double>(timeline_.duration_ns()) * 1e-9;
  const double at_s = std::clamp(position_s, 0.0, duration_s);
  const auto target = timeline_.timestamp_at(static_cast<std::int64_t>(at_s * 1e9));
  {
    std::lock_guard lock(command_mutex_);
    seek_to_ = target ? std::min(*target, end_ns_) : end_ns_;
  }
  wake_.notify_all();
}

void BagSceneSource::pause() {
  playing_ = false;
  wake_.notify_all();
}

void BagSceneSource::play() {
  {
    std::lock_guard lock(command_mutex_);
    if (position_ns_ >= end_ns_) seek_to_ = start_ns_;  // play at the end starts over
  }
  playing_ = true;
  wake_.notify_all();
}

nlohmann::json BagSceneSource::status() const {
  nlohmann::json status = {
      {"mode", "bag"},
      {"bag", file_.string()},
      {"duration_s", static_cast<double>(timeline_.duration_ns()) * 1e-9},
      {"position_s", static_cast<double>(timeline_.play_ns(position_ns_.load())) * 1e-9},
      {"playing", playing_.load()},
      {"rate", 1.0}};
  std::lock_guard lock(command_mutex_);
  if (!error_.empty()) status["error"] = error_;
  return status;
}

void BagSceneSource::rebuild_until(std::int64_t until_ns) {
  std::lock_guard lock(model_mutex_);
  model_.clear_dynamic();
  auto cursor = reader_->messages_before(until_ns, {});
  while (auto message = cursor.next()) feed_->feed(topic_names_[message->topic_id], message->data);
  position_ns_ = until_ns;
}

void BagSceneSource::run() {
  try {
    play_from_position();
  } catch (const std::exception& error) {
    // A bag that went bad while it plays (a damaged page, a row that no longer reads): the
    // viewer stays up with what it has shown, and says why playback stopped.
    std::fprintf(stderr, "icosa view: %s: playback stopped: %s\n", file_.string().c_str(),
                 error.what());
    std::lock_guard lock(command_mutex_);
    error_ = error.what();
    playing_ = false;
  }
}

void BagSceneSource::play_from_position() {
  for (;;) {
    // From position_ns_: anchor the bag's play time to the wall clock and feed in order.
    auto cursor = reader_->messages(position_ns_, {});
    const std::int64_t anchor_play_ns = timeline_.play_ns(position_ns_);
    const auto anchor_wall = SteadyClock::now();
    bool restart = false;
    std::optional<recorder::BagMessage> message = cursor.next();
    while (!restart) {
      std::unique_lock lock(command_mutex_);
      if (stopping_) return;
      if (seek_to_) {
        const std::int64_t target = *seek_to_;
        seek_to_.reset();
        lock.unlock();
        rebuild_until(target);
        restart = true;
        break;
      }
      if (!playing_ || !message) {
        if (!message) {
          playing_ = false;
          position_ns_ = end_ns_;
        }
        wake_.wait_for(lock, kPollPeriod);
        if (playing_ && !message) restart = true;  // play() from the end: seek_to_ is set
        if (playing_ && message && !seek_to_) restart = true;  // resumed: re-anchor
        continue;
      }
      const auto due = anchor_wall + std::chrono::nanoseconds(
                                         timeline_.play_ns(message->timestamp_ns) - anchor_play_ns);
      if (SteadyClock::now() < due) {
        wake_.wait_until(lock, std::min(due, SteadyClock::now() + kPollPeriod));
        continue;
      }
      lock.unlock();
      {
        std::lock_guard model_lock(model_mutex_);
        feed_->feed(topic_names_[message->topic_id], message->data);
      }
      position_ns_ = message->timestamp_ns;
      message = cursor.next();
    }
  }
}

}  // namespace icosa::components::viewer
