#pragma once

// A thread that calls report() every period and whenever woken, until stopped: the progress
// line of a run of jobs (experiment runs, trials), kept apart from the workers.

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace icosa::coordination::experiments {

class PeriodicReporter {
 public:
  // Starts the thread; report() runs on it, never after stop() returned.
  PeriodicReporter(double period_s, std::function<void()> report);
  ~PeriodicReporter();  // stop()
  PeriodicReporter(const PeriodicReporter&) = delete;
  PeriodicReporter& operator=(const PeriodicReporter&) = delete;

  void wake();  // report now (e.g. a job finished)
  void stop();  // and join the thread

 private:
  void loop();

  double period_s_;
  std::function<void()> report_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace icosa::coordination::experiments
