#include "components/viewer/foxglove_server.hpp"

#include "components/viewer/foxglove_client_message.hpp"
#include "components/viewer/web_path.hpp"

#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <deque>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace icosa::components::viewer {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

constexpr const char* kSubprotocol = "foxglove.websocket.v1";
constexpr std::size_t kMaxQueuedMessages = 400;  // about 10 s of scene updates at 20 Hz + metrics
constexpr std::uint8_t kMessageDataOpcode = 0x01;
constexpr std::size_t kMaxClientMessageBytes = 1 << 20;  // client ops are small JSON

std::string content_type(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  return "application/octet-stream";
}

bool asks_for_foxglove(const http::request<http::string_body>& request) {
  const auto protocols = request[http::field::sec_websocket_protocol];
  return std::string_view(protocols.data(), protocols.size()).find(kSubprotocol) !=
         std::string_view::npos;
}

}  // namespace

struct FoxgloveServer::Impl : std::enable_shared_from_this<FoxgloveServer::Impl> {
  class WebSocketSession;
  class HttpSession;

  ServerOptions options;
  std::vector<Channel> channels;
  InitialMessage initial;
  ClientOp on_op;
  asio::io_context io{1};
  tcp::acceptor acceptor{io};
  std::set<std::shared_ptr<WebSocketSession>> sessions;  // touched on the I/O thread only
  std::atomic<std::size_t> session_count{0};
  std::thread thread;

  void accept();
  std::string server_info() const;
  std::string advertise() const;
};

