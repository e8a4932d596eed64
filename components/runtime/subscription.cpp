#include "components/runtime/subscription.hpp"
#include "components/runtime/dds_qos.hpp"

#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <stdexcept>

#include "components/runtime/participant.hpp"

namespace icosa::components::runtime {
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

Subscription::Subscription(Participant& participant, Executor& executor, dds::Topic* topic,
                           QosPreset qos, const SubscriptionOptions& options,
                           ErasedDelivery delivery)
    : SubscriptionBase(participant, executor), delivery_(std::move(delivery)) {
  attach(topic, qos, options);
}

void Subscription::on_data_available(dds::DataReader* reader) {
  if (wait_for_activation()) return;
  // One buffer per call, on the stack: Fast DDS may call this from two threads at once.
  delivery_.with_sample([&](void* sample) {
    dds::SampleInfo info;
    while (reader->take_next_sample(sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;  // Disposals and unregistrations.
      const SampleSource source = source_of(info);
      // Inline delivery reads the sample in place; only a queued one is copied.
      auto deliver = [&] { delivery_.deliver(sample, source); };
      if (!executor_.try_run_inline(deliver)) {
        executor_.post([this, copy = delivery_.copy(sample), source] {
          delivery_.deliver(copy.get(), source);
        });
      }
    }
  });
}

int SubscriptionBase::matched_publications() const {
  dds::SubscriptionMatchedStatus status;
  reader_->get_subscription_matched_status(status);
  return status.current_count;
}

}  // namespace icosa::components::runtime
