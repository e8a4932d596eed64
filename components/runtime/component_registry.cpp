#include "components/runtime/component_registry.hpp"

namespace icosa::runtime {

void ComponentRegistry::add(const std::string& type, const std::string& description,
                            Factory factory) {
  if (!entries_.emplace(type, Entry{description, std::move(factory)}).second) {
    throw std::logic_error("component type '" + type + "' is registered twice");
  }
}

std::string ComponentRegistry::known_names() const {
  std::string names;
  for (const auto& [type, entry] : entries_) names += (names.empty() ? "" : ", ") + type;
  return names.empty() ? "none" : names;
}

ComponentPtr ComponentRegistry::create(ComponentContext context) const {
  const auto found = entries_.find(context.type);
  if (found == entries_.end()) {
    throw UnknownComponentError("unknown component type '" + context.type +
                                "'; known types: " + known_names());
  }
  return found->second.factory(std::move(context));
}

}  // namespace icosa::runtime
