#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace icosa::components::viewer {

// One stream of messages the server offers (a Foxglove "channel").
struct Channel {
  std::uint32_t id = 0;
  std::string topic;        // "/scene"
  std::string encoding;     // "json"
  std::string schema_name;  // "foxglove.SceneUpdate"
  std::string schema;       // a JSON Schema, as text
};

struct ServerOptions {
  std::string host = "127.0.0.1";
  unsigned short port = 8765;      // Foxglove's default; 0 picks a free port
  std::filesystem::path web_root;  // the viewer page; `/vendor/` serves its node_modules
  std::string name = "icosa view";
};

// An HTTP and WebSocket server on one port (Boost.Beast, one I/O thread). HTTP GETs serve the
// files of web_root; a WebSocket asking for the subprotocol foxglove.websocket.v1 speaks the
// Foxglove WebSocket protocol (JSON ops serverInfo, advertise, subscribe, unsubscribe; binary
// message data 0x01 | u32 subscription id | u64 ns | payload), so the page, Foxglove and
// Lichtblick connect alike.
class FoxgloveServer {
 public:
  // What a client that just subscribed to a channel gets first (the whole scene), if anything.
  using InitialMessage = std::function<std::optional<std::string>(std::uint32_t channel_id)>;
  // Client ops outside the protocol (the page's "icosa.seek", ...).
  using ClientOp = std::function<void(const nlohmann::json& op)>;

  // Binds and starts serving; throws std::runtime_error when the address cannot be bound.
  FoxgloveServer(ServerOptions options, std::vector<Channel> channels, InitialMessage initial,
                 ClientOp on_op);
  ~FoxgloveServer();
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  unsigned short port() const;
  // Sends to every client subscribed to the channel (from any thread). A client that has more
  // than a few seconds of messages queued misses this one rather than growing without bound.
  void broadcast(std::uint32_t channel_id, std::uint64_t timestamp_ns, const std::string& payload);
  std::size_t clients() const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace icosa::components::viewer
