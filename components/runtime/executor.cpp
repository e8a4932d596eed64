#include "components/runtime/executor.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <stdexcept>

namespace icosa::components::runtime {

Executor::Executor(std::shared_ptr<Clock> clock, std::string name)
    : clock_(std::move(clock)), name_(std::move(name)) {
  if (clock_->is_sim()) advance_listener_ = clock_->add_advance_listener([this] { notify(); });
  thread_ = std::thread([this] { thread_main(); });
}

Executor::~Executor() { stop(); }

void Executor::stop() {
  if (advance_listener_ >= 0) {
    clock_->remove_advance_listener(advance_listener_);
    advance_listener_ = -1;
  }
  enabled_.store(false, std::memory_order_release);
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    woken_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

void Executor::notify() {
  {
    std::lock_guard lock(mutex_);
    woken_ = true;
  }
  wake_.notify_all();
}

void Executor::post(std::function<void()> task) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    queue_.push_back(std::move(task));
    pending_.fetch_add(1, std::memory_order_acq_rel);
    woken_ = true;
  }
  wake_.notify_all();
}

void Executor::add_timer(Timestamp period, std::function<void()> callback) {
  if (period <= Timestamp::zero()) throw std::invalid_argument("timer period must be positive");
  run_exclusive([&] {
    std::lock_guard lock(mutex_);
    timers_.push_back(Timer{period, clock_->now() + period, std::move(callback)});
    woken_ = true;
  });
  wake_.notify_all();
}

void Executor::set_enabled(bool enabled) {
  run_exclusive([&] {
    std::lock_guard lock(mutex_);
    if (enabled) {
      const Timestamp now = clock_->now();
      for (auto& timer : timers_) timer.next_due = now + timer.period;
      last_seen_time_ = now;
    } else {
      pending_.fetch_sub(static_cast<int>(queue_.size()), std::memory_order_acq_rel);
      queue_.clear();
    }
    enabled_.store(enabled, std::memory_order_release);
    woken_ = true;
  });
  wake_.notify_all();
}

void Executor::run_exclusive(const std::function<void()>& fn) {
  if (in_callback()) {
    fn();
    return;
  }
  std::lock_guard strand(strand_);
  strand_owner_.store(std::this_thread::get_id(), std::memory_order_release);
  try {
    fn();
  } catch (...) {
    strand_owner_.store(std::thread::id(), std::memory_order_release);
    throw;
  }
  strand_owner_.store(std::thread::id(), std::memory_order_release);
}

void Executor::report_callback_error(const char* what) const {
  fmt::print(stderr, "[{}] callback failed: {}\n", name_, what);
}

Timestamp Executor::earliest_due_locked() const {
  Timestamp earliest = timers_.front().next_due;
  for (const auto& timer : timers_) earliest = std::min(earliest, timer.next_due);
  return earliest;
}

void Executor::fire_due_timers() {
  const Timestamp now = clock_->now();
  if (now < last_seen_time_) {  // The sim clock went back (a world reset).
    std::lock_guard lock(mutex_);
    for (auto& timer : timers_) timer.next_due = now + timer.period;
  }
  last_seen_time_ = now;
  const std::size_t budget = kMaxCatchUp * std::max<std::size_t>(1, timers_.size());
  for (std::size_t fired = 0; fired < budget && enabled(); ++fired) {
    Timer* next = nullptr;
    for (std::size_t i = 0; i < timers_.size(); ++i) {
      Timer& timer = timers_[i];
      if (timer.next_due <= now && (next == nullptr || timer.next_due < next->next_due)) {
        next = &timer;
      }
    }
    if (next == nullptr) return;
    next->next_due += next->period;
    run_in_strand(next->callback);
  }
  for (auto& timer : timers_) {  // Too far behind: skip the missed periods.
    if (timer.next_due <= now) timer.next_due = now + timer.period;
  }
}

void Executor::thread_main() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    woken_ = false;
    if (!queue_.empty()) {
      lock.unlock();
      {
        std::lock_guard strand(strand_);
        std::function<void()> task;
        {
          std::lock_guard queue_lock(mutex_);
          if (!queue_.empty()) {
            task = std::move(queue_.front());
            queue_.pop_front();
            pending_.fetch_sub(1, std::memory_order_acq_rel);
          }
        }
        if (task) run_in_strand(task);
      }
      lock.lock();
      continue;
    }
    if (enabled() && !timers_.empty()) {
      const Timestamp due = earliest_due_locked();
      const Timestamp now = clock_->now();
      if (due <= now || now < last_seen_time_) {
        lock.unlock();
        {
          std::lock_guard strand(strand_);
          fire_due_timers();
        }
        lock.lock();
        continue;
      }
      if (!clock_->is_sim()) {
        wake_.wait_for(lock, due - now, [this] { return woken_; });
        continue;
      }
    }
    wake_.wait(lock, [this] { return woken_; });
  }
}

}  // namespace icosa::components::runtime
