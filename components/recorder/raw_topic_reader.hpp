#pragma once

#include <cstdint>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <functional>
#include <memory>
#include <span>

#include "components/recorder/raw_sample_codec.hpp"
#include "components/runtime/participant.hpp"

namespace icosa::components::recorder {

// The support of a catalog topic's type, registered once per participant.
eprosima::fastdds::dds::TypeSupport registered_support(runtime::Participant& participant,
                                                       const runtime::TopicInfo& topic);

// The time a sample is received: ns since the Unix epoch (what a bag's timestamps are).
std::int64_t receive_time_ns();

// Reads a catalog topic with its preset's QoS and hands every sample over as its CDR bytes
// with the time it arrived, on the DDS listener thread (keep the callback short).
class RawTopicReader : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using Callback = std::function<void(std::int64_t receive_ns, std::span<const std::uint8_t> cdr)>;

  RawTopicReader(runtime::Participant& participant, const runtime::TopicInfo& topic,
                 Callback on_sample);
  ~RawTopicReader() override;

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  const runtime::TopicInfo& topic() const { return topic_; }

 private:
  runtime::Participant& participant_;
  const runtime::TopicInfo& topic_;
  Callback on_sample_;
  RawSampleCodec codec_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace icosa::components::recorder
