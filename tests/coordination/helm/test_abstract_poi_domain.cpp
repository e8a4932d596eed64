#include "coordination/helm/abstract_poi_domain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace icosa::coordination::helm {
namespace {

TEST(AbstractPoiDomain, ActionsTurnByTheFixedAngleAndRollAtFixedSpeed) {
  AbstractPoiSpec spec;
  spec.robots = 3;
  spec.turn_rad = 0.4;
  spec.speed = 2.0;
  AbstractPoiDomain domain(spec, {{{40.0, 40.0}, 1.0}});
  domain.reset({{20.0, 20.0, 0.0}, {20.0, 20.0, 0.0}, {20.0, 20.0, 0.0}});
  domain.act(0, kTurnLeft);
  domain.act(1, kStraight);
  domain.act(2, kTurnRight);
  domain.step();
  const auto r = domain.robots();
  EXPECT_NEAR(r[0].heading_rad, 0.4, 1e-12);
  EXPECT_NEAR(r[1].heading_rad, 0.0, 1e-12);
  EXPECT_NEAR(r[2].heading_rad, -0.4, 1e-12);
  EXPECT_NEAR(r[0].x_m, 20.0 + 2.0 * std::cos(0.4), 1e-12);
  EXPECT_NEAR(r[0].y_m, 20.0 + 2.0 * std::sin(0.4), 1e-12);
  EXPECT_NEAR(domain.positions()[2].y, 20.0 - 2.0 * std::sin(0.4), 1e-12);
  EXPECT_EQ(domain.step_index(), 1);
}

TEST(AbstractPoiDomain, EpisodesStartNearTheCentreWithSeededHeadings) {
  AbstractPoiSpec spec;
  spec.robots = 50;
  spec.start_radius = 5.0;
  AbstractPoiDomain a(spec, {});
  AbstractPoiDomain b(spec, {});
  std::mt19937_64 rng_a(3), rng_b(3);
  a.reset(rng_a);
  b.reset(rng_b);
  double spread = 0.0;
  for (std::size_t i = 0; i < spec.robots; ++i) {
    const auto& r = a.robots()[i];
    EXPECT_LE(std::hypot(r.x_m - 25.0, r.y_m - 25.0), 5.0 + 1e-12);
    EXPECT_EQ(r.x_m, b.robots()[i].x_m);
    EXPECT_EQ(r.heading_rad, b.robots()[i].heading_rad);
    spread += std::abs(r.heading_rad - a.robots()[0].heading_rad);
  }
  EXPECT_GT(spread, 10.0);  // headings differ
}

TEST(AbstractPoiDomain, ScoreTermsComeFromThePoiField) {
  AbstractPoiSpec spec;
  spec.robots = 2;
  AbstractPoiDomain domain(spec, {{{10.0, 10.0}, 1.0}, {{40.0, 40.0}, 1.0}});
  domain.reset({{13.0, 14.0, 0.0}, {25.0, 25.0, 0.0}});
  EXPECT_NEAR(domain.global_reward(), 10.0 - 5.0, 1e-12);
  EXPECT_EQ(domain.pois_observed(), 1u);
  EXPECT_EQ(make_abstract_pois(spec, 9).size(), spec.pois);
}

}  // namespace
}  // namespace icosa::coordination::helm
