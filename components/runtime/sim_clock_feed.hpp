#pragma once

#include <memory>

#include "components/runtime/clock.hpp"
#include "components/runtime/executor.hpp"
#include "components/runtime/participant.hpp"
#include "components/runtime/subscription.hpp"

namespace icosa::components::runtime {

// Sets a SimClock from the world's clock topic, so that every component of
// the process that uses the clock follows simulated time.
class SimClockFeed {
 public:
  SimClockFeed(std::shared_ptr<Participant> participant, std::shared_ptr<SimClock> clock);
  ~SimClockFeed();

  SimClock& clock() { return *clock_; }

 private:
  std::shared_ptr<Participant> participant_;
  std::shared_ptr<SimClock> clock_;
  Executor executor_;
  std::unique_ptr<Subscription> subscription_;
};

}  // namespace icosa::components::runtime
