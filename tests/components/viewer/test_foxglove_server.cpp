// The viewer's HTTP and WebSocket server against hostile clients: every path traversal form
// (`//`, `/./..`, percent-encoded, backslashes, NUL, symlinks) is refused, and no client
// message (malformed JSON, wrong types, unknown channels or ops) ends the server: each is
// answered with the Foxglove protocol's status message and the session goes on.
#include "components/viewer/foxglove_server.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>
#include <mutex>
#include <thread>

#include "tests/components/viewer/foxglove_client.hpp"

namespace icosa::components::viewer {
namespace {

class TempWebRoot {
 public:
  TempWebRoot() {
    std::string pattern = "/tmp/icosa_web_test_XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    top_ = pattern;
    root_ = top_ / "web";
    write(root_ / "index.html", "<html>the page</html>");
    write(root_ / "sub" / "file.js", "export const x = 1;");
    write(root_ / "node_modules" / "pkg" / "a.js", "export const a = 2;");
    write(top_ / "secret.txt", "top secret");
    std::filesystem::create_symlink("/etc/passwd", root_ / "escape.txt");
    std::filesystem::create_directory_symlink("/etc", root_ / "linkdir");
    std::filesystem::create_symlink(top_ / "secret.txt", root_ / "node_modules" / "leak.txt");
  }
  ~TempWebRoot() {
    std::error_code ignored;
    std::filesystem::remove_all(top_, ignored);
  }
  const std::filesystem::path& root() const { return root_; }

