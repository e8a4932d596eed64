// A second process for the inter-process tests: hosts one component that
// republishes every MuscleState from test/relay_in on test/relay_out
// unchanged, until SIGTERM/SIGINT.
#include <fmt/core.h>

#include "components/runtime/component.hpp"
#include "components/runtime/participant.hpp"
#include "components/runtime/termination_signal.hpp"

namespace {

using namespace icosa;

class Relay final : public runtime::Component {
 public:
  using Component::Component;

 private:
  void on_configure(runtime::Parameters&) override {
    out_ = create_publisher(
        runtime::TopicSpec<msg::MuscleState>{"test/relay_out", runtime::QosPreset::command});
    create_subscription(
        runtime::TopicSpec<msg::MuscleState>{"test/relay_in", runtime::QosPreset::command},
        [this](const msg::MuscleState& sample) { out_.publish(sample); });
  }
  runtime::Publisher<msg::MuscleState> out_;
};

}  // namespace

int main() {
  runtime::block_termination_signals();
  auto participant = runtime::Participant::get_or_create(runtime::apply_environment({}));
  auto relay = runtime::make_component<Relay>(runtime::ComponentContext{
      "relay", "relay", participant, std::make_shared<runtime::WallClock>()});
  relay->configure();
  relay->activate();
  fmt::print("relay ready\n");
  std::fflush(stdout);
  runtime::wait_for_termination(std::nullopt);
  relay->shutdown();
  return 0;
}
