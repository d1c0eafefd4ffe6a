// The mapping drive's default route: free waypoints (clear of obstacles and walls by the car's safe
// radius), the loop along the walls first, then lanes through the aisles; a given route is kept.
#include <gtest/gtest.h>

#include "lightnav/common/error.h"
#include "lightnav/nav/mapping_route.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;

namespace {
world::Scenario paperRoom(const std::vector<world::ConfigOverride>& o = {}) {
  return world::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini", o);
}
}  // namespace

TEST(MappingRoute, DefaultRouteIsFreeAndCoversTheLoopAndTheAisles) {
  const world::Scenario s = paperRoom();
  ConfigSection sec = s.config.section("mapping");
  const auto route = nav::mappingRoute(s, nav::MappingRouteOptions::readFrom(sec, s));
  ASSERT_GE(route.size(), 8u);
  for (const Vec2& p : route) {
    for (const world::Obstacle& o : s.obstacles) EXPECT_GT(pointRectDistance(p, o.footprintAt(0)), s.car.safe_radius);
    EXPECT_LT(std::abs(p.x), s.room.size_x / 2 - s.car.safe_radius);
    EXPECT_LT(std::abs(p.y), s.room.size_y / 2 - s.car.safe_radius);
  }
  // The four corners of the loop come first (the start's corner last, closing the loop).
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(std::abs(route[std::size_t(i)].x), 4.25, 1e-9);
  // Lanes at x = +-1.5 (the aisles between the tables' columns) and y = +-1.5.
  int aisleX = 0, aisleY = 0;
  for (const Vec2& p : route) aisleX += std::abs(std::abs(p.x) - 1.5) < 1e-9, aisleY += std::abs(std::abs(p.y) - 1.5) < 1e-9;
  EXPECT_EQ(aisleX, 4);
  EXPECT_EQ(aisleY, 4);
}

TEST(MappingRoute, GivenRouteIsKeptAndCheckedAgainstTheObstacles) {
  const world::Scenario s = paperRoom({{"mapping", "route", "-1.5 -4 1.5 -4"}});
  ConfigSection sec = s.config.section("mapping");
  const auto route = nav::mappingRoute(s, nav::MappingRouteOptions::readFrom(sec, s));
  ASSERT_EQ(route.size(), 2u);
  EXPECT_DOUBLE_EQ(route[1].x, 1.5);
  const world::Scenario bad = paperRoom({{"mapping", "route", "0 0"}});
  ConfigSection badSec = bad.config.section("mapping");
  EXPECT_THROW(nav::MappingRouteOptions::readFrom(badSec, bad), Error);
}
