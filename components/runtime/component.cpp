#include "components/runtime/component.hpp"

#include <exception>

#include <fmt/core.h>

#include <cmath>

#include "components/runtime/dds_qos.hpp"
#include "components/runtime/log_publisher.hpp"
#include "components/runtime/participant.hpp"
#include "components/runtime/status_announcer.hpp"
#include "components/runtime/subscription.hpp"
#include "components/runtime/writer_handle.hpp"

namespace icosa::components::runtime {

Component::Component(ComponentContext context)
    : context_(std::move(context)),
      executor_(std::make_unique<Executor>(context_.clock, context_.name)) {
  if ((!context_.participant && !context_.describing) || !context_.clock) {
    throw std::invalid_argument("component '" + context_.name +
                                "' needs a participant and a clock");
  }
}

Component::~Component() { release_entities(); }

void Component::require_state(LifecycleState expected, const char* transition) const {
  if (state() != expected) {
    throw LifecycleError("component '" + name() + "': cannot " + transition + " while " +
                         std::string(to_string(state())) + " (needs " +
                         std::string(to_string(expected)) + ")");
  }
  if (executor_->in_callback()) {
    throw LifecycleError("component '" + name() + "': cannot " + transition +
                         " from inside its own callback");
  }
}

void Component::set_state(LifecycleState state) {
  std::lock_guard lock(status_mutex_);
  state_.store(state, std::memory_order_release);
  if (context_.describing) return;  // nobody to announce to
  participant().status_announcer().announce(name(), type(), state, status_level_, status_message_);
}

void Component::report(StatusLevel level, const std::string& message) {
  log(level == StatusLevel::error     ? LogLevel::error
      : level == StatusLevel::warning ? LogLevel::warning
                                      : LogLevel::info,
      message.empty() ? std::string("status ok") : message);
  std::lock_guard lock(status_mutex_);
  status_level_ = level;
  status_message_ = message;
  participant().status_announcer().announce(name(), type(), state(), level, message);
}

void Component::configure() {
  Parameters none;
  configure(none);
}

void Component::configure(Parameters& params) {
  require_state(LifecycleState::unconfigured, "configure");
  params.set_component(name());
  executor_->run_exclusive([&] { on_configure(params); });
  params.reject_unread();
  set_state(LifecycleState::inactive);
}

void Component::activate() {
  require_state(LifecycleState::inactive, "activate");
  active_->store(true, std::memory_order_release);
  executor_->set_enabled(true);
  try {
    executor_->run_exclusive([&] { on_activate(); });
  } catch (...) {
    executor_->set_enabled(false);
    active_->store(false, std::memory_order_release);
    throw;
  }
  set_state(LifecycleState::active);
  ran_.store(true, std::memory_order_release);
  for (auto& subscription : subscriptions_) subscription->deliver_pending();
}

void Component::roll_back_activation() {
  if (state() == LifecycleState::active) deactivate();
  ran_.store(false, std::memory_order_release);
}

void Component::deactivate() {
  require_state(LifecycleState::active, "deactivate");
  active_->store(false, std::memory_order_release);
  executor_->set_enabled(false);
  executor_->run_exclusive([&] { on_deactivate(); });
  set_state(LifecycleState::inactive);
}

void Component::shutdown() {
  if (state() == LifecycleState::finalized) return;
  if (executor_->in_callback()) {
    throw LifecycleError("component '" + name() + "': cannot shut down from its own callback");
  }
  // The entities are released and the component finalized even when a hook throws (a
  // summary that cannot be written): the failure is passed on after that.
  std::exception_ptr failure;
  try {
    if (state() == LifecycleState::active) deactivate();
    if (state() == LifecycleState::inactive) {
      executor_->run_exclusive([&] {
        try {
          if (ran()) on_finish();
        } catch (...) {
          failure = std::current_exception();  // on_shutdown still releases what it holds
        }
        on_shutdown();
      });
    }
  } catch (...) {
    failure = std::current_exception();
  }
  release_entities();
  set_state(LifecycleState::finalized);
  if (failure) std::rethrow_exception(failure);
}

void Component::release_entities() {
  active_->store(false, std::memory_order_release);
  executor_->stop();
  subscriptions_.clear();
  for (auto& writer : writers_) participant().publisher()->delete_datawriter(writer->native());
  writers_.clear();
}

WriterHandle* Component::make_writer(std::string_view topic_name, const MessageType& type,
                                     QosPreset qos) {
  if (context_.describing) throw sim::config::ParametersDeclared{};
  auto* topic = participant().topic(topic_name, type);
  auto* writer = participant().publisher()->create_datawriter(topic, writer_qos(qos));
  if (writer == nullptr) {
    const auto& security = participant().config().security;
    std::string partitions;
    for (const auto& p : participant().config().partitions) {
      partitions += (partitions.empty() ? "" : ",") + p;
    }
    throw std::runtime_error(
        "component '" + name() + "': cannot create a writer on topic '" + topic->get_name() + "'" +
        (security ? " in partitions [" + partitions + "]: the DDS Security permissions of '" +
                        security->identity + "' (" + security->dir + "/permissions/" +
                        security->identity + ".xml) do not allow it"
                  : std::string()));
  }
  writers_.push_back(std::make_unique<WriterHandle>(writer));
  return writers_.back().get();
}

void Component::add_subscription(std::string_view topic, const MessageType& type, QosPreset qos,
                                 const SubscriptionOptions& options, ErasedDelivery delivery) {
  if (context_.describing) throw sim::config::ParametersDeclared{};
  if (options.robot_id && !type.has_robot_id) {
    throw std::logic_error("topic '" + std::string(topic) + "' has no robot_id to filter on");
  }
  if (topic == topics::ground_truth.name && !observes_ground_truth()) {
    throw sim::config::ConfigError(
        "component '" + name() + "' (type " + context_.type +
        ") subscribes to ground_truth, which no real robot publishes: a controller reads "
        "robot_state (a state_estimator's output); only scorers, viewers and tests read the "
        "truth (Component::observes_ground_truth)");
  }
  subscriptions_.push_back(std::make_unique<Subscription>(participant(), *executor_,
                                                          participant().topic(topic, type), qos,
                                                          options, std::move(delivery)));
}

void Component::create_timer(Timestamp period, std::function<void()> callback) {
  if (context_.describing) throw sim::config::ParametersDeclared{};
  executor_->add_timer(period, std::move(callback));
}

void Component::create_timer_hz(double rate_hz, std::function<void()> callback) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    throw std::invalid_argument("component '" + name() + "': timer rate must be positive");
  }
  create_timer(from_seconds(1.0 / rate_hz), std::move(callback));
}

void Component::log(LogLevel level, const std::string& message) const {
  if (level == LogLevel::warning || level == LogLevel::error) {
    fmt::print(stderr, "[{}] {}: {}\n", name(), to_string(level), message);
  } else {
    fmt::print(stderr, "[{}] {}\n", name(), message);
  }
  participant().log_publisher().publish(level, name(), message, now());
}

void ShutdownThenDelete::operator()(Component* component) const noexcept {
  try {
    component->shutdown();
  } catch (const std::exception& error) {
    fmt::print(stderr, "[{}] shutdown failed: {}\n", component->name(), error.what());
  }
  delete component;
}

}  // namespace icosa::components::runtime
