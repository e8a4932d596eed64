#include "components/world/sim_pacer.hpp"

#include <algorithm>
#include <cmath>

#include "components/runtime/message_time.hpp"

namespace icosa::components::world {

long steps_for_rate(double rate_hz, double step_s) {
  return std::max(1L, static_cast<long>(std::llround(1.0 / (rate_hz * step_s))));
}

msg::Clock clock_sample(double sim_time_s, double real_time_factor) {
  msg::Clock sample;
  sample.sim_time(runtime::to_message_time(runtime::from_seconds(sim_time_s)));
  sample.real_time_factor(real_time_factor);
  return sample;
}

SimPacer::SimPacer(double step_s, double real_time_factor, double max_batch_sim_s)
    : step_s_(step_s),
      real_time_factor_(real_time_factor),
      max_batch_sim_s_(std::max(max_batch_sim_s, step_s)) {}

void SimPacer::start() { last_ = std::chrono::steady_clock::now(); }

long SimPacer::due_steps() {
  const auto now = std::chrono::steady_clock::now();
  const double wall_s = std::chrono::duration<double>(now - last_).count();
  last_ = now;
  owed_sim_s_ = real_time_factor_ > 0.0
                    ? std::min(owed_sim_s_ + real_time_factor_ * wall_s, max_batch_sim_s_)
                    : max_batch_sim_s_;
  long steps = 0;
  while (owed_sim_s_ >= step_s_) {
    owed_sim_s_ -= step_s_;
    ++steps;
  }
  return steps;
}

}  // namespace icosa::components::world
