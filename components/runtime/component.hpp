#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

#include "components/runtime/clock.hpp"
#include "components/runtime/executor.hpp"
#include "components/runtime/lifecycle.hpp"
#include "components/runtime/log_level.hpp"
#include "components/runtime/parameters.hpp"
#include "components/runtime/publisher.hpp"
#include "components/runtime/sample_source.hpp"
#include "components/runtime/state_source.hpp"
#include "components/runtime/status_level.hpp"
#include "components/runtime/subscription_options.hpp"
#include "components/runtime/topics.hpp"

namespace icosa::components::runtime {

// The process's DDS participant (participant.hpp: for tools that need Fast DDS itself) and
// the runtime's reader: components reach DDS only through this interface.
class Participant;
class SubscriptionBase;

// What a component is given by whoever hosts it.
struct ComponentContext {
  std::string name;  // unique within its container
  std::string type;  // registered type name, e.g. "demo_robot"
  std::shared_ptr<Participant> participant;
  std::shared_ptr<Clock> clock;
  // Only its parameters are wanted (icosa components --params): no participant is needed, and
  // configure() ends at the first publisher, subscription or timer
  // (sim::config::ParametersDeclared).
  bool describing = false;
  // The mission's state source (its `state:`): what a state estimator publishes.
  StateSource state = StateSource::estimated;
};

// The contract every component implements. A component creates its
// publishers, subscriptions and timers in on_configure() and does its work in
// their callbacks, which run one at a time (see Executor) and only while the
// component is active. Override only the hooks you need.
//
// Lifecycle (see LifecycleState): configure() reads parameters and creates
// entities; activate() opens publishers, subscriptions and timers;
// deactivate() closes them again; shutdown() releases everything. Each
// transition is announced on component_status.
class Component {
 public:
  explicit Component(ComponentContext context);
  virtual ~Component();
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  // unconfigured -> inactive. Unread parameters are an error (typos).
  void configure(Parameters& params);
  void configure();  // with no parameters
  // inactive -> active
  void activate();
  // active -> inactive
  void deactivate();
  // any -> finalized (deactivates first). Safe to call twice. Calls on_finish() first when
  // the component ran, then on_shutdown().
  void shutdown();
  // Undoes an activate() that was part of a start that failed as a whole (the container's all
  // or nothing): the component deactivates and counts as never having run.
  void roll_back_activation();

  // True once activate() succeeded and was not rolled back: the component has results.
  bool ran() const { return ran_.load(std::memory_order_acquire); }

  LifecycleState state() const { return state_.load(std::memory_order_acquire); }
  // Whether this component may subscribe to ground_truth: only what scores, shows or checks a
  // run (a scorer, a monitor, the world, an estimator told to copy the truth). A controller
  // reads robot_state, what a real robot's estimator publishes too; subscribing to
  // ground_truth without saying so here is a configuration error.
  virtual bool observes_ground_truth() const { return false; }

  const std::string& name() const { return context_.name; }
  const std::string& type() const { return context_.type; }

 protected:
  virtual void on_configure(Parameters& /*params*/) {}
  virtual void on_activate() {}
  virtual void on_deactivate() {}
  virtual void on_shutdown() {}
  // Writes what the run produced (summaries, results): called once at shutdown, and only when
  // the component ran, so a start that failed leaves earlier results untouched. Write files
  // with sim::config::write_file_atomically, so a crash mid-write leaves the old file whole.
  virtual void on_finish() {}

  template <class Message>
  Publisher<Message> create_publisher(const TopicSpec<Message>& spec) {
    return Publisher<Message>(make_writer(spec.name, message_type<Message>(), spec.qos), active_);
  }

  // `callback` takes the sample, or the sample and its writer (SampleSource).
  template <class Message, class Callback>
  void create_subscription(const TopicSpec<Message>& spec, Callback&& callback,
                           const SubscriptionOptions& options = {}) {
    add_subscription(spec.name, message_type<Message>(), spec.qos, options,
                     erase_delivery<Message>(std::forward<Callback>(callback)));
  }

  // Calls `callback` every `period` of this component's clock while active.
  void create_timer(Timestamp period, std::function<void()> callback);
  void create_timer_hz(double rate_hz, std::function<void()> callback);

  Timestamp now() const { return context_.clock->now(); }
  StateSource mission_state() const { return context_.state; }
  Clock& clock() const { return *context_.clock; }
  Participant& participant() const { return *context_.participant; }
  // Prints "[name] message" to stderr and publishes it on the topic `log` (stamped with
  // now(), so sim time under a sim clock), where `icosa log` and other processes see it.
  void log(const std::string& message) const { log(LogLevel::info, message); }
  void log(LogLevel level, const std::string& message) const;
  // Logs a problem (or its end: level ok) and announces it on component_status with the
  // component's state, where `icosa node list` and other components see it; it stays the
  // component's status until the next report.
  void report(StatusLevel level, const std::string& message);

 private:
  void require_state(LifecycleState expected, const char* transition) const;
  void set_state(LifecycleState state);
  WriterHandle* make_writer(std::string_view topic, const MessageType& type, QosPreset qos);
  void add_subscription(std::string_view topic, const MessageType& type, QosPreset qos,
                        const SubscriptionOptions& options, ErasedDelivery delivery);
  void release_entities();

  ComponentContext context_;
  std::mutex status_mutex_;
  StatusLevel status_level_ = StatusLevel::ok;
  std::string status_message_;
  std::atomic<LifecycleState> state_{LifecycleState::unconfigured};
  std::atomic<bool> ran_{false};
  std::shared_ptr<std::atomic<bool>> active_ = std::make_shared<std::atomic<bool>>(false);
  std::unique_ptr<Executor> executor_;
  std::vector<std::unique_ptr<SubscriptionBase>> subscriptions_;
  std::vector<std::unique_ptr<WriterHandle>> writers_;
};

// Components are owned through this pointer: it shuts the component down
// before deleting it, so no callback runs into a half-destroyed object.
struct ShutdownThenDelete {
  void operator()(Component* component) const noexcept;
};
using ComponentPtr = std::unique_ptr<Component, ShutdownThenDelete>;

template <class ComponentType, class... Args>
ComponentPtr make_component(ComponentContext context, Args&&... args) {
  return ComponentPtr(new ComponentType(std::move(context), std::forward<Args>(args)...));
}

}  // namespace icosa::components::runtime
