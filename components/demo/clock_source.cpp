#include "components/demo/clock_source.hpp"

#include "components/runtime/message_time.hpp"

namespace icosa::components::demo {

void ClockSource::on_configure(runtime::Parameters& params) {
  if (clock().is_sim()) {
    throw sim::config::ConfigError(
        "component '" + name() + "' drives the sim clock; host it in a container with clock: wall");
  }
  const double rate_hz = params.get_in_range("rate_hz", 100.0, 0.1, 10000.0);
  real_time_factor_ = params.get_in_range("real_time_factor", 1.0, 1e-6, 1e6);
  out_ = create_publisher(runtime::topics::clock);
  create_timer_hz(rate_hz, [this] { tick(); });
}

void ClockSource::on_activate() { last_tick_ = std::chrono::steady_clock::now(); }

void ClockSource::tick() {
  const auto wall_now = std::chrono::steady_clock::now();
  sim_time_s_ += real_time_factor_ * std::chrono::duration<double>(wall_now - last_tick_).count();
  last_tick_ = wall_now;
  msg::Clock sample;
  sample.sim_time(runtime::to_message_time(runtime::from_seconds(sim_time_s_)));
  sample.real_time_factor(real_time_factor_);
  out_.publish(sample);
}

}  // namespace icosa::components::demo
