#pragma once

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <span>

#include "components/recorder/raw_sample_codec.hpp"
#include "components/runtime/participant.hpp"

namespace icosa::components::recorder {

// Publishes CDR bytes on a catalog topic with its preset's QoS: the bytes become a sample of
// the topic's type and are written as any component writes it, so readers cannot tell.
class RawTopicWriter {
 public:
  RawTopicWriter(runtime::Participant& participant, const runtime::TopicInfo& topic);
  ~RawTopicWriter();
  RawTopicWriter(const RawTopicWriter&) = delete;
  RawTopicWriter& operator=(const RawTopicWriter&) = delete;

  enum class WriteResult {
    written,
    undecodable,  // the bytes are no sample of the topic's type: nothing is written
    refused,      // Fast DDS did not write the sample
  };
  WriteResult write(std::span<const std::uint8_t> cdr);
  // Readers matched now.
  int matched_readers() const;
  const runtime::TopicInfo& topic() const { return topic_; }

 private:
  runtime::Participant& participant_;
  const runtime::TopicInfo& topic_;
  RawSampleCodec codec_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace icosa::components::recorder
