#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>

#include "components/runtime/sample_source.hpp"

namespace icosa::runtime {

struct SubscriptionOptions {
  // Deliver only this robot's samples (a DDS content filter on robot_id, so
  // other robots' samples are dropped before they reach the callback).
  std::optional<std::uint32_t> robot_id;
};

// A typed callback with its type erased, so the DDS side of a subscription is compiled once
// in the runtime: `deliver` casts the sample back to its message type, `copy` makes a copy
// that outlives the DDS buffer (for a callback queued to the component's thread).
struct ErasedDelivery {
  std::function<void(const void* sample, const SampleSource& source)> deliver;
  std::function<std::shared_ptr<const void>(const void* sample)> copy;
};

// The ErasedDelivery of a callback that takes `(const Message&)` or
// `(const Message&, const SampleSource&)` (who wrote the sample).
template <class Message, class Callback>
ErasedDelivery erase_delivery(Callback&& callback) {
  std::function<void(const Message&, const SampleSource&)> typed;
  if constexpr (std::is_invocable_v<Callback, const Message&, const SampleSource&>) {
    typed = std::forward<Callback>(callback);
  } else {
    typed = [f = std::forward<Callback>(callback)](const Message& m, const SampleSource&) { f(m); };
  }
  return ErasedDelivery{[typed = std::move(typed)](const void* sample, const SampleSource& source) {
                          typed(*static_cast<const Message*>(sample), source);
                        },
                        [](const void* sample) -> std::shared_ptr<const void> {
                          return std::make_shared<Message>(*static_cast<const Message*>(sample));
                        }};
}

}  // namespace icosa::runtime
