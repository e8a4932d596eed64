#pragma once

#include <optional>

namespace icosa::components::runtime {

// Blocks SIGINT and SIGTERM in the calling thread and every thread it starts
// later. Call first thing in main(), before Fast DDS starts its threads, so
// that wait_for_termination() is the only place the signals arrive.
void block_termination_signals();

// Waits for SIGINT/SIGTERM, request_termination(), or `timeout_s` seconds when given.
// Returns the signal number (kEndRequested for request_termination), or 0 on timeout.
// A negative or NaN timeout waits not at all. A wait interrupted by another signal goes on
// until the same deadline.
int wait_for_termination(std::optional<double> timeout_s);

// Takes a pending SIGINT/SIGTERM/request without waiting: its number, or 0 when none is. For
// long work between waits (a container starting thousands of components), so that Ctrl-C
// is honoured there too.
int poll_termination();

// Ends wait_for_termination() from any thread: a component whose work is done (a world at
// the end of its duration, with end_run set) ends the run it is hosted in.
void request_termination();
extern const int kEndRequested;

}  // namespace icosa::components::runtime
