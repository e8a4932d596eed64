// poi_source publishes a mission's POIs, latched, from a layout or a list.
#include "components/coordinator/poi_source.hpp"

#include <gtest/gtest.h>

#include "components/runtime/container.hpp"
#include "coordination/domains/poi_layout.hpp"
#include "tests/components/container_fixture.hpp"
#include "tests/components/runtime/probe_component.hpp"

namespace icosa::testing {
namespace {

TEST(PoiSource, PublishesTheLayoutLatched) {
  components::runtime::Container container(container_config(R"(
components:
  - type: poi_source
    params: {layout: concentrated, count: 7, width_m: 80, height_m: 60, seed: 9,
             observation_radius_m: 4}
)"),
                                           builtin_registry());
  container.configure();
  container.activate();
  // A subscriber that starts after the sample was published still gets it.
  auto watcher = components::runtime::make_component<Probe<msg::PoiSet>>(
      test_context("watcher"), components::runtime::topics::poi_set);
  watcher->configure();
  watcher->activate();
  auto& seen = static_cast<Probe<msg::PoiSet>&>(*watcher);
  ASSERT_TRUE(wait_until([&] { return seen.received_count() >= 1; }));
  container.shutdown();
  const msg::PoiSet set = seen.received().front();
  const auto expected = coordination::domains::make_poi_layout(
      coordination::domains::PoiLayout::concentrated, 7, 80, 60, 9);
  ASSERT_EQ(set.pois().size(), 7u);
  EXPECT_EQ(set.observation_radius_m(), 4.0);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(set.pois()[i].poi_id(), i);
    EXPECT_EQ(set.pois()[i].position_m().x(), expected[i].position.x);
    EXPECT_EQ(set.pois()[i].position_m().y(), expected[i].position.y);
    EXPECT_EQ(set.pois()[i].value(), expected[i].value);
  }
}

TEST(PoiSource, ReadsAnExplicitList) {
  components::runtime::Parameters params(sim::config::YamlField::load_string(
      "{positions_m: [1, 2, 30, 40], values: [2, 0.5]}", "params.yaml"));
  const auto pois = components::coordinator::read_poi_list(params);
  ASSERT_EQ(pois.size(), 2u);
  EXPECT_EQ(pois[1].position.x, 30.0);
  EXPECT_EQ(pois[1].position.y, 40.0);
  EXPECT_EQ(pois[0].value, 2.0);
}

TEST(PoiSource, BadParametersNameTheField) {
  const char* cases[][2] = {
      {"{layout: diagonal}", "layout"},
      {"{positions_m: [1, 2, 3]}", "positions_m"},
      {"{positions_m: [1, 2], layout: corners}", "not read with positions_m"},
      {"{positions_m: [1, 2], values: [1, 2]}", "values"},
      {"{count: 0}", "count"},
  };
  for (const auto& [params, expected] : cases) {
    components::runtime::Container container(
        container_config(std::string("components:\n  - type: poi_source\n    params: ") + params +
                         "\n"),
        builtin_registry());
    try {
      container.configure();
      ADD_FAILURE() << params << " was accepted";
    } catch (const sim::config::ConfigError& error) {
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos)
          << params << ": " << error.what();
    }
  }
}

}  // namespace
}  // namespace icosa::testing
