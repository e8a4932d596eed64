#include "components/runtime/container.hpp"

#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

namespace icosa::components::runtime {

Container::Container(const ContainerConfig& config, const ComponentRegistry& registry)
    : config_(config) {
  for (const ComponentEntry& entry : config_.components) {
    if (!registry.contains(entry.type)) {
      entry.type_field.fail("unknown component type '" + entry.type +
                            "'; known types: " + registry.known_names());
    }
  }
  participant_ = Participant::get_or_create(config_.participant);
  if (config_.clock == ClockSource::sim) {
    auto sim_clock = std::make_shared<SimClock>();
    clock_feed_ = std::make_unique<SimClockFeed>(participant_, sim_clock);
    clock_ = sim_clock;
  } else {
    clock_ = std::make_shared<WallClock>();
  }
  for (const ComponentEntry& entry : config_.components) {
    components_.push_back(registry.create(
        ComponentContext{entry.name, entry.type, participant_, clock_, false, config_.state}));
  }
}

Container::~Container() {
  try {
    shutdown();
  } catch (const std::exception& error) {
    // Already reported by shutdown(); a destructor must not throw (std::terminate).
  }
}

void Container::configure(const StopCheck& stop) {
  // Every component reads and checks its parameters before any activates (activate() is a
  // separate step): one bad parameter stops the start with nothing running. The ones already
  // configured are shut down at once, so their entities do not linger until destruction.
  try {
    for (std::size_t i = 0; i < components_.size(); ++i) {
      if (stop && stop()) throw StartInterrupted("stopped while configuring");
      Parameters params(config_.components[i].params);
      components_[i]->configure(params);
    }
  } catch (...) {
    try {
      shutdown();
    } catch (const std::exception&) {
      // Reported by shutdown(); the reason the start failed is the error to pass on.
    }
    throw;
  }
}

void Container::activate(const StopCheck& stop) {
  // All or nothing: a component that fails to activate deactivates the ones before it.
  std::size_t activated = 0;
  try {
    for (; activated < components_.size(); ++activated) {
      if (stop && stop()) throw StartInterrupted("stopped while activating");
      components_[activated]->activate();
    }
  } catch (...) {
    while (activated > 0) {
      try {
        components_[--activated]->roll_back_activation();
      } catch (const std::exception& error) {
        std::fprintf(stderr, "icosa: component '%s' failed to deactivate: %s\n",
                     components_[activated]->name().c_str(), error.what());
      }
    }
    throw;
  }
}

void Container::deactivate() {
  for (auto& component : components_) {
    if (component->state() == LifecycleState::active) component->deactivate();
  }
}

void Container::shutdown() {
  // Every component is shut down even when one fails (a summary it cannot write): the others'
  // results and DDS entities must not be left behind. The first failure is thrown at the end.
  std::optional<std::string> first_failure;
  // Everything stops publishing first: with thousands of components, the ones still active
  // kept the CPU busy with samples while the others released their entities (a 3,000-robot
  // container took minutes to shut down).
  for (auto it = components_.rbegin(); it != components_.rend(); ++it) {
    try {
      if ((*it)->state() == LifecycleState::active) (*it)->deactivate();
    } catch (const std::exception&) {
      // shutdown() below deactivates again and reports what fails.
    }
  }
  for (auto it = components_.rbegin(); it != components_.rend(); ++it) {
    try {
      (*it)->shutdown();
    } catch (const std::exception& error) {
      const std::string line =
          "component '" + (*it)->name() + "' failed to shut down: " + error.what();
      std::fprintf(stderr, "icosa: %s\n", line.c_str());
      if (!first_failure) first_failure = line;
    }
  }
  components_.clear();
  clock_feed_.reset();
  if (first_failure) throw std::runtime_error(*first_failure);
}

}  // namespace icosa::components::runtime
