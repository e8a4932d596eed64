#pragma once

#include <atomic>
#include <memory>

#include "components/runtime/sample_source.hpp"

namespace icosa::components::runtime {

// A DDS writer as the runtime holds it (writer_handle.hpp); components never see DDS types.
class WriterHandle;

namespace detail {
bool write_sample(WriterHandle& writer, const void* sample);
int matched_readers(WriterHandle& writer);
SampleSource writer_source(WriterHandle& writer);
}  // namespace detail

// A typed writer owned by a component. publish() writes only while the
// component is active: an inactive component publishes nothing. Call it from
// the component's own callbacks (the component deletes the writer on shutdown).
template <class Message>
class Publisher {
 public:
  Publisher() = default;
  Publisher(WriterHandle* writer, std::shared_ptr<const std::atomic<bool>> active)
      : writer_(writer), active_(std::move(active)) {}

  // Returns false (and writes nothing) when the component is not active.
  bool publish(const Message& message) const {
    if (writer_ == nullptr || !active_->load(std::memory_order_acquire)) return false;
    return detail::write_sample(*writer_, &message);
  }

  // Subscriptions currently matched (any process).
  int matched_subscriptions() const {
    return writer_ == nullptr ? 0 : detail::matched_readers(*writer_);
  }

  bool valid() const { return writer_ != nullptr; }

  // This writer's identity, as subscribers see it in SampleSource.
  SampleSource source() const {
    return writer_ == nullptr ? SampleSource{} : detail::writer_source(*writer_);
  }

 private:
  WriterHandle* writer_ = nullptr;
  std::shared_ptr<const std::atomic<bool>> active_;
};

}  // namespace icosa::components::runtime
