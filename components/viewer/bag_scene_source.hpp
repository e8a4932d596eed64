#pragma once

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

namespace icosa::recorder {
class BagReader;
}

namespace icosa::viewer {

class SampleFeed;
class SceneModel;

// Plays a bag into the scene model with its recorded timing, for `icosa view --bag`: starts
// playing, pauses at the end; seek() rebuilds the scene at any time (tracks included) by
// feeding everything before it at once. The model is touched under `model_mutex` only.
class BagSceneSource {
 public:
  BagSceneSource(const std::filesystem::path& bag, SceneModel& model, std::mutex& model_mutex);
  ~BagSceneSource();

  void seek(double position_s);
  void pause();
  void play();
  // {"mode": "bag", "bag", "duration_s", "position_s", "playing", "rate"}.
  nlohmann::json status() const;
  // ns since the Unix epoch of the bag message last fed (the bag's clock).
  std::int64_t position_ns() const { return position_ns_.load(); }

 private:
  void run();
  void rebuild_until(std::int64_t until_ns);

  std::filesystem::path file_;
  std::unique_ptr<recorder::BagReader> reader_;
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
  std::thread thread_;
};

}  // namespace icosa::viewer
