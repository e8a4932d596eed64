#include "coordination/experiments/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace icosa::coordination::experiments {

int worker_count(int requested, std::size_t jobs) {
  const int wanted = requested > 0
                         ? requested
                         : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1,
                  static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(wanted), jobs)));
}

std::size_t parallel_for(std::size_t jobs, int workers, const std::function<void(std::size_t)>& job,
                         const std::function<bool()>& stop, JobFailure* failure) {
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> finished{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // guards first
  JobFailure first;
  const auto work = [&] {
    while (!failed.load() && !(stop && stop())) {
      const std::size_t i = next.fetch_add(1);
      if (i >= jobs) break;
      try {
        job(i);
        finished.fetch_add(1);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!first.error) first = {i, std::current_exception()};
        failed.store(true);
      }
    }
  };
  if (jobs > 0) {
    std::vector<std::thread> pool;
    for (int t = 0; t < worker_count(workers, jobs); ++t) pool.emplace_back(work);
    for (auto& thread : pool) thread.join();
  }
  if (first.error) {
    if (failure == nullptr) std::rethrow_exception(first.error);
    *failure = first;
  }
  return finished.load();
}

}  // namespace icosa::coordination::experiments
