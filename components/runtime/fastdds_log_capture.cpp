#include "components/runtime/fastdds_log_capture.hpp"

#include <fastdds/dds/log/Log.hpp>

#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <regex>

namespace icosa::components::runtime {
namespace dds = eprosima::fastdds::dds;
namespace {

// What the consumer feeds: the entries of each live capture. Never destroyed, as Fast DDS
// owns the consumer and may call it until the very end of the process.
struct CaptureState {
  std::mutex mutex;
  std::map<const FastddsLogCapture*, std::vector<FastddsLogCapture::Entry>> captures;
};

CaptureState& state() {
  static CaptureState* const instance = new CaptureState;
  return *instance;
}

// `text` on one line, without the source locations Fast DDS appends to its security
// exceptions (" (./src/cpp/security/accesscontrol/Permissions.cpp:1036)").
std::string one_line(const std::string& text) {
  static const std::regex location(R"re(\s*\([^()]*\.(c|cpp|h|hpp):[0-9]+\))re");
  std::string line;
  for (char c : std::regex_replace(text, location, "")) {
    const bool space = c == '\n' || c == '\r' || c == '\t';
    if (space && (line.empty() || line.back() == ' ')) continue;
    line += space ? ' ' : c;
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

// Fast DDS's only consumer: an error while a capture lives is the capture's (its owner tells
// it in its own words); every other warning and error is one line on stderr.
class StderrOrCaptureConsumer : public dds::LogConsumer {
 public:
  void Consume(const dds::Log::Entry& entry) override {
    if (entry.kind == dds::Log::Kind::Info) return;
    const std::string category = entry.context.category != nullptr ? entry.context.category : "";
    const std::string message = one_line(entry.message);
    CaptureState& captured = state();
    std::lock_guard lock(captured.mutex);
    if (entry.kind == dds::Log::Kind::Error && !captured.captures.empty()) {
      for (auto& [capture, entries] : captured.captures) entries.push_back({category, message});
      return;
    }
    std::cerr << "fastdds: " << category
              << (entry.kind == dds::Log::Kind::Error ? " error: " : " warning: ") << message
              << std::endl;
  }
};

}  // namespace

// Fast DDS cannot take one consumer back, only all of them: its default (stdout) one is
// replaced, once.
void route_fastdds_log_to_stderr() {
  static std::once_flag once;
  std::call_once(once, [] {
    dds::Log::ClearConsumers();
    dds::Log::RegisterConsumer(std::make_unique<StderrOrCaptureConsumer>());
  });
}

FastddsLogCapture::FastddsLogCapture() {
  route_fastdds_log_to_stderr();
  dds::Log::Flush();  // Entries queued before this capture are not its own.
  std::lock_guard lock(state().mutex);
  state().captures[this];
}

FastddsLogCapture::~FastddsLogCapture() {
  std::lock_guard lock(state().mutex);
  state().captures.erase(this);
}

std::vector<FastddsLogCapture::Entry> FastddsLogCapture::errors() const {
  dds::Log::Flush();
  std::lock_guard lock(state().mutex);
  return state().captures.at(this);
}

std::string FastddsLogCapture::last_error(const std::string& preferred_category) const {
  const std::vector<Entry> entries = errors();
  for (auto entry = entries.rbegin(); entry != entries.rend(); ++entry) {
    if (entry->category == preferred_category) return entry->message;
  }
  return entries.empty() ? std::string() : entries.back().message;
}

}  // namespace icosa::components::runtime
