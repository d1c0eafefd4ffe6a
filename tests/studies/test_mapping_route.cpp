// The mapping drive's default route: free waypoints (clear of obstacles and walls by the car's safe
// radius), the loop along the walls first, then lanes through the aisles; a given route is kept.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "lightnav/common/error.h"
#include "lightnav/studies/mapping_route.h"
#include "lightnav/studies/scenario_sections.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;

namespace {
world::Scenario paperRoom(const std::vector<world::ConfigOverride>& o = {}) {
  return studies::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini", o);
}

constexpr double kLoopHalf = 4.25;  // the default loop's half size: 5 m - route_margin 0.75

// A leg a -> b of the default route is a lane: across the room, ending on a wall but not in a corner.
bool isLane(const Vec2& a, const Vec2& b) {
  const double h = kLoopHalf;
  const bool acrossTheRoom = std::abs(a.x - b.x) > 2 * h - 1e-9 || std::abs(a.y - b.y) > 2 * h - 1e-9;
  const bool corner = std::abs(std::abs(b.x) - h) + std::abs(std::abs(b.y) - h) < 1e-9;
  return acrossTheRoom && !corner;
}
}  // namespace

TEST(MappingRoute, DefaultRouteIsFreeAndCoversTheLoopAndTheAisles) {
  const world::Scenario s = paperRoom();
  ConfigSection sec = s.config.section("mapping");
  const auto route = studies::mappingRoute(s, studies::MappingRouteOptions::readFrom(sec, s));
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
  EXPECT_EQ(aisleX, 8);  // each lane both ways (lane_passes = 2)
  EXPECT_EQ(aisleY, 8);
}

TEST(MappingRoute, GivenRouteIsKeptAndCheckedAgainstTheObstacles) {
  const world::Scenario s = paperRoom({{"mapping", "route", "-1.5 -4 1.5 -4"}});
  ConfigSection sec = s.config.section("mapping");
  const auto route = studies::mappingRoute(s, studies::MappingRouteOptions::readFrom(sec, s));
  ASSERT_EQ(route.size(), 2u);
  EXPECT_DOUBLE_EQ(route[1].x, 1.5);
  EXPECT_THROW(paperRoom({{"mapping", "route", "0 0"}}), Error);  // the loader asks the route's reader
}

// After every lane the car goes on along the wall it reached the way the loop went (counter-
// clockwise), so it sees again what the loop saw from there and the tracker can close a loop; the
// route ends closing_length (5 m) past the start's corner, on the loop's first wall.
TEST(MappingRoute, EveryLaneGoesOnAlongTheLoopTheWayTheLoopWent) {
  for (int passes : {1, 2}) {
    const world::Scenario s = paperRoom({{"mapping", "lane_passes", std::to_string(passes)}});
    ConfigSection sec = s.config.section("mapping");
    const auto route = studies::mappingRoute(s, studies::MappingRouteOptions::readFrom(sec, s));
    const double h = kLoopHalf;
    auto onWall = [&](const Vec2& p) {
      return std::abs(std::abs(p.x) - h) < 1e-9 || std::abs(std::abs(p.y) - h) < 1e-9;
    };
    // The loop's way at a point of it (not a corner): south wall +x, east +y, north -x, west -y.
    auto loopWay = [&](const Vec2& p) -> Vec2 {
      if (std::abs(p.y + h) < 1e-9) return {1, 0};
      if (std::abs(p.x - h) < 1e-9) return {0, 1};
      if (std::abs(p.y - h) < 1e-9) return {-1, 0};
      return {0, -1};
    };
    int lanes = 0;
    for (std::size_t i = 1; i + 1 < route.size(); ++i) {
      const Vec2 b = route[i], c = route[i + 1];
      if (!isLane(route[i - 1], b)) continue;
      ++lanes;
      ASSERT_TRUE(onWall(b)) << "lane " << lanes << " ends on the loop";
      const Vec2 on = c - b;
      EXPECT_GT(on.dot(loopWay(b)), 1.0) << "after lane " << lanes << " the car goes on the loop's way, > 1 m";
      EXPECT_NEAR(std::abs(on.cross(loopWay(b))), 0.0, 1e-9) << "along the wall, after lane " << lanes;
    }
    EXPECT_EQ(lanes, 4 * passes);
    ASSERT_GE(route.size(), 2u);
    EXPECT_NEAR(route[route.size() - 2].x, -h, 1e-9);  // back at the start's corner ...
    EXPECT_NEAR(route[route.size() - 2].y, -h, 1e-9);
    EXPECT_NEAR(route.back().x, -h + 5.0, 1e-9);  // ... and on along the south wall, as the loop began
    EXPECT_NEAR(route.back().y, -h, 1e-9);
  }
}

// lane_passes = 2 (the default): every lane is driven both ways, once each; 1: each lane once.
TEST(MappingRoute, LanePassesDriveEachLaneOnceOrBothWays) {
  for (int passes : {1, 2}) {
    const world::Scenario s = paperRoom({{"mapping", "lane_passes", std::to_string(passes)}});
    ConfigSection sec = s.config.section("mapping");
    const auto route = studies::mappingRoute(s, studies::MappingRouteOptions::readFrom(sec, s));
    std::map<std::pair<long, long>, int> driven;  // (from, to) of each lane, in cm
    for (std::size_t i = 1; i < route.size(); ++i) {
      const Vec2 a = route[i - 1], b = route[i];
      if (!isLane(a, b)) continue;
      const auto key = [](const Vec2& p) { return std::lround(100 * p.x) * 100000 + std::lround(100 * p.y); };
      ++driven[{key(a), key(b)}];
    }
    EXPECT_EQ(driven.size(), std::size_t(4 * passes)) << passes << " pass(es)";
    for (const auto& [lane, count] : driven) {
      EXPECT_EQ(count, 1) << passes << " pass(es)";
      EXPECT_EQ(driven.count({lane.second, lane.first}), std::size_t(passes - 1)) << passes << " pass(es)";
    }
  }
  EXPECT_THROW(paperRoom({{"mapping", "lane_passes", "3"}}), Error);  // the loader asks the route's reader
}
