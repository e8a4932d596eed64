#include "components/runtime/clock.hpp"

#include <cmath>

namespace icosa::components::runtime {

Clock::ListenerId Clock::add_advance_listener(std::function<void()> /*listener*/) { return -1; }
void Clock::remove_advance_listener(ListenerId /*id*/) {}

Timestamp WallClock::now() const {
  return std::chrono::duration_cast<Timestamp>(std::chrono::system_clock::now().time_since_epoch());
}

void SimClock::set_time(Timestamp time) {
  now_ns_.store(time.count(), std::memory_order_release);
  std::lock_guard lock(listeners_mutex_);
  for (auto& [id, listener] : listeners_) listener();
}

Clock::ListenerId SimClock::add_advance_listener(std::function<void()> listener) {
  std::lock_guard lock(listeners_mutex_);
  listeners_.emplace(next_id_, std::move(listener));
  return next_id_++;
}

void SimClock::remove_advance_listener(ListenerId id) {
  std::lock_guard lock(listeners_mutex_);
  listeners_.erase(id);
}

double to_seconds(Timestamp time) { return std::chrono::duration<double>(time).count(); }

Timestamp from_seconds(double seconds) {
  return Timestamp(static_cast<std::int64_t>(std::llround(seconds * 1e9)));
}

}  // namespace icosa::components::runtime
