#pragma once

#include <stdexcept>

namespace icosa::recorder {

// A mistake a user can make with a bag (no such file, not a bag, a topic it lacks, an output
// that exists): the CLI prints it as one line and exits with the usage-error status.
class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace icosa::recorder
