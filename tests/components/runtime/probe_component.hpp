#pragma once

#include <mutex>
#include <vector>

#include "components/runtime/component.hpp"
#include "tests/support/test_support.hpp"

namespace icosa::testing {

// A test component that publishes on a topic and records what it receives
// on the same topic (optionally through a robot filter).
template <class Message>
class Probe final : public components::runtime::Component {
 public:
  Probe(components::runtime::ComponentContext context, components::runtime::TopicSpec<Message> spec,
        components::runtime::SubscriptionOptions options = {}, bool subscribe = true)
      : Component(std::move(context)), spec_(spec), options_(options), subscribe_(subscribe) {}

  bool publish(const Message& message) { return out_.publish(message); }
  int matched_readers() const { return out_.matched_subscriptions(); }

  std::vector<Message> received() const {
    std::lock_guard lock(mutex_);
    return received_;
  }
  std::size_t received_count() const {
    std::lock_guard lock(mutex_);
    return received_.size();
  }

 private:
  // A test checks what the world does: it may read the truth.
  bool observes_ground_truth() const override { return true; }
  void on_configure(components::runtime::Parameters&) override {
    out_ = create_publisher(spec_);
    if (!subscribe_) return;
    create_subscription(
        spec_,
        [this](const Message& message) {
          std::lock_guard lock(mutex_);
          received_.push_back(message);
        },
        options_);
  }

  components::runtime::TopicSpec<Message> spec_;
  components::runtime::SubscriptionOptions options_;
  bool subscribe_;
  components::runtime::Publisher<Message> out_;
  mutable std::mutex mutex_;
  std::vector<Message> received_;
};

inline components::runtime::ComponentContext test_context(const std::string& name) {
  return components::runtime::ComponentContext{name, "probe", test_participant(),
                                               std::make_shared<components::runtime::WallClock>()};
}

// A MuscleState whose every field depends on `index`, so any mix-up shows.
inline msg::MuscleState distinct_muscle_state(std::uint32_t robot_id, int index) {
  msg::MuscleState state;
  state.robot_id(robot_id);
  state.stamp().sec(1000 + index);
  state.stamp().nanosec(static_cast<std::uint32_t>(index * 7 + 3));
  for (int i = 0; i < 24; ++i) {
    state.rest_lengths_m()[i] = 0.7 + 0.001 * i + index;
    state.lengths_m()[i] = 0.9 + 0.002 * i - index;
    state.tensions_n()[i] = 100.0 * i + 0.5 * index;
  }
  return state;
}

}  // namespace icosa::testing
