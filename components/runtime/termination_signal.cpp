#include "components/runtime/termination_signal.hpp"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <ctime>

namespace icosa::components::runtime {
namespace {

sigset_t termination_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR1);  // request_termination()
  return set;
}

}  // namespace

const int kEndRequested = SIGUSR1;

void request_termination() { kill(getpid(), SIGUSR1); }  // to the process, not this thread

void block_termination_signals() {
  const sigset_t set = termination_set();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

int wait_for_termination(std::optional<double> timeout_s) {
  const sigset_t set = termination_set();
  if (!timeout_s) {
    while (true) {
      const int result = sigwaitinfo(&set, nullptr);
      if (result > 0) return result;
      // EINTR: another signal interrupted the wait; wait again.
    }
  }
  // A negative, NaN or absurd timeout must not reach sigtimedwait (EINVAL would spin here).
  constexpr double kLongestWaitS = 1e9;  // 31 years
  const double wait_s = std::isnan(*timeout_s) ? 0.0 : std::clamp(*timeout_s, 0.0, kLongestWaitS);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  while (true) {
    const double left_s = std::max(
        0.0, std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count());
    const double whole = std::floor(left_s);
    timespec timeout{static_cast<time_t>(whole), static_cast<long>((left_s - whole) * 1e9)};
    const int result = sigtimedwait(&set, nullptr, &timeout);
    if (result > 0) return result;
    if (errno != EINTR) return 0;  // EAGAIN: the time is up
  }
}

int poll_termination() { return wait_for_termination(0.0); }

}  // namespace icosa::components::runtime
