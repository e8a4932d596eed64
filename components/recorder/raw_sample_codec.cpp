#include "components/recorder/raw_sample_codec.hpp"

#include <fastcdr/exceptions/Exception.h>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace icosa::components::recorder {

eprosima::fastdds::dds::TypeSupport new_support(const runtime::TopicInfo& topic) {
  return eprosima::fastdds::dds::TypeSupport(
      static_cast<eprosima::fastdds::dds::TopicDataType*>(topic.type->make_support()));
}

RawSampleCodec::RawSampleCodec(const runtime::TopicInfo& topic)
    : RawSampleCodec(new_support(topic)) {}

RawSampleCodec::RawSampleCodec(eprosima::fastdds::dds::TypeSupport support)
    : support_(std::move(support)),
      sample_(support_->createData()),
      payload_(support_->m_typeSize) {}

RawSampleCodec::~RawSampleCodec() { support_->deleteData(sample_); }

std::span<const std::uint8_t> RawSampleCodec::serialize(void* sample) {
  const std::uint32_t size = support_->getSerializedSizeProvider(sample)();
  if (payload_.max_size < size) payload_.reserve(size);
  std::memset(payload_.data, 0, payload_.max_size);
  payload_.length = 0;
  payload_.pos = 0;
  if (!support_->serialize(sample, &payload_)) {
    throw std::runtime_error("cannot serialize a " + std::string(support_->getName()));
  }
  return {payload_.data, payload_.length};
}

bool RawSampleCodec::deserialize(std::span<const std::uint8_t> cdr, void* sample) {
  // The bytes may be anyone's (a bag is untrusted input): no sample is shorter than its
  // encapsulation header, and none longer than a payload can say.
  if (cdr.size() < 4 || cdr.size() > std::numeric_limits<std::uint32_t>::max()) return false;
  if (cdr.size() > payload_.max_size) payload_.reserve(static_cast<std::uint32_t>(cdr.size()));
  std::memcpy(payload_.data, cdr.data(), cdr.size());
  payload_.length = static_cast<std::uint32_t>(cdr.size());
  payload_.pos = 0;
  try {
    // false: the generated code caught Fast CDR's NotEnoughMemoryException (truncated bytes).
    return support_->deserialize(&payload_, sample);
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return false;  // BadParamException: no CDR encapsulation, a bad length
  } catch (const std::exception&) {
    return false;  // a sequence length that asks for more memory than there is
  }
}

}  // namespace icosa::components::recorder
