#pragma once

#include <vector>

// The open-loop signal of dissertation 4.1: a period t split into n equal sub-intervals (the
// complexity degree), each with a preferred rest length y_k; the world's motor slews toward
// the current y_k at its speed, so the actual rest length traces trapezoids, zigzags or
// stairs. One signal per muscle; an optional phase shifts it in time. Plain C++.
namespace icosa::coordination::locomotion::openloop {

struct PeriodicSignal {
  double period_s = 4.0;
  std::vector<double> preferred_m;  // y_1 .. y_n
  double phase_s = 0.0;             // the signal at time x is the unshifted one at x + phase

  // The sub-interval in force at time `time_s` (0 .. n-1), and its preferred rest length.
  std::size_t interval_at(double time_s) const;
  double preferred_at(double time_s) const;
};

// Throws std::invalid_argument naming what is wrong: a non-positive period, no sub-interval,
// or a preferred length outside [min_m, max_m] (the motor's range).
void validate(const PeriodicSignal& signal, double min_m, double max_m);

// The rest length a motor of speed `speed_m_s` reaches, starting at `start_m` at time 0 and
// stepping `step_s` at a time toward the signal (as sim::world::World's motors do without load):
// what a real robot's motor would trace. Sampled at every step up to `duration_s`.
std::vector<double> slewed_rest_lengths(const PeriodicSignal& signal, double start_m,
                                        double speed_m_s, double step_s, double duration_s);

}  // namespace icosa::coordination::locomotion::openloop
