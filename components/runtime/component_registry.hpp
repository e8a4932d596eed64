#pragma once

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/runtime/component.hpp"

namespace icosa::runtime {

// Thrown for a component type nobody registered; the message lists the known ones.
class UnknownComponentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Component types by name, so a container file can name what it hosts.
class ComponentRegistry {
 public:
  using Factory = std::function<ComponentPtr(ComponentContext)>;

  // Registers `type`; registering a name twice is a std::logic_error.
  void add(const std::string& type, const std::string& description, Factory factory);

  template <class ComponentType>
  void add(const std::string& type, const std::string& description) {
    add(type, description,
        [](ComponentContext context) { return make_component<ComponentType>(std::move(context)); });
  }

  bool contains(const std::string& type) const { return entries_.count(type) > 0; }
  // Throws UnknownComponentError naming the known types.
  ComponentPtr create(ComponentContext context) const;

  struct Entry {
    std::string description;
    Factory factory;
  };
  const std::map<std::string, Entry>& entries() const { return entries_; }
  std::string known_names() const;

 private:
  std::map<std::string, Entry> entries_;
};

}  // namespace icosa::runtime
