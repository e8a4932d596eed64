#include "components/recorder/raw_topic_writer.hpp"

#include <fastdds/dds/publisher/Publisher.hpp>
#include <stdexcept>

#include "components/recorder/raw_topic_reader.hpp"
#include "components/runtime/dds_qos.hpp"

namespace icosa::components::recorder {
namespace dds = eprosima::fastdds::dds;

RawTopicWriter::RawTopicWriter(runtime::Participant& participant, const runtime::TopicInfo& topic)
    : participant_(participant), topic_(topic), codec_(registered_support(participant, topic)) {
  writer_ = participant_.publisher()->create_datawriter(participant_.topic(topic.name, *topic.type),
                                                        runtime::writer_qos(topic.qos));
  if (writer_ == nullptr) {
    throw std::runtime_error("cannot create a writer on topic '" + std::string(topic.name) +
                             "' (refused by Fast DDS: with DDS Security, may this identity "
                             "publish it?)");
  }
}

RawTopicWriter::~RawTopicWriter() { participant_.publisher()->delete_datawriter(writer_); }

RawTopicWriter::WriteResult RawTopicWriter::write(std::span<const std::uint8_t> cdr) {
  if (!codec_.deserialize(cdr, codec_.sample())) return WriteResult::undecodable;
  return writer_->write(codec_.sample()) ? WriteResult::written : WriteResult::refused;
}

int RawTopicWriter::matched_readers() const {
  dds::PublicationMatchedStatus status;
  writer_->get_publication_matched_status(status);
  return status.current_count;
}

}  // namespace icosa::components::recorder
