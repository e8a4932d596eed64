#pragma once

#include <chrono>

#include "icosa/msg/clock.h"

namespace icosa::components::world {

// Steps between two samples of a stream at `rate_hz` in sim time (at least 1).
long steps_for_rate(double rate_hz, double step_s);

// The clock sample a world publishes at sim time `sim_time_s`.
msg::Clock clock_sample(double sim_time_s, double real_time_factor);

// Paces a fixed-step simulation on the wall clock, for world components that
// step from a periodic wall timer. With a real-time factor f > 0 every call
// owes f times the wall time since the last call (at most max_batch_sim_s, so
// a stall is not caught up in one burst); with f = 0 (as fast as possible) it
// owes one full batch per call. Commands arrive between batches.
class SimPacer {
 public:
  SimPacer() = default;
  // The batch is never less than one step.
  SimPacer(double step_s, double real_time_factor, double max_batch_sim_s);

  // Starts counting wall time now (call on activation).
  void start();
  // The number of steps to take now; they count as taken.
  long due_steps();

  double real_time_factor() const { return real_time_factor_; }

 private:
  double step_s_ = 0.001;
  double real_time_factor_ = 1.0;
  double max_batch_sim_s_ = 0.05;
  double owed_sim_s_ = 0.0;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace icosa::components::world
