#include "components/runtime/subscription.hpp"

#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <stdexcept>

#include "components/runtime/participant.hpp"

namespace icosa::runtime {
namespace dds = eprosima::fastdds::dds;

SubscriptionBase::SubscriptionBase(Participant& participant, Executor& executor)
    : participant_(participant), executor_(executor) {}

void SubscriptionBase::attach(dds::Topic* topic, QosPreset qos,
                              const SubscriptionOptions& options) {
  qos_ = qos;
  dds::TopicDescription* source = topic;
  if (options.robot_id) {
    filter_ = participant_.robot_filter(topic, *options.robot_id);
    source = filter_;
  }
  reader_ = participant_.subscriber()->create_datareader(source, reader_qos(qos), this,
                                                         dds::StatusMask::data_available());
  if (reader_ == nullptr) {
    if (filter_ != nullptr) participant_.delete_filter(filter_);
    throw std::runtime_error("Fast DDS could not create a reader on topic '" +
                             std::string(topic->get_name()) + "'");
  }
}

SubscriptionBase::~SubscriptionBase() {
  if (reader_ != nullptr) {
    reader_->set_listener(nullptr);
    participant_.subscriber()->delete_datareader(reader_);
  }
  if (filter_ != nullptr) participant_.delete_filter(filter_);
}

SampleSource source_of(const dds::SampleInfo& info) {
  SampleSource source;
  for (std::size_t i = 0; i < 16; ++i) source.guid[i] = info.publication_handle.value[i];
  return source;
}

int SubscriptionBase::matched_publications() const {
  dds::SubscriptionMatchedStatus status;
  reader_->get_subscription_matched_status(status);
  return status.current_count;
}

}  // namespace icosa::runtime
