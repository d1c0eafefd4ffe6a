// The exact shortest path among discs: closed forms where they exist (no disc, one disc, a disc cut
// by a wall), never through a disc or out of the room, never longer than a fine grid search's route
// in random rooms with overlapping discs, and no path exactly when the grid finds none.
#include <gtest/gtest.h>

#include <cmath>

#include "lightnav/common/random.h"
#include "lightnav/planning/grid_route.h"
#include "lightnav/planning/shortest_path.h"

using namespace lightnav;
using namespace lightnav::planning;

namespace {

ShortestPathRequest open(const Vec2& a, const Vec2& b, std::vector<Circle> circles) {
  ShortestPathRequest r;
  r.start = a;
  r.goal = b;
  r.circles = std::move(circles);
  r.room = {-5, 5, -5, 5};
  return r;
}

// The vertices joined as the path runs: straight between discs, along the arc on one (sampled).
std::vector<Vec2> sampled(const ShortestPath& p, const std::vector<Circle>& circles) {
  std::vector<Vec2> out{p.vertices.front()};
  for (std::size_t k = 1; k < p.vertices.size(); ++k) {
    const Vec2 a = p.vertices[k - 1], b = p.vertices[k];
    const Circle* arc = nullptr;
    for (const Circle& c : circles)
      if (std::abs((a - c.center).norm() - c.radius) < 1e-6 && std::abs((b - c.center).norm() - c.radius) < 1e-6) arc = &c;
    if (arc && (a - b).norm() > 1e-9) {
      const Vec2 u = a - arc->center, w = b - arc->center;
      const double from = std::atan2(u.y, u.x), sweep = std::atan2(u.cross(w), u.dot(w));
      for (int i = 1; i <= 50; ++i) {
        const double t = from + sweep * i / 50;
        out.push_back({arc->center.x + arc->radius * std::cos(t), arc->center.y + arc->radius * std::sin(t)});
      }
    } else {
      for (int i = 1; i <= 50; ++i) out.push_back(a + (b - a) * (i / 50.0));
    }
  }
  return out;
}

}  // namespace

TEST(ShortestPath, StraightWithoutDiscsAndAroundOneDiscInClosedForm) {
  const ShortestPath line = shortestPathAmongCircles(open({-2, 0}, {2, 1}, {}));
  ASSERT_TRUE(line.found());
  EXPECT_NEAR(line.length, std::hypot(4, 1), 1e-12);
  EXPECT_EQ(line.vertices.size(), 2u);
  // A unit disc midway between points 2 m from its centre: two tangents of sqrt(3) and the arc between
  // the tangent points, pi - 2 acos(1/2) = pi/3.
  const ShortestPath round = shortestPathAmongCircles(open({-2, 0}, {2, 0}, {{{0, 0}, 1.0}}));
  ASSERT_TRUE(round.found());
  EXPECT_NEAR(round.length, 2 * std::sqrt(3.0) + kPi / 3, 1e-9);
  EXPECT_EQ(round.vertices.size(), 4u);
}

TEST(ShortestPath, AWallCuttingADiscLeavesOnlyTheOtherSide) {
  // Without walls the way above this disc is the short one; a wall at y = 0.6 cuts the disc's top
  // off, so the path must pass below.
  const ShortestPath unwalled = shortestPathAmongCircles(open({-2, 0}, {2, 0}, {{{0, -0.3}, 1.0}}));
  ShortestPathRequest r = open({-2, 0}, {2, 0}, {{{0, -0.3}, 1.0}});
  r.room = {-3, 3, -3, 0.6};
  const ShortestPath below = shortestPathAmongCircles(r);
  ASSERT_TRUE(below.found());
  for (const Vec2& v : below.vertices) EXPECT_LE(v.y, 1e-9);
  // Below: two tangents of sqrt(d^2 - 1) and the arc pi + 2 phi - 2 acos(1/d) round the bottom, with d
  // the points' distance from the centre and phi the goal's bearing from it.
  const double d = std::hypot(2, 0.3), phi = std::atan2(0.3, 2);
  EXPECT_NEAR(below.length, 2 * std::sqrt(d * d - 1) + kPi + 2 * phi - 2 * std::acos(1 / d), 1e-9);
  EXPECT_GT(below.length, unwalled.length + 0.1);
  // A margin on the walls blocks the same way: the room grown by 0.25 m, less 0.25 m on every side.
  r.room = {-3.25, 3.25, -3.25, 0.85};
  r.wall_margin = 0.25;
  EXPECT_NEAR(shortestPathAmongCircles(r).length, below.length, 1e-9);
}

