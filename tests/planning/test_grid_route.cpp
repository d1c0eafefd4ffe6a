// The sub-goal route: clear of the grown circles and walls, close to the exact shortest path, absent
// when the goal is walled off; the carrot moves forward along it.
#include <gtest/gtest.h>

#include "lightnav/common/random.h"
#include "lightnav/planning/grid_route.h"
#include "lightnav/planning/shortest_path.h"

using namespace lightnav;
using namespace lightnav::planning;

TEST(GridRoute, ClearOfCirclesAndNearTheShortestPath) {
  Random rng(8);
  int checked = 0;
  for (int k = 0; k < 40; ++k) {
    GridRouteRequest r;
    r.room = {-5, 5, -5, 5};
    r.start = {-4, -4};
    r.goal = {rng.uniform(1, 4), rng.uniform(1, 4)};
    for (int i = 0; i < 8; ++i) {
      const Circle c{{rng.uniform(-3, 3), rng.uniform(-3, 3)}, rng.uniform(0.4, 0.9)};
      bool disjoint = (c.center - r.start).norm() > c.radius + 0.3 && (c.center - r.goal).norm() > c.radius + 0.3;
      for (const auto& o : r.circles) disjoint &= (o.center - c.center).norm() > o.radius + c.radius;
      if (disjoint) r.circles.push_back(c);
    }
    const auto route = gridRoute(r);
    ASSERT_TRUE(route.has_value()) << "room " << k;
    EXPECT_EQ(route->front().x, r.start.x);
    EXPECT_EQ(route->back().y, r.goal.y);
    // Every segment is clear of every circle (to the grid's resolution) and of the wall band.
    for (std::size_t i = 1; i < route->size(); ++i)
      for (const auto& c : r.circles)
        EXPECT_GE(pointSegmentDistance(c.center, (*route)[i - 1], (*route)[i]), c.radius - r.resolution) << "room " << k;
    for (const auto& p : *route) EXPECT_LE(std::max(std::abs(p.x), std::abs(p.y)), 5 - r.wall_margin + 1e-9);
    const ShortestPath exact = shortestPathAmongCircles({r.start, r.goal, r.circles, r.room, r.wall_margin});
    if (exact.found()) {
      EXPECT_LE(polylineLength(*route), 1.08 * exact.length + 2 * r.resolution) << "room " << k;
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
}

TEST(GridRoute, NoRouteWhenTheGoalIsWalledOff) {
  GridRouteRequest r;
  r.room = {-5, 5, -5, 5};
  r.start = {-4, 0};
  r.goal = {4, 0};
  for (double y = -5; y <= 5; y += 0.5) r.circles.push_back({{0, y}, 0.4});  // a wall of discs
  EXPECT_FALSE(gridRoute(r).has_value());
}

TEST(RouteCarrot, MovesForwardAlongTheRoute) {
  RouteCarrot c({{0, 0}, {4, 0}, {4, 4}});
  const Vec2 a = c.carrot({0.5, 0.2}, 1.0);
  EXPECT_NEAR(a.x, 1.5, 1e-9);
  EXPECT_NEAR(a.y, 0.0, 1e-9);
  const Vec2 b = c.carrot({3.8, 0.1}, 1.0);  // round the corner
  EXPECT_NEAR(b.x, 4.0, 1e-9);
  EXPECT_NEAR(b.y, 0.8, 1e-9);
  const Vec2 end = c.carrot({4.0, 3.9}, 1.0);
  EXPECT_NEAR(end.y, 4.0, 1e-9);
  // Progress does not go back: near the start again, the carrot stays on the second leg.
  EXPECT_GE(c.carrot({0.5, 0.0}, 1.0).y, 0.0);
  EXPECT_NEAR(c.carrot({0.5, 0.0}, 1.0).x, 4.0, 1e-9);
}
