#pragma once

#include <cstdint>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <functional>
#include <optional>

#include "components/runtime/executor.hpp"
#include "components/runtime/qos_preset.hpp"
#include "components/runtime/sample_source.hpp"

namespace icosa::runtime {

class Participant;

struct SubscriptionOptions {
  // Deliver only this robot's samples (a DDS content filter on robot_id, so
  // other robots' samples are dropped before they reach the callback).
  std::optional<std::uint32_t> robot_id;
};

// Owns one DataReader and hands its samples to a component's executor.
class SubscriptionBase : public eprosima::fastdds::dds::DataReaderListener {
 public:
  ~SubscriptionBase() override;
  SubscriptionBase(const SubscriptionBase&) = delete;
  SubscriptionBase& operator=(const SubscriptionBase&) = delete;

  int matched_publications() const;

  // Hands over samples that waited while the component was inactive (only
  // latched topics keep them: see on_data_available). Called on activation.
  void deliver_pending() { on_data_available(reader_); }

 protected:
  SubscriptionBase(Participant& participant, Executor& executor);
  // Creates the reader on `topic` (or its robot filter) with this as listener.
  void attach(eprosima::fastdds::dds::Topic* topic, QosPreset qos,
              const SubscriptionOptions& options);

  // While the component is inactive, volatile samples are taken and dropped;
  // latched ones stay in the reader (keep last 1) until activation, so a
  // component that activates later still gets the configuration.
  bool wait_for_activation() const { return qos_ == QosPreset::latched && !executor_.enabled(); }

  Participant& participant_;
  Executor& executor_;
  QosPreset qos_ = QosPreset::sensor_data;

 private:
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  eprosima::fastdds::dds::ContentFilteredTopic* filter_ = nullptr;
};

// The writer of a received sample (its publication handle is the writer's GUID).
SampleSource source_of(const eprosima::fastdds::dds::SampleInfo& info);

template <class Message>
class Subscription final : public SubscriptionBase {
 public:
  using Callback = std::function<void(const Message&, const SampleSource&)>;
  Subscription(Participant& participant, Executor& executor, eprosima::fastdds::dds::Topic* topic,
               QosPreset qos, const SubscriptionOptions& options, Callback callback)
      : SubscriptionBase(participant, executor), callback_(std::move(callback)) {
    attach(topic, qos, options);
  }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    if (wait_for_activation()) return;
    Message sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;  // Disposals and unregistrations.
      const SampleSource source = source_of(info);
      // Inline delivery reads the sample in place; only a queued one is copied.
      auto deliver = [&] { callback_(sample, source); };
      if (!executor_.try_run_inline(deliver))
        executor_.post([this, copy = sample, source] { callback_(copy, source); });
    }
  }

 private:
  Callback callback_;
};

}  // namespace icosa::runtime
