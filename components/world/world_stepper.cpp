#include "components/world/world_stepper.hpp"

#include <algorithm>
#include <cmath>

#include "components/runtime/termination_signal.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::components::world {

void require_wall_clock(const runtime::Clock& clock, const std::string& component) {
  if (clock.is_sim()) {
    throw sim::config::ConfigError(
        "component '" + component +
        "' drives the simulation; host it in a container with clock: wall");
  }
}

WorldStepper::WorldStepper(runtime::Parameters& params, double step_s, const WorldStreams& d)
    : step_s_(step_s), max_batch_sim_s_(d.max_batch_sim_s) {
  state_every_ = steps_for_rate(
      params.get_in_range("state_rate_hz", d.state_rate_hz, d.min_rate_hz, d.max_rate_hz), step_s);
  clock_every_ = steps_for_rate(
      params.get_in_range("clock_rate_hz", d.clock_rate_hz, d.min_rate_hz, d.max_rate_hz), step_s);
  pacer_ =
      SimPacer(step_s, params.get_in_range("real_time_factor", 1.0, 0.0, 1e6), d.max_batch_sim_s);
  duration_s_ = params.get_in_range("duration_s", 0.0, 0.0, 1e9);
  end_run_ = params.get<bool>("end_run", false);
  if (end_run_ && duration_s_ == 0.0) {
    params.fields().child("end_run").fail("end_run needs a duration_s to end at");
  }
}

void WorldStepper::tick(const std::function<bool()>& ready, const std::function<void(long)>& step) {
  take(pacer_.due_steps(), ready, step);
}

void WorldStepper::tick_to(double target_s, const std::function<bool()>& ready,
                           const std::function<void(long)>& step) {
  const long behind = static_cast<long>(std::floor(target_s / step_s_ + 1e-9)) - steps_;
  const long batch = std::max(1L, std::lround(max_batch_sim_s_ / step_s_));
  take(std::min(behind, batch), ready, step);
}

void WorldStepper::take(long due, const std::function<bool()>& ready,
                        const std::function<void(long)>& step) {
  for (;; --due) {
    const double time_s = static_cast<double>(steps_) * step_s_;
    if (duration_s_ > 0.0 && time_s >= duration_s_ - 0.5 * step_s_) {
      if (end_run_ && !ended_) runtime::request_termination();
      ended_ = true;
      return;
    }
    if (due <= 0 || !ready()) return;
    ++steps_;
    step(steps_);
  }
}

}  // namespace icosa::components::world
