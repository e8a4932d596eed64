// Controllers never read ground truth: the runtime refuses a subscription to it from any
// component that does not say it observes the truth, and among the built-in types only those
// that score, show or check a run say so.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "sim/config/config_error.hpp"
#include "tests/components/container_fixture.hpp"
#include "tests/components/runtime/probe_component.hpp"

namespace icosa::testing {
namespace {

// A controller that reaches for the truth.
class PeekingController final : public components::runtime::Component {
 public:
  using Component::Component;

 private:
  void on_configure(components::runtime::Parameters&) override {
    create_subscription(components::runtime::topics::ground_truth, [](const msg::GroundTruth&) {});
  }
};

TEST(GroundTruthGuard, AComponentThatDoesNotObserveTheTruthCannotSubscribeToIt) {
  auto peeking = components::runtime::make_component<PeekingController>(test_context("peeker"));
  try {
    peeking->configure();
    ADD_FAILURE() << "a controller subscribed to ground_truth";
  } catch (const sim::config::ConfigError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("'peeker'"), std::string::npos) << what;
    EXPECT_NE(what.find("ground_truth"), std::string::npos) << what;
    EXPECT_NE(what.find("robot_state"), std::string::npos) << what;
  }
}

TEST(GroundTruthGuard, AmongTheBuiltInTypesOnlyObserversReadTheTruth) {
  const std::set<std::string> observers{"world", "mission_scorer", "flow_monitor"};
  const auto registry = builtin_registry();
  ASSERT_TRUE(registry.contains("flop_roll_locomotion"));
  for (const auto& [type, entry] : registry.entries()) {
    components::runtime::ComponentContext context = test_context(type);
    context.type = type;
    const auto component = registry.create(context);
    EXPECT_EQ(component->observes_ground_truth(), observers.count(type) == 1) << type;
  }
}

TEST(GroundTruthGuard, AStateEstimatorObservesTheTruthOnlyWhenItCopiesIt) {
  const auto copying = container_config(
      "components:\n  - type: state_estimator\n    params: {source: ground_truth}\n");
  components::runtime::Container a(copying, builtin_registry());
  a.configure();
  EXPECT_TRUE(a.components()[0]->observes_ground_truth());
  const auto mission_says =
      container_config("state: ground_truth\ncomponents:\n  - type: state_estimator\n");
  components::runtime::Container b(mission_says, builtin_registry());
  b.configure();
  EXPECT_TRUE(b.components()[0]->observes_ground_truth()) << "the mission's state: is the default";
  const auto estimating = container_config(
      "components:\n  - type: state_estimator\n    params: {model: superball, start_m: [0, 0]}\n");
  components::runtime::Container c(estimating, builtin_registry());
  c.configure();
  EXPECT_FALSE(c.components()[0]->observes_ground_truth());
}

}  // namespace
}  // namespace icosa::testing
