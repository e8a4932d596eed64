#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

namespace icosa::testing {

// A real headless Chromium (Debian `chromium`, WebGL through SwiftShader) showing one page,
// driven over the DevTools protocol in real time: evaluate JavaScript, take screenshots. For
// the viewer's tests and its frame-rate benchmark. Throws std::runtime_error when Chromium is
// missing or does not come up.
class HeadlessChromium {
 public:
  HeadlessChromium(const std::string& url, int width = 1280, int height = 720);
  ~HeadlessChromium();
  HeadlessChromium(const HeadlessChromium&) = delete;
  HeadlessChromium& operator=(const HeadlessChromium&) = delete;

  // The value of a JavaScript expression (returned by value, so JSON-like).
  nlohmann::json evaluate(const std::string& expression);
  // Evaluates `expression` every 200 ms until it is true or `timeout` passes; its last value.
  bool wait_for(const std::string& expression, std::chrono::milliseconds timeout);
  // Writes a PNG of the page as it is now.
  void screenshot(const std::filesystem::path& png);

  // The chromium executable found on PATH ("" when none).
  static std::string executable();

 private:
  struct Connection;
  nlohmann::json call(const std::string& method, nlohmann::json params);

  int pid_ = -1;
  std::filesystem::path profile_;
  std::unique_ptr<Connection> connection_;
  int next_id_ = 1;
};

}  // namespace icosa::testing
