#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include "components/runtime/component.hpp"
#include "components/runtime/component_registry.hpp"
#include "components/runtime/container_config.hpp"
#include "components/runtime/sim_clock_feed.hpp"

namespace icosa::components::runtime {

// Hosts the components a container file names, on the process's participant.
// Construction checks every type name first (an unknown one fails before any
// DDS entity exists), then creates the components unconfigured.
// Thrown by configure()/activate() when their stop check asked to stop (Ctrl-C while a large
// container starts): everything started so far has been shut down again.
class StartInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Container {
 public:
  // Asked between components while starting; true stops the start (StartInterrupted).
  using StopCheck = std::function<bool()>;

  Container(const ContainerConfig& config, const ComponentRegistry& registry);
  ~Container();

  // Configures every component in file order (each reads and checks its parameters and
  // creates its entities; none runs yet); a sim::config::ConfigError names the entry, and every
  // component is then shut down: nothing is left half-started.
  void configure(const StopCheck& stop = {});
  // Activates them in file order; if one fails, those before it are deactivated again (and
  // count as never having run: they write no results).
  void activate(const StopCheck& stop = {});
  void deactivate();
  // Shuts every component down in reverse order; safe to call twice.
  void shutdown();

  const std::vector<ComponentPtr>& components() const { return components_; }
  Participant& participant() { return *participant_; }
  Clock& clock() { return *clock_; }

 private:
  ContainerConfig config_;
  std::shared_ptr<Participant> participant_;
  std::shared_ptr<Clock> clock_;
  std::unique_ptr<SimClockFeed> clock_feed_;
  std::vector<ComponentPtr> components_;
};

}  // namespace icosa::components::runtime
