#include "apps/cli/topic_follower.hpp"

#include <fmt/core.h>

#include <chrono>

#include "apps/cli/cli_common.hpp"
#include "components/introspection/dynamic_topic_reader.hpp"

namespace icosa::apps::cli {
int follow_topic(components::runtime::Participant& participant,
                 const components::runtime::TopicInfo& topic, std::optional<std::uint32_t> robot_id,
                 const FollowLimits& limits,
                 const std::function<bool(const nlohmann::ordered_json&)>& accept) {
  Mailbox<nlohmann::ordered_json> mailbox;
  components::introspection::DynamicTopicReader reader(
      participant, topic, robot_id, [&](nlohmann::ordered_json s) { mailbox.push(std::move(s)); });
  const auto start = std::chrono::steady_clock::now();
  int accepted = 0;
  const auto done = [&] { return limits.count && accepted >= *limits.count; };
  while (!done()) {
    for (auto& sample : mailbox.take_all()) {
      if (accept(sample)) ++accepted;
      if (done()) break;
    }
    std::fflush(stdout);
    if (done()) break;
    const double waited =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (limits.timeout_s && waited > *limits.timeout_s) {
      fmt::print(stderr, "icosa: no{} sample on '{}' within {} s (got {})\n",
                 accepted > 0 ? "t every" : "", topic.name, *limits.timeout_s, accepted);
      return kExitFailure;
    }
    if (interrupted_within(0.02)) break;
  }
  return kExitOk;
}

}  // namespace icosa::apps::cli
