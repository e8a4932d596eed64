#pragma once

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/runtime/component.hpp"
#include "sim/config/user_error.hpp"

namespace icosa::components::runtime {

// Thrown for a component type nobody registered; the message lists the known ones.
using UnknownComponentError = sim::config::UserErrorKind<struct UnknownComponentErrorTag>;

// A type name registered twice (by two plugins, or a plugin and icosa itself).
class DuplicateComponentError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// Component types by name, so a container file can name what it hosts.
class ComponentRegistry {
 public:
  using Factory = std::function<ComponentPtr(ComponentContext)>;

  // Registers `type`; registering a name twice is a DuplicateComponentError naming both
  // origins.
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
    std::string origin;  // "built-in", or the plugin library that registered it
  };
  const std::map<std::string, Entry>& entries() const { return entries_; }
  std::string known_names() const;

  // Who registers the types added from now on (a plugin loader sets its library).
  void set_origin(std::string origin) { origin_ = std::move(origin); }

 private:
  std::map<std::string, Entry> entries_;
  std::string origin_ = "built-in";
};

}  // namespace icosa::components::runtime
