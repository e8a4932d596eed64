#pragma once

#include <atomic>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <memory>

#include "components/runtime/sample_source.hpp"

namespace icosa::runtime {

// A typed writer owned by a component. publish() writes only while the
// component is active: an inactive component publishes nothing. Call it from
// the component's own callbacks (the component deletes the writer on shutdown).
template <class Message>
class Publisher {
 public:
  Publisher() = default;
  Publisher(eprosima::fastdds::dds::DataWriter* writer,
            std::shared_ptr<const std::atomic<bool>> active)
      : writer_(writer), active_(std::move(active)) {}

  // Returns false (and writes nothing) when the component is not active.
  bool publish(const Message& message) const {
    if (writer_ == nullptr || !active_->load(std::memory_order_acquire)) return false;
    return writer_->write(const_cast<Message*>(&message));
  }

  // Subscriptions currently matched (any process).
  int matched_subscriptions() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    if (writer_ == nullptr) return 0;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

  bool valid() const { return writer_ != nullptr; }

  // This writer's identity, as subscribers see it in SampleSource.
  SampleSource source() const { return writer_ == nullptr ? SampleSource{} : source_of(*writer_); }

 private:
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::shared_ptr<const std::atomic<bool>> active_;
};

}  // namespace icosa::runtime
