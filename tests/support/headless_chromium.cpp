#include "tests/support/headless_chromium.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

namespace icosa::testing {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

std::string decode_base64(const std::string& text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  int bits = 0, buffer = 0;
  for (const char c : text) {
    const int v = value(c);
    if (v < 0) continue;  // '=' padding and line breaks
    buffer = (buffer << 6) | v;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((buffer >> bits) & 0xff));
    }
  }
  return out;
}

std::string http_get(unsigned short port, const std::string& target) {
  asio::io_context io;
  tcp::socket socket(io);
  tcp::resolver resolver(io);
  asio::connect(socket, resolver.resolve("127.0.0.1", std::to_string(port)));
  http::request<http::empty_body> request{http::verb::get, target, 11};
  request.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  http::write(socket, request);
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  http::read(socket, buffer, response);
  return response.body();
}

}  // namespace

struct HeadlessChromium::Connection {
  asio::io_context io;
  websocket::stream<tcp::socket> ws{io};
};

std::string HeadlessChromium::executable() {
  for (const char* name : {"chromium", "chromium-browser"}) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path == nullptr ? "/usr/bin" : path);
    for (std::string dir; std::getline(dirs, dir, ':');) {
      const auto candidate = std::filesystem::path(dir) / name;
      if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
  }
  return "";
}

HeadlessChromium::HeadlessChromium(const std::string& url, int width, int height) {
  const std::string chromium = executable();
  if (chromium.empty()) {
    throw std::runtime_error("chromium is not installed (scripts/setup.sh installs it)");
  }
  char pattern[] = "/tmp/icosa_chromium_XXXXXX";
  if (::mkdtemp(pattern) == nullptr) throw std::runtime_error("mkdtemp failed");
  profile_ = pattern;
  std::vector<std::string> args{
      chromium,
      "--headless",
      "--no-sandbox",
      "--use-angle=swiftshader",
      "--enable-unsafe-swiftshader",
      "--no-first-run",
      "--disable-gpu-vsync",
      "--window-size=" + std::to_string(width) + "," + std::to_string(height),
      "--remote-debugging-port=0",
      "--user-data-dir=" + profile_.string(),
      url};
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> argv;
    for (auto& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  // Chromium writes the port it chose, then the browser target, into DevToolsActivePort.
  unsigned short port = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (port == 0 && std::chrono::steady_clock::now() < deadline) {
    std::ifstream file(profile_ / "DevToolsActivePort");
    int value = 0;
    if (file >> value && value > 0) port = static_cast<unsigned short>(value);
    if (port == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (port == 0) throw std::runtime_error("chromium did not open its DevTools port within 30 s");
  std::string page_path;
  while (page_path.empty() && std::chrono::steady_clock::now() < deadline) {
    const auto targets = nlohmann::json::parse(http_get(port, "/json/list"), nullptr, false);
    if (targets.is_array()) {
      for (const auto& target : targets) {
        if (target.value("type", "") != "page") continue;
        const std::string address = target.value("webSocketDebuggerUrl", "");
        const auto slash = address.find("/devtools/");
        if (slash != std::string::npos) page_path = address.substr(slash);
      }
    }
    if (page_path.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (page_path.empty()) throw std::runtime_error("chromium shows no page");
  connection_ = std::make_unique<Connection>();
  tcp::resolver resolver(connection_->io);
  asio::connect(connection_->ws.next_layer(), resolver.resolve("127.0.0.1", std::to_string(port)));
  connection_->ws.read_message_max(64 << 20);
  connection_->ws.handshake("127.0.0.1:" + std::to_string(port), page_path);
  // --window-size sizes the window, browser frame included: the page gets exactly this.
  call("Emulation.setDeviceMetricsOverride",
       {{"width", width}, {"height", height}, {"deviceScaleFactor", 1}, {"mobile", false}});
}

HeadlessChromium::~HeadlessChromium() {
  connection_.reset();
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    for (int i = 0; i < 50 && ::waitpid(pid_, &status, WNOHANG) == 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (::waitpid(pid_, &status, WNOHANG) == 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status, 0);
    }
  }
  std::error_code ignored;
  std::filesystem::remove_all(profile_, ignored);
}

nlohmann::json HeadlessChromium::call(const std::string& method, nlohmann::json params) {
  const int id = next_id_++;
  connection_->ws.text(true);
  connection_->ws.write(asio::buffer(
      nlohmann::json{{"id", id}, {"method", method}, {"params", std::move(params)}}.dump()));
  for (;;) {
    beast::flat_buffer buffer;
    connection_->ws.read(buffer);
    const auto reply = nlohmann::json::parse(beast::buffers_to_string(buffer.data()));
    if (!reply.contains("id") || reply["id"] != id) continue;  // an event, or another reply
    if (reply.contains("error")) throw std::runtime_error(method + ": " + reply["error"].dump());
    return reply["result"];
  }
}

nlohmann::json HeadlessChromium::evaluate(const std::string& expression) {
  const auto result =
      call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}});
  if (result.contains("exceptionDetails")) {
    throw std::runtime_error("javascript: " + result["exceptionDetails"].dump());
  }
  return result["result"].value("value", nlohmann::json());
}

bool HeadlessChromium::wait_for(const std::string& expression, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto value = evaluate(expression);
    if (value.is_boolean() && value.get<bool>()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

void HeadlessChromium::screenshot(const std::filesystem::path& png) {
  const auto result = call("Page.captureScreenshot", {{"format", "png"}});
  std::ofstream(png, std::ios::binary) << decode_base64(result["data"].get<std::string>());
}

}  // namespace icosa::testing
