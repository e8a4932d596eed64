#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <mutex>

namespace icosa::components::runtime {

// Time since a clock's epoch: the Unix epoch for wall time, the world's start
// for sim time.
using Timestamp = std::chrono::nanoseconds;

// Where components read the time and what drives their timers. A component
// never asks the operating system for the time directly, so the same code runs
// against wall time or against the world's simulated clock.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual Timestamp now() const = 0;
  // True when time advances only as the world publishes it.
  virtual bool is_sim() const = 0;

  // Sim clocks call `listener` after every advance (timers wait on this);
  // wall clocks never call it. The id removes the listener again.
  using ListenerId = int;
  virtual ListenerId add_advance_listener(std::function<void()> listener);
  virtual void remove_advance_listener(ListenerId id);
};

class WallClock final : public Clock {
 public:
  Timestamp now() const override;
  bool is_sim() const override { return false; }
};

// Simulated time, set by whoever reads the world's clock topic. It never runs
// backwards on its own: a jump back (a world reset) is passed on as-is and
// timers restart from the new time.
class SimClock final : public Clock {
 public:
  Timestamp now() const override { return Timestamp(now_ns_.load(std::memory_order_acquire)); }
  bool is_sim() const override { return true; }

  void set_time(Timestamp time);

  ListenerId add_advance_listener(std::function<void()> listener) override;
  void remove_advance_listener(ListenerId id) override;

 private:
  std::atomic<std::int64_t> now_ns_{0};
  std::mutex listeners_mutex_;
  std::map<ListenerId, std::function<void()>> listeners_;
  ListenerId next_id_ = 0;
};

double to_seconds(Timestamp time);
Timestamp from_seconds(double seconds);

}  // namespace icosa::components::runtime
