#include "components/runtime/state_source.hpp"

namespace icosa::components::runtime {

const char* to_string(StateSource source) {
  return source == StateSource::estimated ? "estimated" : "ground_truth";
}

std::optional<StateSource> state_source_named(const std::string& name) {
  if (name == "estimated") return StateSource::estimated;
  if (name == "ground_truth") return StateSource::ground_truth;
  return std::nullopt;
}

}  // namespace icosa::components::runtime
