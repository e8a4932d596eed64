#pragma once

// How the policy files write a list of numbers: a YAML flow sequence, "[0.92, 0.78, 0.94]",
// each number as the stream writes it (the policy files set 17 digits, enough to read the
// same double back).

#include <cstddef>
#include <ostream>
#include <vector>

namespace icosa::coordination::locomotion {

template <class T>
void write_flow_list(std::ostream& out, const std::vector<T>& values) {
  out << '[';
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
  out << ']';
}

}  // namespace icosa::coordination::locomotion
