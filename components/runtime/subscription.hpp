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
#include "components/runtime/subscription_options.hpp"

namespace icosa::components::runtime {

class Participant;

// Owns one DataReader and hands its samples to a component's executor (runtime side only;
// components create subscriptions through Component::create_subscription).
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

// A subscription of any topic type: samples are taken into a buffer of their type and handed to the
// component's typed callback through `delivery` (the template side of
// Component::create_subscription), inline when the component is idle, else as a copy.
class Subscription final : public SubscriptionBase {
 public:
  Subscription(Participant& participant, Executor& executor, eprosima::fastdds::dds::Topic* topic,
               QosPreset qos, const SubscriptionOptions& options, ErasedDelivery delivery);
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

 private:
  ErasedDelivery delivery_;
};

}  // namespace icosa::components::runtime
