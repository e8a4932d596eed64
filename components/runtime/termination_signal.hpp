#pragma once

#include <optional>

namespace icosa::runtime {

// Blocks SIGINT and SIGTERM in the calling thread and every thread it starts
// later. Call first thing in main(), before Fast DDS starts its threads, so
// that wait_for_termination() is the only place the signals arrive.
void block_termination_signals();

// Waits for SIGINT/SIGTERM, or `timeout_s` seconds when given. Returns the
// signal number, or 0 on timeout.
int wait_for_termination(std::optional<double> timeout_s);

}  // namespace icosa::runtime
