#pragma once

namespace icosa::runtime {

// A component's own report: fine, or a problem worth a person's attention.
enum class StatusLevel { ok, warning, error };

}  // namespace icosa::runtime
