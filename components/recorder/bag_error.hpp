#pragma once

#include "sim/config/user_error.hpp"

namespace icosa::components::recorder {

// A mistake a user can make with a bag (no such file, not a bag, a topic it lacks, an output
// that exists): the CLI prints it as one line and exits with the usage-error status.
using BagError = sim::config::UserErrorKind<struct BagErrorTag>;

}  // namespace icosa::components::recorder
