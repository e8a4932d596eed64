#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "components/runtime/participant.hpp"

namespace icosa::apps::cli {

// Items handed from the DDS listener thread to a command's main loop.
template <class Item>
class Mailbox {
 public:
  void push(Item item) {
    std::lock_guard lock(mutex_);
    items_.push_back(std::move(item));
  }
  std::deque<Item> take_all() {
    std::lock_guard lock(mutex_);
    return std::exchange(items_, {});
  }

 private:
  std::mutex mutex_;
  std::deque<Item> items_;
};

// How long to follow a topic: until `count` samples were accepted, or fail after `timeout_s`
// (unset: until Ctrl-C).
struct FollowLimits {
  std::optional<int> count;
  std::optional<double> timeout_s;
};

// Hands every sample of `topic` (as JSON, through its type object) to `accept`, which returns
// whether it printed it, until the limits or Ctrl-C. Returns kExitOk, or kExitFailure after a
// one-line message when the timeout came first. Used by `icosa topic echo` and `icosa log`.
int follow_topic(components::runtime::Participant& participant,
                 const components::runtime::TopicInfo& topic, std::optional<std::uint32_t> robot_id,
                 const FollowLimits& limits,
                 const std::function<bool(const nlohmann::ordered_json&)>& accept);

}  // namespace icosa::apps::cli
