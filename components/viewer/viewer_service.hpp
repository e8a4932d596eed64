#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "components/viewer/foxglove_server.hpp"

namespace icosa::components::runtime {
class Participant;
}
namespace icosa::components::recorder {
class RawTopicReader;
}

namespace icosa::components::viewer {

class BagSceneSource;
class SampleFeed;
class SceneModel;

// Channel ids the viewer advertises.
inline constexpr std::uint32_t kSceneChannel = 1;     // "/scene", foxglove.SceneUpdate
inline constexpr std::uint32_t kMetricsChannel = 2;   // "/icosa/metrics", icosa.Metrics
inline constexpr std::uint32_t kPlaybackChannel = 3;  // "/icosa/playback", icosa.Playback

struct ViewerOptions {
  ServerOptions server;
  std::optional<std::filesystem::path> bag;  // none: live from the domain
  double scene_rate_hz = 20.0;               // SceneUpdates per second at most
};

// `icosa view`: the scene model fed live from the domain (a raw reader per viewed topic) or
// from a bag, served by a FoxgloveServer. A ticker thread sends what changed at scene_rate_hz,
// metrics and the playback state at 4 Hz; a client that subscribes gets the whole scene first.
class ViewerService {
 public:
  // `participant` is required live, unused with a bag.
  ViewerService(ViewerOptions options, std::shared_ptr<runtime::Participant> participant);
  ~ViewerService();

  unsigned short port() const;
  std::size_t clients() const;

 private:
  void tick_loop();
  void on_client_op(const nlohmann::json& op);
  nlohmann::json playback_status() const;

  ViewerOptions options_;
  std::shared_ptr<runtime::Participant> participant_;
  std::mutex model_mutex_;
  std::unique_ptr<SceneModel> model_;
  std::unique_ptr<SampleFeed> live_feed_;
  std::vector<std::unique_ptr<recorder::RawTopicReader>> readers_;
  std::unique_ptr<BagSceneSource> bag_;
  std::unique_ptr<FoxgloveServer> server_;
  std::atomic<bool> stopping_{false};
  std::thread ticker_;
};

// The viewer page's files: $ICOSA_VIEWER_DIR, else share/icosa/viewer of the prefix.
std::filesystem::path default_web_root();

}  // namespace icosa::components::viewer
