#include "components/introspection/node_listing.hpp"
#include "components/runtime/dds_qos.hpp"
#include "components/runtime/message_enums.hpp"

#include <algorithm>
#include <array>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>

namespace icosa::components::introspection {
namespace dds = eprosima::fastdds::dds;

namespace {

using Handle = eprosima::fastrtps::rtps::InstanceHandle_t;

// The state as the runtime names it ("active"; "unknown" past the IDL's values, from a writer
// built on a newer IDL).
std::string state_name(msg::LifecycleState state) {
  return std::string(runtime::to_string(static_cast<runtime::LifecycleState>(state)));
}

const char* level_name(msg::StatusLevel level) {
  static constexpr std::array<const char*, 3> kNames{"ok", "warning", "error"};  // IDL order
  const auto index = static_cast<std::size_t>(level);
  return index < kNames.size() ? kNames[index] : "?";
}

// The writers of component_status this reader has matched, and when that set last changed.
class MatchedWriters : public dds::DataReaderListener {
 public:
  void on_subscription_matched(dds::DataReader*,
                               const dds::SubscriptionMatchedStatus& status) override {
    std::lock_guard lock(mutex_);
    if (status.current_count_change > 0) writers_.insert(status.last_publication_handle);
    if (status.current_count_change < 0) writers_.erase(status.last_publication_handle);
    last_change_ = std::chrono::steady_clock::now();
  }
  // True when every matched writer has delivered something and none matched lately.
  bool settled(const std::set<Handle>& heard, std::chrono::milliseconds quiet) const {
    std::lock_guard lock(mutex_);
    if (std::chrono::steady_clock::now() - last_change_ < quiet) return false;
    return std::all_of(writers_.begin(), writers_.end(),
                       [&](const Handle& writer) { return heard.count(writer) != 0; });
  }

 private:
  mutable std::mutex mutex_;
  std::set<Handle> writers_;
  std::chrono::steady_clock::time_point last_change_ = std::chrono::steady_clock::now();
};

ComponentRecord record_of(const msg::ComponentStatus& status) {
  return ComponentRecord{status.node().to_string(),
                         status.process_name().to_string(),
                         status.pid(),
                         status.component_name().to_string(),
                         status.component_type().to_string(),
                         state_name(status.state()),
                         level_name(status.level()),
                         status.message().to_string()};
}

}  // namespace

std::vector<ComponentRecord> list_components(runtime::Participant& participant,
                                             std::chrono::milliseconds wait) {
  // Listening for `wait` alone missed processes: some participants are discovered up to a
  // second after the others (measured: 3 of 4 within 20 ms, the fourth 0.9 s later), and a
  // writer's latched announcements arrive after it matched. So after `wait` the listing goes
  // on until every matched writer has delivered and no writer matched for kQuiet, up to
  // kLongestExtra more.
  constexpr auto kQuiet = std::chrono::milliseconds(1000);
  constexpr auto kLongestExtra = std::chrono::seconds(5);
  constexpr auto kPoll = std::chrono::milliseconds(20);
  const auto& spec = runtime::topics::component_status;
  MatchedWriters matched;
  dds::DataReader* reader = participant.subscriber()->create_datareader(
      participant.topic(spec), runtime::reader_qos(spec.qos), &matched,
      dds::StatusMask::subscription_matched());
  if (reader == nullptr) throw std::runtime_error("cannot create a component_status reader");

  // Latest announcement per instance (node, component) that is still alive.
  // Disposals carry no data, so they are matched by instance handle.
  std::map<Handle, ComponentRecord> latest;
  std::set<Handle> heard;  // writers that delivered at least one sample
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    msg::ComponentStatus status;
    dds::SampleInfo info;
    while (reader->take_next_sample(&status, &info) == ReturnCode_t::RETCODE_OK) {
      heard.insert(info.publication_handle);
      if (!info.valid_data || info.instance_state != dds::ALIVE_INSTANCE_STATE ||
          status.state() == msg::LifecycleState::FINALIZED) {
        latest.erase(info.instance_handle);
      } else {
        latest[info.instance_handle] = record_of(status);
      }
    }
    const auto elapsed = std::chrono::steady_clock::now() - start;
    if (elapsed >= wait && (matched.settled(heard, kQuiet) || elapsed >= wait + kLongestExtra)) {
      break;
    }
    std::this_thread::sleep_for(kPoll);
  }
  reader->set_listener(nullptr);
  participant.subscriber()->delete_datareader(reader);

  std::vector<ComponentRecord> records;
  for (auto& [handle, record] : latest) records.push_back(std::move(record));
  std::sort(records.begin(), records.end(), [](const auto& a, const auto& b) {
    return std::tie(a.node, a.component) < std::tie(b.node, b.component);
  });
  return records;
}

}  // namespace icosa::components::introspection
