// Frontiers (free cells beside unknown ones, clustered) and shortest paths on a costmap: the two
// pieces the exploring car plans with.
#include <gtest/gtest.h>

#include <cmath>

#include "lightnav/mapping/costmap.h"
#include "lightnav/mapping/costmap_paths.h"
#include "lightnav/mapping/frontiers.h"

namespace lightnav::mapping {
namespace {

constexpr float kFree = 0.05f, kOccupied = 0.95f;

// A 4 m x 4 m grid at 0.05 m, every cell unknown.
OccupancyGrid unknownGrid() { return OccupancyGrid::covering({-2, 2, -2, 2}, 0.05); }

void fill(OccupancyGrid& g, double x0, double x1, double y0, double y1, float p) {
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) {
      const Vec2 c = g.cellCenter(cx, cy);
      if (c.x >= x0 && c.x < x1 && c.y >= y0 && c.y < y1) g.occupancy[g.index(cx, cy)] = p;
    }
}

TEST(Frontiers, FreeHalfNextToUnknownHalfIsOneFrontierAlongTheBoundary) {
  OccupancyGrid g = unknownGrid();
  fill(g, -2, 0, -2, 2, kFree);
  const auto f = findFrontiers(g, {-2, 2, -2, 2}, 4);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].cells.size(), std::size_t(g.height));  // the column at x just below 0
  EXPECT_NEAR(f[0].centroid.x, -0.025, 1e-9);
  EXPECT_NEAR(f[0].centroid.y, 0.0, 1e-9);
}

TEST(Frontiers, AreaAndClusterSizeFilterThem) {
  OccupancyGrid g = unknownGrid();
  fill(g, -2, 0, -2, 2, kFree);
  // Only the part of the boundary with y in [0, 1] lies in the area: 20 cells.
  const auto inArea = findFrontiers(g, {-2, 2, 0, 1}, 4);
  ASSERT_EQ(inArea.size(), 1u);
  EXPECT_EQ(inArea[0].cells.size(), 20u);
  EXPECT_TRUE(findFrontiers(g, {-2, 2, 0, 1}, 21).empty());
  // A fully known grid has none.
  fill(g, 0, 2, -2, 2, kOccupied);
  EXPECT_TRUE(findFrontiers(g, {-2, 2, -2, 2}, 1).empty());
}

TEST(Frontiers, SeparateBoundariesAreSeparateClusters) {
  OccupancyGrid g = unknownGrid();
  fill(g, -2, 2, -0.5, 0.5, kFree);  // a free band across: unknown above and below
  const auto f = findFrontiers(g, {-2, 2, -2, 2}, 4);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_LT(f[0].centroid.y, 0);  // grid order: the lower boundary first
  EXPECT_GT(f[1].centroid.y, 0);
}

Costmap costmapOf(const OccupancyGrid& g, double inscribed) {
  CostmapOptions o;
  o.inscribed_radius = inscribed;
  o.inflation_radius = inscribed + 0.3;
  return inflate(g, o);
}

TEST(CostmapPaths, GoesThroughTheGapAndNeverThroughUnknownOrInflatedCells) {
  OccupancyGrid g = unknownGrid();
  fill(g, -2, 2, -2, 2, kFree);
  fill(g, -0.05, 0.05, -2, 2, kOccupied);      // a wall across at x = 0 ...
  fill(g, -0.05, 0.05, 1.0, 1.6, kFree);       // ... with a 0.6 m gap at y in [1, 1.6]
  fill(g, 1.0, 2.0, -2.0, -1.0, 0.5f);         // an unknown patch on the far side
  const CostmapPaths paths(costmapOf(g, 0.2), {-1, -1});
  int gx = 0, gy = 0;
  ASSERT_TRUE(paths.cellOf({1, -0.5}, gx, gy));
  ASSERT_TRUE(paths.reachable(gx, gy));
  const auto path = paths.pathTo(gx, gy);
  ASSERT_GE(path.size(), 3u);
  bool throughGap = false;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    EXPECT_TRUE(i == 0 || paths.lineIsPassable(path[i], path[i + 1])) << "segment " << i;
    if ((path[i].x < 0) != (path[i + 1].x < 0)) {
      const double t = -path[i].x / (path[i + 1].x - path[i].x);
      const double y = path[i].y + t * (path[i + 1].y - path[i].y);
      throughGap = y > 1.0 && y < 1.6;
    }
  }
  EXPECT_TRUE(throughGap);
  // A shortened path: a handful of corners, not one per cell; its cost is at least its length.
  EXPECT_LE(path.size(), 6u);
  double length = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) length += (path[i + 1] - path[i]).norm();
  EXPECT_GE(paths.cost(gx, gy), length - 0.1);
  // Unknown cells and cells inside the inscribed band are not reachable.
  ASSERT_TRUE(paths.cellOf({1.5, -1.5}, gx, gy));
  EXPECT_FALSE(paths.reachable(gx, gy));
  ASSERT_TRUE(paths.cellOf({0.12, -1.0}, gx, gy));
  EXPECT_FALSE(paths.reachable(gx, gy));
  EXPECT_TRUE(paths.pathTo(gx, gy).empty());
}

TEST(CostmapPaths, ANarrowGapIsClosed) {
  OccupancyGrid g = unknownGrid();
  fill(g, -2, 2, -2, 2, kFree);
  fill(g, -0.05, 0.05, -2, 2, kOccupied);
  fill(g, -0.05, 0.05, 1.0, 1.3, kFree);  // 0.3 m: narrower than twice the 0.2 m inscribed radius
  const CostmapPaths paths(costmapOf(g, 0.2), {-1, -1});
  int gx = 0, gy = 0;
  ASSERT_TRUE(paths.cellOf({1, -0.5}, gx, gy));
  EXPECT_FALSE(paths.reachable(gx, gy));
  EXPECT_TRUE(std::isinf(paths.cost(gx, gy)));
}

}  // namespace
}  // namespace lightnav::mapping
