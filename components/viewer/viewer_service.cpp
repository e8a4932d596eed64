#include "components/viewer/viewer_service.hpp"

#include <chrono>
#include <cstdlib>

#include "components/recorder/raw_topic_reader.hpp"
#include "components/runtime/participant.hpp"
#include "components/viewer/bag_scene_source.hpp"
#include "components/viewer/sample_feed.hpp"
#include "components/viewer/scene_model.hpp"
#include "sim/config/config_directory.hpp"

namespace icosa::components::viewer {
namespace {

constexpr auto kStatusPeriod = std::chrono::milliseconds(250);

std::vector<Channel> viewer_channels() {
  const std::string object = R"({"type":"object"})";
  return {
      {kSceneChannel, "/scene", "json", "foxglove.SceneUpdate",
       R"({"type":"object","properties":{"deletions":{"type":"array"},"entities":{"type":"array"}}})"},
      {kMetricsChannel, "/icosa/metrics", "json", "icosa.Metrics",
       R"({"type":"object","properties":{"sim_time_s":{"type":"number"},"robots":{"type":"array"},"score":{}}})"},
      {kPlaybackChannel, "/icosa/playback", "json", "icosa.Playback", object}};
}

std::uint64_t now_ns() { return static_cast<std::uint64_t>(recorder::receive_time_ns()); }

}  // namespace

std::filesystem::path default_web_root() {
  if (const char* dir = std::getenv("ICOSA_VIEWER_DIR"); dir != nullptr && *dir != '\0') return dir;
  return sim::config::shared_data_directory() / "viewer";
}

ViewerService::ViewerService(ViewerOptions options,
                             std::shared_ptr<runtime::Participant> participant)
    : options_(std::move(options)),
      participant_(std::move(participant)),
      model_(std::make_unique<SceneModel>()) {
  if (options_.server.web_root.empty()) options_.server.web_root = default_web_root();
  if (options_.bag) {
    bag_ = std::make_unique<BagSceneSource>(*options_.bag, *model_, model_mutex_);
  } else {
    live_feed_ = std::make_unique<SampleFeed>(*model_);
    for (const auto& name : viewed_topics()) {
      readers_.push_back(std::make_unique<recorder::RawTopicReader>(
          *participant_, *runtime::find_topic(name),
          [this, name](std::int64_t, std::span<const std::uint8_t> cdr) {
            std::lock_guard lock(model_mutex_);
            live_feed_->feed(name, cdr);
          }));
    }
  }
  server_ = std::make_unique<FoxgloveServer>(
      options_.server, viewer_channels(),
      [this](std::uint32_t channel) -> std::optional<std::string> {
        if (channel == kSceneChannel) {
          std::lock_guard lock(model_mutex_);
          return model_->full_scene().dump();
        }
        if (channel == kPlaybackChannel) return playback_status().dump();
        return std::nullopt;
      },
      [this](const nlohmann::json& op) { on_client_op(op); });
  ticker_ = std::thread([this] { tick_loop(); });
}

ViewerService::~ViewerService() {
  stopping_ = true;
  ticker_.join();
  readers_.clear();
  server_.reset();
  bag_.reset();
}

unsigned short ViewerService::port() const { return server_->port(); }
std::size_t ViewerService::clients() const { return server_->clients(); }

nlohmann::json ViewerService::playback_status() const {
  if (bag_) return bag_->status();
  return {{"mode", "live"},    {"bag", ""},       {"duration_s", 0.0},
          {"position_s", 0.0}, {"playing", true}, {"rate", 1.0}};
}

void ViewerService::on_client_op(const nlohmann::json& op) {
  if (!bag_) return;
  const std::string name = op["op"].get<std::string>();
  if (name == "icosa.seek" && op.contains("position_s") && op["position_s"].is_number()) {
    bag_->seek(op["position_s"].get<double>());
  } else if (name == "icosa.pause") {
    bag_->pause();
  } else if (name == "icosa.play") {
    bag_->play();
  }
}

void ViewerService::tick_loop() {
  const auto period = std::chrono::duration<double>(1.0 / options_.scene_rate_hz);
  auto next_status = std::chrono::steady_clock::now();
  while (!stopping_) {
    std::this_thread::sleep_for(period);
    const std::uint64_t stamp = bag_ ? static_cast<std::uint64_t>(bag_->position_ns()) : now_ns();
    std::optional<nlohmann::json> update;
    std::optional<nlohmann::json> metrics;
    const bool status_due = std::chrono::steady_clock::now() >= next_status;
    {
      std::lock_guard lock(model_mutex_);
      update = model_->take_scene_update();
      if (status_due) metrics = model_->metrics();
    }
    if (update) server_->broadcast(kSceneChannel, stamp, update->dump());
    if (status_due) {
      next_status = std::chrono::steady_clock::now() + kStatusPeriod;
      server_->broadcast(kMetricsChannel, stamp, metrics->dump());
      server_->broadcast(kPlaybackChannel, stamp, playback_status().dump());
    }
  }
}

}  // namespace icosa::components::viewer
