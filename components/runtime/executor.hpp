#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "components/runtime/clock.hpp"

namespace icosa::components::runtime {

// Runs one component's callbacks (subscriptions and timers), never two at a
// time, so a component needs no locks of its own.
//
// Data callbacks run inline on the thread that delivers the sample (DDS's
// listener thread, or the publishing thread for same-process delivery) when the
// component is idle: that keeps a message hop free of thread switches. When the
// component is busy, or the delivery is re-entrant (a component receiving its
// own sample while it publishes), the callback is queued in order to the
// executor's own thread, which also runs the timers. Nothing runs while the
// executor is disabled (the component is not active).
class Executor {
 public:
  Executor(std::shared_ptr<Clock> clock, std::string name);
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  // Runs `callback` on this thread if the component is idle and nothing is
  // queued; returns false when it must be queued instead (nothing ran). Lets
  // a caller pass the sample by reference and copy it only when queuing.
  template <class Callback>
  bool try_run_inline(Callback& callback) {
    if (!enabled_.load(std::memory_order_acquire)) return true;  // dropped
    if (in_callback() || pending_.load(std::memory_order_acquire) != 0 || !strand_.try_lock()) {
      return false;
    }
    run_in_strand(callback);
    strand_.unlock();
    return true;
  }

  // Runs `callback` now when possible, else queues it (see above).
  template <class Callback>
  void dispatch(Callback&& callback) {
    if (!try_run_inline(callback)) post(std::function<void()>(std::forward<Callback>(callback)));
  }

  // Queues `task` for the executor thread.
  void post(std::function<void()> task);

  // A timer firing every `period` of the executor's clock while enabled. When
  // more than a period late (a sim clock that jumped, a slow callback) it
  // fires once per missed period, up to kMaxCatchUp, then skips ahead.
  void add_timer(Timestamp period, std::function<void()> callback);
  static constexpr int kMaxCatchUp = 1000;

  // Enabling (re)starts every timer one period from now; disabling drops
  // queued work and waits until no callback is running.
  void set_enabled(bool enabled);
  bool enabled() const { return enabled_.load(std::memory_order_acquire); }

  // Runs `fn` while holding the strand: excludes every callback. Used by
  // lifecycle transitions.
  void run_exclusive(const std::function<void()>& fn);

  // True on a thread that is running one of this executor's callbacks.
  bool in_callback() const {
    return strand_owner_.load(std::memory_order_acquire) == std::this_thread::get_id();
  }

  // Stops and joins the thread; later dispatches are dropped.
  void stop();

 private:
  struct Timer {
    Timestamp period;
    Timestamp next_due;
    std::function<void()> callback;
  };

  template <class Callback>
  void run_in_strand(Callback& callback) {
    strand_owner_.store(std::this_thread::get_id(), std::memory_order_release);
    if (enabled_.load(std::memory_order_acquire)) {
      try {
        callback();
      } catch (const std::exception& error) {
        report_callback_error(error.what());
      } catch (...) {
        report_callback_error("unknown exception");
      }
    }
    strand_owner_.store(std::thread::id(), std::memory_order_release);
  }

  // A throwing callback is logged and the component goes on.
  void report_callback_error(const char* what) const;

  void thread_main();
  void notify();
  // Fires due timers in time order. Caller holds the strand.
  void fire_due_timers();
  // Earliest next_due of all timers; caller holds mutex_, timers_ not empty.
  Timestamp earliest_due_locked() const;

  std::shared_ptr<Clock> clock_;
  std::string name_;
  Clock::ListenerId advance_listener_ = -1;

  std::mutex strand_;
  std::atomic<std::thread::id> strand_owner_{};
  std::atomic<bool> enabled_{false};
  std::atomic<int> pending_{0};

  std::mutex mutex_;  // guards queue_, the timer list, stopping_, woken_
  std::condition_variable wake_;
  std::deque<std::function<void()>> queue_;
  // A deque: callbacks may add timers while one fires (references stay valid).
  std::deque<Timer> timers_;
  Timestamp last_seen_time_{0};
  bool stopping_ = false;
  bool woken_ = false;
  std::thread thread_;
};

}  // namespace icosa::components::runtime
