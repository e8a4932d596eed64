#include "components/recorder/raw_topic_reader.hpp"

#include <chrono>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <stdexcept>

#include "components/runtime/dds_qos.hpp"

namespace icosa::components::recorder {
namespace dds = eprosima::fastdds::dds;

dds::TypeSupport registered_support(runtime::Participant& participant,
                                    const runtime::TopicInfo& topic) {
  participant.topic(topic.name, *topic.type);  // registers the type on first use
  return participant.register_type(new_support(topic));
}

std::int64_t receive_time_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

RawTopicReader::RawTopicReader(runtime::Participant& participant, const runtime::TopicInfo& topic,
                               Callback on_sample)
    : participant_(participant),
      topic_(topic),
      on_sample_(std::move(on_sample)),
      codec_(registered_support(participant, topic)) {
  reader_ = participant_.subscriber()->create_datareader(
      participant_.topic(topic.name, *topic.type), runtime::reader_qos(topic.qos), this,
      dds::StatusMask::data_available());
  if (reader_ == nullptr) {
    throw std::runtime_error("cannot create a reader on topic '" + std::string(topic.name) + "'");
  }
}

RawTopicReader::~RawTopicReader() {
  reader_->set_listener(nullptr);
  participant_.subscriber()->delete_datareader(reader_);
}

void RawTopicReader::on_data_available(dds::DataReader* reader) {
  dds::SampleInfo info;
  while (reader->take_next_sample(codec_.sample(), &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data) on_sample_(receive_time_ns(), codec_.serialize(codec_.sample()));
  }
}

}  // namespace icosa::components::recorder
