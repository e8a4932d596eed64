#pragma once

namespace icosa::components::runtime {

// A component's own report: fine, or a problem worth a person's attention.
enum class StatusLevel { ok, warning, error };

}  // namespace icosa::components::runtime
