#pragma once

#include <string>

namespace icosa::bench {

// What every benchmark's JSON report records about when and where it ran.
std::string utc_now();  // "2026-12-13T21:20:00Z"
std::string host_name();

}  // namespace icosa::bench
