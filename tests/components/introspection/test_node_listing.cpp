// Components announce their lifecycle on component_status; `node list` reads it.
#include "components/introspection/node_listing.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include "components/runtime/component.hpp"
#include "tests/support/test_support.hpp"

namespace icosa::components::introspection {
namespace {

class Quiet final : public runtime::Component {
 public:
  using Component::Component;
};

std::optional<ComponentRecord> find(const std::vector<ComponentRecord>& records,
                                    const std::string& component) {
  for (const auto& record : records) {
    if (record.component == component && record.pid == static_cast<std::uint32_t>(getpid())) {
      return record;
    }
  }
  return std::nullopt;
}

TEST(NodeListing, ShowsEveryComponentWithItsLifecycleState) {
  auto participant = testing::test_participant();
  auto make = [&](const std::string& name) {
    return runtime::make_component<Quiet>(runtime::ComponentContext{
        name, "quiet", participant, std::make_shared<runtime::WallClock>()});
  };
  auto running = make("running");
  auto configured = make("configured");
  auto finished = make("finished");
  running->configure();
  running->activate();
  configured->configure();
  finished->configure();
  finished->shutdown();

  const auto records = list_components(*participant, std::chrono::milliseconds(500));
  const auto a = find(records, "running");
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->state, "active");
  EXPECT_EQ(a->type, "quiet");
  EXPECT_EQ(a->node, participant->node_id());
  const auto b = find(records, "configured");
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->state, "inactive");
  EXPECT_FALSE(find(records, "finished").has_value()) << "finalized components drop out";

  running->shutdown();
  EXPECT_FALSE(find(list_components(*participant, std::chrono::milliseconds(300)), "running"));
}

}  // namespace
}  // namespace icosa::components::introspection
