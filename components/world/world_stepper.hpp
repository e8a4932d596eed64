#pragma once

#include <functional>
#include <string>

#include "components/runtime/clock.hpp"
#include "components/runtime/parameters.hpp"
#include "components/world/sim_pacer.hpp"

namespace icosa::components::world {

// A world component drives sim time, so it must run on the wall clock: throws a
// sim::config::ConfigError naming the component when its container's clock is the sim clock.
void require_wall_clock(const runtime::Clock& clock, const std::string& component);

// The rates and batch a world component streams and steps at, its own defaults.
struct WorldStreams {
  double state_rate_hz = 50.0;
  double clock_rate_hz = 100.0;
  double min_rate_hz = 0.1, max_rate_hz = 1000.0;  // the range either rate may take
  double max_batch_sim_s = 0.05;                   // never step more per tick
};

// What both world components (Simbody and rolling) do from their wall timer: pace fixed steps
// on the wall clock, stop at duration_s, and say after each step which streams are due.
// Reads the parameters state_rate_hz, clock_rate_hz, real_time_factor (1; 0: as fast as
// possible), duration_s (0: no end) and end_run false (true: reaching duration_s ends the
// `icosa run` hosting the world, runtime::request_termination).
class WorldStepper {
 public:
  WorldStepper() = default;
  WorldStepper(runtime::Parameters& params, double step_s, const WorldStreams& defaults);

  void start() { pacer_.start(); }  // on activation
  // Takes the steps now due, each `step(taken)` with the count of steps taken once it is
  // done, stopping early at duration_s or when `ready()` says the world must wait (lockstep)
  // until a later tick.
  void tick(const std::function<bool()>& ready, const std::function<void(long taken)>& step);
  // The same, stepping toward sim time `target_s` (another world's clock) instead of pacing
  // on the wall clock: the steps that do not pass it, at most one batch per call.
  void tick_to(double target_s, const std::function<bool()>& ready,
               const std::function<void(long taken)>& step);

  long steps() const { return steps_; }
  // Whether a clock or a state sample is due once `taken` steps are done.
  bool clock_due(long taken) const { return taken % clock_every_ == 0; }
  bool state_due(long taken) const { return taken % state_every_ == 0; }
  double real_time_factor() const { return pacer_.real_time_factor(); }

 private:
  void take(long due, const std::function<bool()>& ready, const std::function<void(long)>& step);

  SimPacer pacer_;
  double step_s_ = 0.001;
  double max_batch_sim_s_ = 0.05;
  double duration_s_ = 0.0;
  bool end_run_ = false, ended_ = false;
  long clock_every_ = 1, state_every_ = 1;
  long steps_ = 0;
};

}  // namespace icosa::components::world
