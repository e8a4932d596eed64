#include "components/runtime/component_registry.hpp"

namespace icosa::components::runtime {

void ComponentRegistry::add(const std::string& type, const std::string& description,
                            Factory factory) {
  const auto [found, added] =
      entries_.emplace(type, Entry{description, std::move(factory), origin_});
  if (!added) {
    throw DuplicateComponentError("component type '" + type + "' from " + origin_ +
                                  " is already registered by " + found->second.origin);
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

}  // namespace icosa::components::runtime
