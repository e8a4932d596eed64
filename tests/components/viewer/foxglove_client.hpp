#pragma once

// A Foxglove WebSocket client for tests (Boost.Beast, blocking): the handshake with the
// foxglove.websocket.v1 subprotocol, JSON ops and binary message frames.
#include <gtest/gtest.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace icosa::components::viewer {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

// A Foxglove client: handshake, then JSON ops and binary messages.
class FoxgloveClient {
 public:
  explicit FoxgloveClient(unsigned short port) : ws_(io_) {
    tcp::resolver resolver(io_);
    asio::connect(ws_.next_layer(), resolver.resolve("127.0.0.1", std::to_string(port)));
    ws_.set_option(websocket::stream_base::decorator([](websocket::request_type& request) {
      request.set(http::field::sec_websocket_protocol, "foxglove.websocket.v1");
    }));
    ws_.handshake(response_, "127.0.0.1", "/");
  }
  std::string subprotocol() const {
    return std::string(response_[http::field::sec_websocket_protocol]);
  }
  // The next frame: text as is, binary as its bytes.
  std::pair<bool, std::string> read() {
    beast::flat_buffer buffer;
    ws_.read(buffer);
    return {ws_.got_text(), beast::buffers_to_string(buffer.data())};
  }
  nlohmann::json read_op() {
    const auto [text, body] = read();
    EXPECT_TRUE(text);
    return nlohmann::json::parse(body);
  }
  void send(const nlohmann::json& op) { send_text(op.dump()); }
  void send_text(const std::string& text) {
    ws_.text(true);
    ws_.write(asio::buffer(text));
  }
  // Reads binary messages until `accept` takes one's payload (up to `limit` frames).
  bool read_message_until(std::uint32_t subscription,
                          const std::function<bool(const nlohmann::json&)>& accept,
                          int limit = 400) {
    for (int i = 0; i < limit; ++i) {
      const auto [text, body] = read();
      if (text) continue;
      EXPECT_GE(body.size(), 13u);
      EXPECT_EQ(static_cast<std::uint8_t>(body[0]), 0x01);
      std::uint32_t id = 0;
      for (int b = 0; b < 4; ++b)
        id |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(body[1 + b])) << (8 * b);
      if (id != subscription) continue;
      if (accept(nlohmann::json::parse(body.substr(13)))) return true;
    }
    return false;
  }

 private:
  asio::io_context io_;
  websocket::stream<tcp::socket> ws_;
  websocket::response_type response_;
};

// One HTTP GET on a new connection; the target is sent as given (not normalised).
inline http::response<http::string_body> http_get(unsigned short port, const std::string& target) {
  asio::io_context io;
  tcp::socket socket(io);
  tcp::resolver resolver(io);
  asio::connect(socket, resolver.resolve("127.0.0.1", std::to_string(port)));
  http::request<http::empty_body> request{http::verb::get, target, 11};
  request.set(http::field::host, "127.0.0.1");
  http::write(socket, request);
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  http::read(socket, buffer, response);
  return response;
}

}  // namespace icosa::components::viewer