class FoxgloveServer::Impl::WebSocketSession
    : public std::enable_shared_from_this<FoxgloveServer::Impl::WebSocketSession> {
 public:
  WebSocketSession(tcp::socket socket, Impl& server) : ws_(std::move(socket)), server_(server) {}

  void start(http::request<http::string_body> request) {
    const bool foxglove = asks_for_foxglove(request);
    ws_.read_message_max(kMaxClientMessageBytes);
    ws_.set_option(
        websocket::stream_base::decorator([foxglove](websocket::response_type& response) {
          response.set(http::field::server, "icosa view");
          if (foxglove) response.set(http::field::sec_websocket_protocol, kSubprotocol);
        }));
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code error) {
      if (error) return;
      self->server_.sessions.insert(self);
      self->server_.session_count = self->server_.sessions.size();
      self->send_text(self->server_.server_info());
      self->send_text(self->server_.advertise());
      self->read();
    });
  }

  // Sends to this client's subscriptions of the channel.
  void deliver(std::uint32_t channel_id, std::uint64_t timestamp_ns, const std::string& payload) {
    for (const auto& [subscription, channel] : subscriptions_) {
      if (channel == channel_id) send_message(subscription, timestamp_ns, payload);
    }
  }

 private:
  void read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code error, std::size_t) {
      if (error) {
        self->close();
        return;
      }
      if (self->ws_.got_text()) self->on_text(beast::buffers_to_string(self->buffer_.data()));
      self->buffer_.consume(self->buffer_.size());
      self->read();
    });
  }

  void close() {
    server_.sessions.erase(shared_from_this());
    server_.session_count = server_.sessions.size();
  }

  // A bad message is answered with the protocol's status message; no client message can end
  // the server (the catch-all is the last line of defence behind parse_client_message's checks).
  void on_text(const std::string& text) {
    try {
      apply(parse_client_message(text));
    } catch (const std::exception& error) {
      send_text(status_message(StatusLevel::error, error.what()));
    }
  }

  void apply(const ClientMessage& op) {
    switch (op.kind) {
      case ClientMessage::Kind::subscribe:
        for (const auto& entry : op.subscriptions) subscribe(entry.id, entry.channel_id);
        break;
      case ClientMessage::Kind::unsubscribe:
        for (const auto id : op.subscription_ids) {
          if (subscriptions_.erase(id) == 0) {
            send_text(status_message(StatusLevel::warning,
                                     "unsubscribe: no subscription " + std::to_string(id)));
          }
        }
        break;
      case ClientMessage::Kind::extension:
        if (server_.on_op) server_.on_op(op.message);
        break;
    }
  }

  void subscribe(std::uint32_t subscription, std::uint32_t channel) {
    const bool known = std::any_of(server_.channels.begin(), server_.channels.end(),
                                   [&](const Channel& c) { return c.id == channel; });
    if (!known) {
      send_text(
          status_message(StatusLevel::error, "subscribe: no channel " + std::to_string(channel)));
      return;
    }
    if (subscriptions_.count(subscription) != 0) {
      send_text(status_message(
          StatusLevel::error,
          "subscribe: subscription id " + std::to_string(subscription) + " is already in use"));
      return;
    }
    subscriptions_[subscription] = channel;
    if (server_.initial) {
      if (auto first = server_.initial(channel)) send_message(subscription, 0, *first);
    }
  }

  void send_message(std::uint32_t subscription, std::uint64_t timestamp_ns,
                    const std::string& payload) {
    if (queue_.size() >= kMaxQueuedMessages) return;  // a stalled client misses messages
    auto frame = std::make_shared<std::string>(1 + 4 + 8 + payload.size(), '\0');
    (*frame)[0] = static_cast<char>(kMessageDataOpcode);
    for (int i = 0; i < 4; ++i)
      (*frame)[1 + i] = static_cast<char>((subscription >> (8 * i)) & 0xff);
    for (int i = 0; i < 8; ++i)
      (*frame)[5 + i] = static_cast<char>((timestamp_ns >> (8 * i)) & 0xff);
    std::copy(payload.begin(), payload.end(), frame->begin() + 13);
    enqueue(std::move(frame), true);
  }

  void send_text(const std::string& text) { enqueue(std::make_shared<std::string>(text), false); }

  void enqueue(std::shared_ptr<std::string> data, bool binary) {
    queue_.push_back({std::move(data), binary});
    if (queue_.size() == 1) write_next();
  }

  void write_next() {
    ws_.binary(queue_.front().binary);
    ws_.async_write(asio::buffer(*queue_.front().data),
                    [self = shared_from_this()](beast::error_code error, std::size_t) {
                      if (error) {
                        self->queue_.clear();
                        return;
                      }
                      self->queue_.pop_front();
                      if (!self->queue_.empty()) self->write_next();
                    });
  }

  struct Frame {
    std::shared_ptr<std::string> data;
    bool binary;
  };
  websocket::stream<beast::tcp_stream> ws_;
  Impl& server_;
  beast::flat_buffer buffer_;
  std::deque<Frame> queue_;
  std::map<std::uint32_t, std::uint32_t> subscriptions_;  // subscription id -> channel id
};

class FoxgloveServer::Impl::HttpSession
    : public std::enable_shared_from_this<FoxgloveServer::Impl::HttpSession> {
 public:
  HttpSession(tcp::socket socket, Impl& server) : stream_(std::move(socket)), server_(server) {}

  void read() {
    request_ = {};
    http::async_read(stream_, buffer_, request_,
                     [self = shared_from_this()](beast::error_code error, std::size_t) {
                       if (!error) self->on_request();
                     });
  }

 private:
  void on_request() {
    if (websocket::is_upgrade(request_)) {
      std::make_shared<WebSocketSession>(stream_.release_socket(), server_)
          ->start(std::move(request_));
      return;
    }
    auto response = std::make_shared<http::response<http::string_body>>();
    response->version(request_.version());
    response->keep_alive(request_.keep_alive());
    response->set(http::field::server, "icosa view");
    response->set(http::field::cache_control, "no-cache");
    const auto file =
        request_.method() == http::verb::get
            ? resolve_web_path(server_.options.web_root,
                               std::string_view(request_.target().data(), request_.target().size()))
            : std::nullopt;
    if (file) {
      std::ifstream in(*file, std::ios::binary);
      std::ostringstream content;
      content << in.rdbuf();
      response->result(http::status::ok);
      response->set(http::field::content_type, content_type(*file));
      response->body() = content.str();
    } else {
      response->result(http::status::not_found);
      response->set(http::field::content_type, "text/plain");
      response->body() = "not found: " + std::string(request_.target()) + "\n";
    }
    response->prepare_payload();
    http::async_write(stream_, *response,
                      [self = shared_from_this(), response](beast::error_code error, std::size_t) {
                        if (error || !response->keep_alive()) {
                          beast::error_code ignored;
                          self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
                          return;
                        }
                        self->read();
                      });
  }

  beast::tcp_stream stream_;
  Impl& server_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
};

