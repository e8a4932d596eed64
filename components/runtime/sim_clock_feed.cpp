#include "components/runtime/sim_clock_feed.hpp"

#include "components/runtime/message_time.hpp"

namespace icosa::components::runtime {

SimClockFeed::SimClockFeed(std::shared_ptr<Participant> participant,
                           std::shared_ptr<SimClock> clock)
    : participant_(std::move(participant)),
      clock_(std::move(clock)),
      executor_(std::make_shared<WallClock>(), "sim_clock_feed") {
  executor_.set_enabled(true);
  subscription_ = std::make_unique<Subscription>(
      *participant_, executor_, participant_->topic(topics::clock), topics::clock.qos,
      SubscriptionOptions{}, erase_delivery<msg::Clock>([this](const msg::Clock& sample) {
        clock_->set_time(from_message_time(sample.sim_time()));
      }));
}

SimClockFeed::~SimClockFeed() {
  executor_.stop();
  subscription_.reset();
}

}  // namespace icosa::components::runtime
