#pragma once

#include <chrono>

#include "components/runtime/component.hpp"

namespace icosa::components::demo {

// Publishes a simulated clock that runs at real_time_factor times wall time,
// for running sim-clock components without a world (the world publishes the
// clock itself). It keeps time on the wall clock, so host it in a container
// with `clock: wall`.
//
// Parameters: rate_hz 100, real_time_factor 1. Publishes clock.
class ClockSource final : public runtime::Component {
 public:
  using Component::Component;

 private:
  void on_configure(runtime::Parameters& params) override;
  void on_activate() override;
  void tick();

  double real_time_factor_ = 1.0;
  double sim_time_s_ = 0.0;
  std::chrono::steady_clock::time_point last_tick_;
  runtime::Publisher<msg::Clock> out_;
};

}  // namespace icosa::components::demo
