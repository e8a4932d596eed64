#include "components/runtime/fastdds_log_capture.hpp"

#include <fastdds/dds/log/Log.hpp>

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

class CapturingConsumer : public dds::LogConsumer {
 public:
  void Consume(const dds::Log::Entry& entry) override {
    if (entry.kind != dds::Log::Kind::Error) return;
    CaptureState& captured = state();
    std::lock_guard lock(captured.mutex);
    for (auto& [capture, entries] : captured.captures) {
      entries.push_back({entry.context.category != nullptr ? entry.context.category : "",
                         one_line(entry.message)});
    }
  }
};

// Fast DDS cannot take a consumer back (short of dropping its default one too): ours is
// registered once and idles while no capture lives.
void register_consumer_once() {
  static std::once_flag once;
  std::call_once(once, [] { dds::Log::RegisterConsumer(std::make_unique<CapturingConsumer>()); });
}

}  // namespace

FastddsLogCapture::FastddsLogCapture() {
  register_consumer_once();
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
