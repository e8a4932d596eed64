#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>

#include "components/runtime/sample_source.hpp"

namespace icosa::components::runtime {

struct SubscriptionOptions {
  // Deliver only this robot's samples (a DDS content filter on robot_id, so
  // other robots' samples are dropped before they reach the callback).
  std::optional<std::uint32_t> robot_id;
};

// A typed callback with its type erased, so the DDS side of a subscription is compiled once
// in the runtime: `with_sample` hands `use` a sample of the message type on its stack (a
// buffer to take into, as a typed subscription would have: no allocation per delivery),
// `deliver` casts the sample back to its type, `copy` makes a copy that outlives the buffer
// (for a callback queued to the component's thread).
struct ErasedDelivery {
  void (*with_sample)(const std::function<void(void* sample)>& use);
  std::function<void(const void* sample, const SampleSource& source)> deliver;
  std::function<std::shared_ptr<const void>(const void* sample)> copy;
};

// The ErasedDelivery of a callback that takes `(const Message&)` or
// `(const Message&, const SampleSource&)` (who wrote the sample).
template <class Message, class Callback>
ErasedDelivery erase_delivery(Callback&& callback) {
  // The callback itself is captured (one indirection per sample, not two).
  auto deliver = [f = std::forward<Callback>(callback)](const void* sample,
                                                        const SampleSource& source) mutable {
    const Message& message = *static_cast<const Message*>(sample);
    if constexpr (std::is_invocable_v<decltype(f)&, const Message&, const SampleSource&>) {
      f(message, source);
    } else {
      f(message);
    }
  };
  return ErasedDelivery{[](const std::function<void(void*)>& use) {
                          Message sample;
                          use(&sample);
                        },
                        std::move(deliver),
                        [](const void* sample) -> std::shared_ptr<const void> {
                          return std::make_shared<Message>(*static_cast<const Message*>(sample));
                        }};
}

}  // namespace icosa::components::runtime