 private:
  static void write(const std::filesystem::path& file, const std::string& text) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
  }
  std::filesystem::path top_, root_;
};

std::unique_ptr<FoxgloveServer> serve(const std::filesystem::path& root,
                                      FoxgloveServer::ClientOp on_op = {}) {
  ServerOptions options;
  options.port = 0;
  options.web_root = root;
  std::vector<Channel> channels{{1, "/scene", "json", "foxglove.SceneUpdate", "{}"}};
  return std::make_unique<FoxgloveServer>(options, channels, nullptr, std::move(on_op));
}

TEST(FoxgloveServerHttp, ServesFilesUnderTheRootOnly) {
  TempWebRoot web;
  auto server = serve(web.root());
  const auto port = server->port();
  for (const std::string target :
       {"/", "/index.html", "/sub/file.js", "/sub/./file.js", "//sub//file.js",
        "/sub/file.js?v=1#top", "/%73ub/file.js", "/vendor/pkg/a.js"}) {
    EXPECT_EQ(http_get(port, target).result(), http::status::ok) << target;
  }
  EXPECT_EQ(http_get(port, "/sub/file.js").body(), "export const x = 1;");
  for (const std::string target : {"//etc/passwd",
                                   "/vendor//etc/passwd",
                                   "///etc/passwd",
                                   "/./../secret.txt",
                                   "/../secret.txt",
                                   "/sub/../../secret.txt",
                                   "/%2e%2e/secret.txt",
                                   "/%2E%2E/secret.txt",
                                   "/%2e%2e%2fsecret.txt",
                                   "/sub/..%2f..%2fsecret.txt",
                                   "/vendor/../../secret.txt",
                                   "/vendor/%2e%2e/%2e%2e/secret.txt",
                                   "/%2fetc%2fpasswd",
                                   "/..\\secret.txt",
                                   "/index.html%00.js",
                                   "/%zz",
                                   "/%2",
                                   "/escape.txt",
                                   "/linkdir/passwd",
                                   "/vendor/leak.txt",
                                   "/sub",
                                   "/vendor",
                                   "/vendor/",
                                   "etc/passwd"}) {
    const auto response = http_get(port, target);
    EXPECT_EQ(response.result(), http::status::not_found) << target;
    EXPECT_EQ(response.body().find("root:"), std::string::npos) << target;
    EXPECT_EQ(response.body().find("top secret"), std::string::npos) << target;
  }
}

// Reads frames until a status op arrives; its level, or -1 when none came in `limit` frames.
int next_status_level(FoxgloveClient& client, int limit = 20) {
  for (int i = 0; i < limit; ++i) {
    const auto [text, body] = client.read();
    if (!text) continue;
    const auto op = nlohmann::json::parse(body);
    if (op["op"] == "status") return op["level"].get<int>();
  }
  return -1;
}

TEST(FoxgloveServerWebSocket, AnswersBadMessagesWithAStatusAndLivesOn) {
  TempWebRoot web;
  std::mutex mutex;
  std::vector<std::string> extension_ops;
  auto server = serve(web.root(), [&](const nlohmann::json& op) {
    std::lock_guard lock(mutex);
    extension_ops.push_back(op["op"].get<std::string>());
  });
  FoxgloveClient client(server->port());
  EXPECT_EQ(client.read_op()["op"], "serverInfo");
  EXPECT_EQ(client.read_op()["op"], "advertise");
  for (const std::string bad : {
           R"({"op":"subscribe","subscriptions":[{"id":"x","channelId":1}]})",
           R"({"op":"unsubscribe","subscriptionIds":["x"]})",
           R"({"op":"subscribe"})",
           R"({"op":"subscribe","subscriptions":{"id":1}})",
           R"({"op":"subscribe","subscriptions":[7]})",
           R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})",
           R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})",
           R"({"op":"subscribe","subscriptions":[{"id":1.5,"channelId":1}]})",
           R"({"op":"subscribe","subscriptions":[{"id":1}]})",
           R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":999}]})",
           R"({"op":"unsubscribe"})",
           R"({"op":1})",
           R"({"op":null})",
           R"({"no":"op"})",
           R"({"op":"getParameters","parameterNames":[]})",
           R"([1,2,3])",
           R"("subscribe")",
           "not json at all",
           "",
       }) {
    client.send_text(bad);
    EXPECT_EQ(next_status_level(client), 2) << bad;
  }
  // Unsubscribing what was never subscribed is a warning.
  client.send({{"op", "unsubscribe"}, {"subscriptionIds", {77}}});
  EXPECT_EQ(next_status_level(client), 1);
  // A subscription id used twice is refused; the first one stays.
  client.send({{"op", "subscribe"}, {"subscriptions", {{{"id", 5}, {"channelId", 1}}}}});
  client.send({{"op", "subscribe"}, {"subscriptions", {{{"id", 5}, {"channelId", 1}}}}});
  EXPECT_EQ(next_status_level(client), 2);
  // The session still works: messages reach the subscription, extension ops their handler.
  EXPECT_EQ(server->clients(), 1u);
  std::atomic<bool> sending{true};
  std::thread sender([&] {
    while (sending) {
      server->broadcast(1, 0, R"({"hello":1})");
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  EXPECT_TRUE(
      client.read_message_until(5, [](const nlohmann::json& m) { return m["hello"] == 1; }));
  sending = false;
  sender.join();
  client.send({{"op", "icosa.pause"}});
  client.send({{"op", "unsubscribe"}, {"subscriptionIds", {5}}});
  client.send({{"op", "unsubscribe"}, {"subscriptionIds", {5}}});  // now unknown: a warning
  EXPECT_EQ(next_status_level(client, 400), 1);
  std::lock_guard lock(mutex);
  EXPECT_EQ(extension_ops, std::vector<std::string>{"icosa.pause"});
}

// A message over 1 MiB, or a text frame that is not UTF-8 (RFC 6455 closes with 1007), ends
// that connection only: the server goes on accepting clients.
TEST(FoxgloveServerWebSocket, ClosesAConnectionThatBreaksTheProtocolAndServesOthers) {
  TempWebRoot web;
  auto server = serve(web.root());
  const std::string huge = R"({"op":"icosa.x","pad":")" + std::string(2 << 20, 'a') + "\"}";
  for (const std::string& breaking : {huge, std::string("{\"op\":\"\xff\xfe\"}")}) {
    {
      FoxgloveClient client(server->port());
      client.read_op();
      client.read_op();
      EXPECT_ANY_THROW({
        client.send_text(breaking);
        client.read();  // the server closes the connection
      });
    }
    FoxgloveClient another(server->port());
    EXPECT_EQ(another.read_op()["op"], "serverInfo");
  }
}

}  // namespace
}  // namespace icosa::components::viewer