TEST(ShortestPath, OverlappingDiscsAcrossTheRoomLeaveNoPathAndBlockedEndsAreNamed) {
  std::vector<Circle> fence;
  for (double y = -5; y <= 5; y += 0.5) fence.push_back({{0, y}, 0.4});
  EXPECT_EQ(shortestPathAmongCircles(open({-4, 0}, {4, 0}, fence)).status, ShortestPathStatus::NoPath);
  fence.pop_back();  // a gap at the top wall (y = 4.5 + 0.4 to 5): the path goes through it
  const ShortestPath gap = shortestPathAmongCircles(open({-4, 0}, {4, 0}, fence));
  ASSERT_TRUE(gap.found());
  EXPECT_GT(gap.length, 2 * std::hypot(4, 4.9) - 0.1);
  EXPECT_EQ(shortestPathAmongCircles(open({0, 0.1}, {4, 0}, fence)).status, ShortestPathStatus::StartBlocked);
  EXPECT_EQ(shortestPathAmongCircles(open({-4, 0}, {6, 0}, fence)).status, ShortestPathStatus::GoalBlocked);
  EXPECT_STREQ(toString(ShortestPathStatus::NoPath), "no_path");
}

TEST(ShortestPath, NeverThroughADiscAndNoLongerThanAFineGridRouteInRandomRooms) {
  Random rng(31);
  int found = 0, none = 0;
  for (int k = 0; k < 60; ++k) {
    ShortestPathRequest r = open({-4, -4}, {rng.uniform(1, 4), rng.uniform(1, 4)}, {});
    r.wall_margin = 0.25;
    std::vector<Circle> candidates;
    for (int i = 0; i < 14; ++i) candidates.push_back({{rng.uniform(-4.5, 4.5), rng.uniform(-4.5, 4.5)}, rng.uniform(0.4, 1.2)});
    if (k % 3 == 0) {
      // A fence of overlapping discs from wall to wall, one of them left out in half of these rooms
      // (a gap of 0.6 m between their boundaries).
      const double x = rng.uniform(-1, 1);
      const int gap = rng.uniform(0, 1) < 0.5 ? int(rng.uniform(0, 14)) : -1;
      for (int i = 0; i <= 14; ++i)
        if (i != gap) candidates.push_back({{x, -4.9 + 0.7 * i}, 0.4});
    }
    for (const Circle& c : candidates)  // overlaps allowed; none covering the ends
      if ((c.center - r.start).norm() > c.radius + 0.1 && (c.center - r.goal).norm() > c.radius + 0.1) r.circles.push_back(c);
    const ShortestPath exact = shortestPathAmongCircles(r);
    GridRouteRequest g;
    g.start = r.start, g.goal = r.goal, g.circles = r.circles, g.room = r.room, g.wall_margin = r.wall_margin;
    g.resolution = 0.02;
    const auto route = gridRoute(g);
    if (!exact.found()) {
      ++none;
      EXPECT_EQ(exact.status, ShortestPathStatus::NoPath) << "room " << k;
      EXPECT_FALSE(route.has_value()) << "room " << k << ": the grid found a way the exact search missed";
      continue;
    }
    ++found;
    ASSERT_TRUE(route.has_value()) << "room " << k;
    double grid = 0;
    for (std::size_t i = 1; i < route->size(); ++i) grid += ((*route)[i] - (*route)[i - 1]).norm();
    // The grid's route is a feasible path to within a cell, so the exact one is no longer; and the
    // grid's, shortened by line of sight, is within a few percent of it.
    EXPECT_LE(exact.length, grid + 0.05) << "room " << k;
    EXPECT_LE(grid, 1.05 * exact.length + 0.05) << "room " << k;
    EXPECT_GE(exact.length, (r.goal - r.start).norm() - 1e-9);
    for (const Vec2& p : sampled(exact, r.circles)) {
      for (const Circle& c : r.circles) EXPECT_GE((p - c.center).norm(), c.radius - 1e-6) << "room " << k;
      EXPECT_LE(std::max(std::abs(p.x), std::abs(p.y)), 5 - r.wall_margin + 1e-6) << "room " << k;
    }
  }
  std::printf("%d rooms with a path, %d without\n", found, none);
  EXPECT_GT(found, 30);
  EXPECT_GT(none, 0);
}
