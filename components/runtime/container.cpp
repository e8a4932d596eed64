#include "components/runtime/container.hpp"

namespace icosa::runtime {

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
    components_.push_back(
        registry.create(ComponentContext{entry.name, entry.type, participant_, clock_}));
  }
}

Container::~Container() { shutdown(); }

void Container::configure() {
  // Every component reads and checks its parameters before any activates (activate() is a
  // separate step): one bad parameter stops the start with nothing running. The ones already
  // configured are shut down at once, so their entities do not linger until destruction.
  try {
    for (std::size_t i = 0; i < components_.size(); ++i) {
      Parameters params(config_.components[i].params);
      components_[i]->configure(params);
    }
  } catch (...) {
    shutdown();
    throw;
  }
}

void Container::activate() {
  // All or nothing: a component that fails to activate deactivates the ones before it.
  std::size_t activated = 0;
  try {
    for (; activated < components_.size(); ++activated) components_[activated]->activate();
  } catch (...) {
    while (activated > 0) components_[--activated]->deactivate();
    throw;
  }
}

void Container::deactivate() {
  for (auto& component : components_) {
    if (component->state() == LifecycleState::active) component->deactivate();
  }
}

void Container::shutdown() {
  for (auto it = components_.rbegin(); it != components_.rend(); ++it) (*it)->shutdown();
  components_.clear();
  clock_feed_.reset();
}

}  // namespace icosa::runtime
