#pragma once

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

#include "components/recorder/bag_timeline.hpp"

namespace icosa::components::recorder {
class BagReader;
}

namespace icosa::components::viewer {

class SampleFeed;
class SceneModel;

// Plays a bag into the scene model with its recorded timing, for `icosa view --bag`: starts
// playing, pauses at the end; seek() rebuilds the scene at any time (tracks included) by
// feeding everything before it at once. The model is touched under `model_mutex` only.
// Positions and the duration are in play time (recorder::BagTimeline: a gap longer than
// kDefaultMaxGapS plays as that long), so a bag with a stray timestamp decades away neither
// stalls nor overflows. A bag that goes bad while it plays (a damaged page) stops playback
// with its error in status(); the viewer goes on.
class BagSceneSource {
 public:
  BagSceneSource(const std::filesystem::path& bag, SceneModel& model, std::mutex& model_mutex);
  ~BagSceneSource();

  void seek(double position_s);
  void pause();
  void play();
  // {"mode": "bag", "bag", "duration_s", "position_s", "playing", "rate"}, and "error" once the
  // bag could not be read further.
  nlohmann::json status() const;
  // ns since the Unix epoch of the bag message last fed (the bag's clock).
  std::int64_t position_ns() const { return position_ns_.load(); }

 private:
  void run();
  void play_from_position();
  void rebuild_until(std::int64_t until_ns);

  std::filesystem::path file_;
  std::unique_ptr<recorder::BagReader> reader_;
  recorder::BagTimeline timeline_;  // after reader_: built from it
  std::unique_ptr<SampleFeed> feed_;
  std::map<std::int64_t, std::string> topic_names_;  // by bag topic id
  std::mutex& model_mutex_;
  SceneModel& model_;
  std::int64_t start_ns_ = 0, end_ns_ = 0;
  std::atomic<std::int64_t> position_ns_{0};
  std::atomic<bool> playing_{true};

  mutable std::mutex command_mutex_;
  std::condition_variable wake_;
  std::optional<std::int64_t> seek_to_;
  bool paused_changed_ = false;
  bool stopping_ = false;
  std::string error_;  // under command_mutex_
  std::thread thread_;
};

}  // namespace icosa::components::viewer
