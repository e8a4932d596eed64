#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace icosa::components::viewer {

// A text message from a WebSocket client, checked against the Foxglove WebSocket protocol
// (v1): `subscribe` with subscriptions [{id, channelId}] of unsigned 32-bit integers,
// `unsubscribe` with subscriptionIds [u32], and this server's own extension ops, whose name
// starts with "icosa." and which carry any JSON object. Anything else is refused.
struct ClientMessage {
  enum class Kind { subscribe, unsubscribe, extension };
  struct Subscription {
    std::uint32_t id = 0;
    std::uint32_t channel_id = 0;
  };
  Kind kind = Kind::extension;
  std::vector<Subscription> subscriptions;      // subscribe
  std::vector<std::uint32_t> subscription_ids;  // unsubscribe
  nlohmann::json message;                       // the whole op, for an extension
};

// Why a client message was refused: one line, sent back to the client as a status message.
class ClientMessageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses and checks one client message; throws ClientMessageError naming the offending field.
ClientMessage parse_client_message(std::string_view text);

// The protocol's status message (level 0 info, 1 warning, 2 error), as text to send.
enum class StatusLevel { info = 0, warning = 1, error = 2 };
std::string status_message(StatusLevel level, const std::string& message);

}  // namespace icosa::components::viewer