void FoxgloveServer::Impl::accept() {
  acceptor.async_accept([self = shared_from_this()](beast::error_code error, tcp::socket socket) {
    if (error) return;  // closed: the server is stopping
    std::make_shared<HttpSession>(std::move(socket), *self)->read();
    self->accept();
  });
}

std::string FoxgloveServer::Impl::server_info() const {
  return nlohmann::json{{"op", "serverInfo"},
                        {"name", options.name},
                        {"capabilities", nlohmann::json::array()},
                        {"supportedEncodings", {"json"}},
                        {"metadata", nlohmann::json::object()},
                        {"sessionId", std::to_string(::getpid())}}
      .dump();
}

std::string FoxgloveServer::Impl::advertise() const {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& channel : channels) {
    list.push_back({{"id", channel.id},
                    {"topic", channel.topic},
                    {"encoding", channel.encoding},
                    {"schemaName", channel.schema_name},
                    {"schema", channel.schema},
                    {"schemaEncoding", "jsonschema"}});
  }
  return nlohmann::json{{"op", "advertise"}, {"channels", list}}.dump();
}

FoxgloveServer::FoxgloveServer(ServerOptions options, std::vector<Channel> channels,
                               InitialMessage initial, ClientOp on_op)
    : impl_(std::make_shared<Impl>()) {
  impl_->options = std::move(options);
  impl_->channels = std::move(channels);
  impl_->initial = std::move(initial);
  impl_->on_op = std::move(on_op);
  beast::error_code error;
  const auto address = asio::ip::make_address(impl_->options.host, error);
  if (error) throw std::runtime_error("--host: not an IP address: " + impl_->options.host);
  const tcp::endpoint endpoint(address, impl_->options.port);
  impl_->acceptor.open(endpoint.protocol(), error);
  if (!error) impl_->acceptor.set_option(asio::socket_base::reuse_address(true), error);
  if (!error) impl_->acceptor.bind(endpoint, error);
  if (!error) impl_->acceptor.listen(asio::socket_base::max_listen_connections, error);
  if (error) {
    throw std::runtime_error("cannot listen on " + impl_->options.host + ":" +
                             std::to_string(impl_->options.port) + ": " + error.message());
  }
  impl_->accept();
  impl_->thread = std::thread([impl = impl_] { impl->io.run(); });
}

FoxgloveServer::~FoxgloveServer() {
  asio::post(impl_->io, [impl = impl_] {
    beast::error_code ignored;
    impl->acceptor.close(ignored);
    impl->sessions.clear();
    impl->io.stop();
  });
  impl_->thread.join();
}

unsigned short FoxgloveServer::port() const { return impl_->acceptor.local_endpoint().port(); }

void FoxgloveServer::broadcast(std::uint32_t channel_id, std::uint64_t timestamp_ns,
                               const std::string& payload) {
  asio::post(impl_->io, [impl = impl_, channel_id, timestamp_ns, payload] {
    for (const auto& session : impl->sessions) session->deliver(channel_id, timestamp_ns, payload);
  });
}

std::size_t FoxgloveServer::clients() const { return impl_->session_count.load(); }

}  // namespace icosa::components::viewer
