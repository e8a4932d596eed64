#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace icosa::sim::world {

// A fixed set of threads that run `task(0) .. task(n-1)` together and return
// when all are done: the world steps its independent shards this way every
// step, so the threads persist (starting one per step would cost more than
// the step). The caller runs task 0 itself.
class StepPool {
 public:
  explicit StepPool(std::size_t tasks);
  ~StepPool();
  StepPool(const StepPool&) = delete;
  StepPool& operator=(const StepPool&) = delete;

  // Runs every task once; rethrows the first exception a task threw.
  void run(const std::function<void(std::size_t)>& task);

 private:
  void worker(std::size_t index);

  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t generation_ = 0;
  std::size_t remaining_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> threads_;
};

}  // namespace icosa::sim::world
