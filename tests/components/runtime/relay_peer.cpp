// A second process for the inter-process tests: hosts one component that
// republishes every MuscleState from test/relay_in on test/relay_out
// unchanged, until SIGTERM/SIGINT.
#include <fmt/core.h>

#include "components/runtime/component.hpp"
#include "components/runtime/participant.hpp"
#include "components/runtime/termination_signal.hpp"

namespace {

using namespace icosa;

class Relay final : public components::runtime::Component {
 public:
  using Component::Component;

 private:
  void on_configure(components::runtime::Parameters&) override {
    out_ = create_publisher(components::runtime::TopicSpec<msg::MuscleState>{
        "test/relay_out", components::runtime::QosPreset::command});
    create_subscription(
        components::runtime::TopicSpec<msg::MuscleState>{"test/relay_in",
                                                         components::runtime::QosPreset::command},
        [this](const msg::MuscleState& sample) { out_.publish(sample); });
  }
  components::runtime::Publisher<msg::MuscleState> out_;
};

}  // namespace

int main() {
  components::runtime::block_termination_signals();
  auto participant =
      components::runtime::Participant::get_or_create(components::runtime::apply_environment({}));
  auto relay = components::runtime::make_component<Relay>(components::runtime::ComponentContext{
      "relay", "relay", participant, std::make_shared<components::runtime::WallClock>()});
  relay->configure();
  relay->activate();
  fmt::print("relay ready\n");
  std::fflush(stdout);
  components::runtime::wait_for_termination(std::nullopt);
  relay->shutdown();
  return 0;
}
