#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>
#include <cstdint>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <span>
#include <vector>

#include "components/runtime/topics.hpp"

namespace icosa::components::recorder {

// A new (unregistered) support of a catalog topic's type.
eprosima::fastdds::dds::TypeSupport new_support(const runtime::TopicInfo& topic);

// Turns samples of one registered type into the CDR bytes DDS sends (encapsulation header
// first) and back. The payload buffer is zeroed before each serialization, so a sample's bytes
// (padding included) are the same every time: what a bag stores can be compared byte for byte.
class RawSampleCodec {
 public:
  explicit RawSampleCodec(eprosima::fastdds::dds::TypeSupport support);
  // With a support of its own: for bytes that never meet a participant (bags, the viewer).
  explicit RawSampleCodec(const runtime::TopicInfo& topic);
  ~RawSampleCodec();
  RawSampleCodec(const RawSampleCodec&) = delete;
  RawSampleCodec& operator=(const RawSampleCodec&) = delete;

  // The codec's own sample buffer (of the registered type), for take and write.
  void* sample() { return sample_; }
  std::span<const std::uint8_t> serialize(void* sample);
  // false when the bytes are no sample of this type (too short, no CDR encapsulation, truncated,
  // a length past their end); never throws for any bytes.
  bool deserialize(std::span<const std::uint8_t> cdr, void* sample);

 private:
  eprosima::fastdds::dds::TypeSupport support_;
  void* sample_;
  eprosima::fastrtps::rtps::SerializedPayload_t payload_;
};

}  // namespace icosa::components::recorder
