#include "components/runtime/termination_signal.hpp"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <ctime>

namespace icosa::runtime {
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
  while (true) {
    int result;
    if (timeout_s) {
      const double whole = std::floor(*timeout_s);
      timespec timeout{static_cast<time_t>(whole), static_cast<long>((*timeout_s - whole) * 1e9)};
      result = sigtimedwait(&set, nullptr, &timeout);
    } else {
      result = sigwaitinfo(&set, nullptr);
    }
    if (result > 0) return result;
    if (errno == EAGAIN) return 0;
    // EINTR: another signal interrupted the wait; wait again.
  }
}

}  // namespace icosa::runtime
