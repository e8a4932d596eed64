#include "coordination/experiments/periodic_reporter.hpp"

#include <chrono>
#include <utility>

namespace icosa::coordination::experiments {

PeriodicReporter::PeriodicReporter(double period_s, std::function<void()> report)
    : period_s_(period_s), report_(std::move(report)), thread_([this] { loop(); }) {}

PeriodicReporter::~PeriodicReporter() { stop(); }

void PeriodicReporter::wake() { wake_.notify_all(); }

void PeriodicReporter::stop() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void PeriodicReporter::loop() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, std::chrono::duration<double>(period_s_), [&] { return stopping_; });
    if (stopping_) break;
    lock.unlock();
    report_();
    lock.lock();
  }
}

}  // namespace icosa::coordination::experiments
