// POI layouts: inside the field, deterministic in the seed, and shaped as documented.
#include "coordination/domains/poi_layout.hpp"

#include <gtest/gtest.h>

#include "sim/config/config_error.hpp"

namespace icosa::coordination::domains {
namespace {

const PoiLayout kAll[] = {PoiLayout::corners, PoiLayout::one_corner, PoiLayout::uniform,
                          PoiLayout::concentrated};

TEST(PoiLayout, InsideTheFieldAndDeterministic) {
  for (const PoiLayout layout : kAll) {
    const auto a = make_poi_layout(layout, 50, 80.0, 40.0, 3);
    const auto b = make_poi_layout(layout, 50, 80.0, 40.0, 3);
    const auto c = make_poi_layout(layout, 50, 80.0, 40.0, 4);
    ASSERT_EQ(a.size(), 50u);
    bool differs = false;
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].position, b[k].position) << to_string(layout);
      differs |= !(a[k].position == c[k].position);
      EXPECT_GE(a[k].position.x, 0.0);
      EXPECT_LE(a[k].position.x, 80.0);
      EXPECT_GE(a[k].position.y, 0.0);
      EXPECT_LE(a[k].position.y, 40.0);
      EXPECT_DOUBLE_EQ(a[k].value, 1.0);
    }
    EXPECT_TRUE(differs) << to_string(layout) << ": another seed gives another layout";
  }
}

TEST(PoiLayout, CornersAreRoundRobinNearTheInsetCorners) {
  const auto pois = make_poi_layout(PoiLayout::corners, 8, 100.0, 50.0, 1);
  const Vec2 corners[] = {{5, 5}, {95, 5}, {95, 45}, {5, 45}};  // m = 5
  for (std::size_t k = 0; k < pois.size(); ++k) {
    EXPECT_LE(std::abs(pois[k].position.x - corners[k % 4].x), 2.5) << k;
    EXPECT_LE(std::abs(pois[k].position.y - corners[k % 4].y), 2.5) << k;
  }
}

TEST(PoiLayout, OneCornerAndConcentratedAreClustered) {
  for (const auto& poi : make_poi_layout(PoiLayout::one_corner, 40, 100.0, 100.0, 2)) {
    EXPECT_GE(poi.position.x, 75.0);
    EXPECT_GE(poi.position.y, 75.0);
  }
  double mx = 0, my = 0;
  const auto cluster = make_poi_layout(PoiLayout::concentrated, 400, 100.0, 100.0, 2);
  for (const auto& poi : cluster) {
    mx += poi.position.x / 400.0;
    my += poi.position.y / 400.0;
  }
  EXPECT_NEAR(mx, 70.0, 2.0);
  EXPECT_NEAR(my, 70.0, 2.0);
}

TEST(PoiLayout, ParsesNamesAndRejectsOthers) {
  const auto ok = sim::config::YamlField::load_string("layout: one_corner\n", "t.yaml");
  EXPECT_EQ(parse_poi_layout(ok.child("layout")), PoiLayout::one_corner);
  const auto bad = sim::config::YamlField::load_string("layout: ring\n", "t.yaml");
  try {
    parse_poi_layout(bad.child("layout"));
    FAIL() << "ring is not a layout";
  } catch (const sim::config::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("layout"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("ring"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace icosa::coordination::domains
