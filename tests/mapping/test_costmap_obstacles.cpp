// Costmap inflation against the costmap_2d formula at known distances, unknown cells, obstacle
// extraction on drawn grids (rotated rectangles, merging, walls, noise, hollow rings), and the SRP
// circle covers.
#include <gtest/gtest.h>

#include <cmath>

#include "lightnav/mapping/circle_cover.h"
#include "lightnav/mapping/costmap.h"
#include "lightnav/mapping/obstacle_extraction.h"

namespace lightnav::mapping {
namespace {

// A free grid of n x n cells of 0.02 m with its lower-left corner at the origin.
OccupancyGrid freeGrid(int n) { return OccupancyGrid::covering({0, n * 0.02, 0, n * 0.02}, 0.02, 0.0f); }

void fillRect(OccupancyGrid& g, const OrientedRect& r) {
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
      if (rectContains(r, g.cellCenter(cx, cy))) g.occupancy[g.index(cx, cy)] = 1.0f;
}

TEST(Costmap, CostFollowsTheInflationFormula) {
  const CostmapOptions o;  // inscribed 0.25, inflation 0.55, k 3
  EXPECT_EQ(inflationCost(0.0, o), 254);
  EXPECT_EQ(inflationCost(0.1, o), 253);
  EXPECT_EQ(inflationCost(0.25, o), 253);
  EXPECT_EQ(inflationCost(0.30, o), 216);  // floor(252 exp(-0.15)) = floor(216.9)
  EXPECT_EQ(inflationCost(0.55, o), 102);  // floor(252 exp(-0.9)) = floor(102.45)
  EXPECT_EQ(inflationCost(0.5501, o), 0);

  OccupancyGrid g = freeGrid(101);
  g.occupancy[g.index(50, 50)] = 1.0f;
  const Costmap c = inflate(g, o);
  ASSERT_EQ(c.width, 101);
  // Offsets in cells whose distance is exact: 0, 5, 13 (5-12-13), 20, 25 (15-20-25), 27, 28.
  const struct { int dx, dy; double cells; } probes[] = {
      {0, 0, 0}, {5, 0, 5}, {12, 5, 13}, {-5, -12, 13}, {20, 0, 20}, {15, -20, 25}, {0, 27, 27}, {28, 0, 28}, {-30, 40, 50}};
  for (const auto& p : probes) {
    const int cx = 50 + p.dx, cy = 50 + p.dy;
    if (!g.inside(cx, cy)) continue;
    const double d = p.cells * 0.02;
    const int expected = d == 0 ? 254 : d <= 0.25 ? 253 : d <= 0.55 ? int(std::floor(252 * std::exp(-3 * (d - 0.25)))) : 0;
    EXPECT_EQ(int(c.at(cx, cy)), expected) << "offset " << p.dx << "," << p.dy;
  }
  EXPECT_EQ(c.at(50 + 12, 50 + 5), 244);  // floor(252 exp(-0.03)) = floor(244.55)
  EXPECT_EQ(c.at(50 + 15, 50 - 20), 119);  // floor(252 exp(-0.75)) = floor(119.04)
}

TEST(Costmap, UnknownCellsAreNoInformationUnlessInscribed) {
  OccupancyGrid g = freeGrid(60);
  g.occupancy[g.index(10, 10)] = 1.0f;
  g.occupancy[g.index(14, 10)] = 0.5f;  // unknown, 0.08 m from the obstacle
  g.occupancy[g.index(30, 10)] = 0.5f;  // unknown, 0.40 m
  g.occupancy[g.index(55, 55)] = 0.5f;  // unknown, far
  CostmapOptions o;
  Costmap c = inflate(g, o);
  EXPECT_EQ(c.at(14, 10), cost::kInscribed);
  EXPECT_EQ(c.at(30, 10), cost::kNoInformation);
  EXPECT_EQ(c.at(55, 55), cost::kNoInformation);
  o.track_unknown = false;
  c = inflate(g, o);
  EXPECT_EQ(c.at(30, 10), inflationCost(0.40, o));
  EXPECT_EQ(c.at(55, 55), cost::kFree);
  // No occupied cell at all: free stays free.
  const Costmap empty = inflate(freeGrid(10), o);
  for (const auto v : empty.cost) EXPECT_EQ(v, cost::kFree);
}

TEST(ObstacleExtraction, RotatedRectangleIsRecovered) {
  OccupancyGrid g = freeGrid(200);
  const OrientedRect truth{{2.0, 2.0}, 2.0, 0.6, deg2rad(30)};
  fillRect(g, truth);
  ObstacleExtractionOptions o;
  const auto found = extractObstacles(g, o, std::nullopt);
  ASSERT_EQ(found.size(), 1u);
  const OrientedRect& r = found[0].rect;
  EXPECT_NEAR(r.center.x, 2.0, 0.02);
  EXPECT_NEAR(r.center.y, 2.0, 0.02);
  EXPECT_NEAR(r.length, 2.0, 0.05);
  EXPECT_NEAR(r.width, 0.6, 0.05);
  EXPECT_NEAR(r.yaw, deg2rad(30), deg2rad(2));
  EXPECT_GE(r.length, r.width);
}

TEST(ObstacleExtraction, NearPartsMergeFarPartsDoNot) {
  OccupancyGrid g = freeGrid(200);
  fillRect(g, {{1.0, 2.0}, 0.5, 0.5, 0});
  fillRect(g, {{1.56, 2.0}, 0.5, 0.5, 0});  // 6 cm gap
  fillRect(g, {{3.0, 2.0}, 0.5, 0.5, 0});   // far
  fillRect(g, {{3.0, 0.5}, 0.04, 0.04, 0});  // 4 cells of noise
  ObstacleExtractionOptions o;
  o.merge_distance = 0.10;
  auto found = extractObstacles(g, o, std::nullopt);
  ASSERT_EQ(found.size(), 2u);
  // The merged pair's rectangle spans the cells themselves, not their dilation.
  const auto& pair = found[0].rect.center.x < 2 ? found[0].rect : found[1].rect;
  EXPECT_NEAR(pair.length, 1.06, 0.021);
  EXPECT_NEAR(pair.width, 0.5, 0.021);
  o.merge_distance = 0.0;  // cells only grouped when they touch
  found = extractObstacles(g, o, std::nullopt);
  EXPECT_EQ(found.size(), 3u);
  o.min_obstacle_area = 0;
  EXPECT_EQ(extractObstacles(g, o, std::nullopt).size(), 4u);
}

TEST(ObstacleExtraction, WallsAreLeftOutAndHollowRingsFilled) {
  OccupancyGrid g = freeGrid(250);  // a 5 x 5 m room walled by its border cells
  for (int i = 0; i < 250; ++i)
    for (int k = 0; k < 3; ++k) {
      g.occupancy[g.index(i, k)] = g.occupancy[g.index(i, 249 - k)] = 1.0f;
      g.occupancy[g.index(k, i)] = g.occupancy[g.index(249 - k, i)] = 1.0f;
    }
  // A hollow table seen from a low camera: a 1 x 1 m ring, 4 cm thick, centred at (2.5, 2.5).
  fillRect(g, {{2.5, 2.5}, 1.0, 1.0, 0});
  const std::size_t interior = std::size_t(std::lround(0.92 / 0.02)) * std::size_t(std::lround(0.92 / 0.02));
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
      if (rectContains({{2.5, 2.5}, 0.92, 0.92, 0}, g.cellCenter(cx, cy))) g.occupancy[g.index(cx, cy)] = 0.5f;
  const MapExtent room{0, 5, 0, 5};
  const auto found = extractObstacles(g, ObstacleExtractionOptions(), room);
  ASSERT_EQ(found.size(), 1u);  // the walls are not an obstacle
  EXPECT_NEAR(found[0].rect.length, 1.0, 0.021);
  EXPECT_NEAR(found[0].rect.center.x, 2.5, 0.011);
  // Without the room the walls come out as one more (room-sized) obstacle.
  EXPECT_EQ(extractObstacles(g, ObstacleExtractionOptions(), std::nullopt).size(), 2u);
  // The ring's inside is filled; the room inside the walls (25 m^2) is not.
  OccupancyGrid filled = g;
  EXPECT_EQ(fillEnclosedHoles(filled, 2.0), interior);
  EXPECT_EQ(filled.state(125, 125), CellState::Occupied);
  EXPECT_EQ(filled.state(20, 20), CellState::Free);
  OccupancyGrid untouched = g;
  EXPECT_EQ(fillEnclosedHoles(untouched, 0.5), 0u);  // the 0.85 m^2 hole is above this limit
}

bool covered(const std::vector<Circle>& circles, const Vec2& p) {
  for (const Circle& c : circles)
    if ((p - c.center).norm() <= c.radius + 1e-9) return true;
  return false;
}

double area(const std::vector<Circle>& circles) {
  double a = 0;
  for (const Circle& c : circles) a += kPi * c.radius * c.radius;
  return a;
}

// A wall seen twice by a drifted map: a thin band inside the wall and an L along a corner are no
// obstacles (their enclosing circle would span the room); a solid cabinet against the wall and a
// hollow table in the room are.
TEST(ObstacleExtraction, AWallSeenTwiceIsNoObstacleFurnitureAgainstAWallIs) {
  OccupancyGrid g = freeGrid(300);  // 6 m x 6 m
  const MapExtent room{0, 6, 0, 6};
  fillRect(g, {{3.0, 0.35}, 4.0, 0.06, 0});                          // a band 0.35 m inside the south wall
  fillRect(g, {{5.65, 4.6}, 2.2, 0.06, kPi / 2});                    // an L in the north-east corner ...
  fillRect(g, {{4.6, 5.65}, 2.2, 0.06, 0});                          // ... along both walls
  fillRect(g, {{0.45, 3.0}, 1.6, 0.5, kPi / 2});                     // a solid cabinet against the west wall
  for (const OrientedRect& side : {OrientedRect{{3.0, 2.5}, 1.0, 0.04, 0}, OrientedRect{{3.0, 3.5}, 1.0, 0.04, 0},
                                   OrientedRect{{2.5, 3.0}, 1.0, 0.04, kPi / 2}, OrientedRect{{3.5, 3.0}, 1.0, 0.04, kPi / 2}})
    fillRect(g, side);                                               // a hollow 1 m table (its outline)
  const auto found = extractObstacles(g, ObstacleExtractionOptions{}, room);
  ASSERT_EQ(found.size(), 2u);
  for (const auto& f : found) EXPECT_LT(f.rect.length, 1.7);
  const bool cabinet = std::abs(found[0].rect.center.x - 0.45) < 0.05 || std::abs(found[1].rect.center.x - 0.45) < 0.05;
  EXPECT_TRUE(cabinet);
  // With the guard off, both ghosts come back.
  ObstacleExtractionOptions off;
  off.wall_ghost_band = 0;
  EXPECT_EQ(extractObstacles(g, off, room).size(), 4u);
}

TEST(CircleCover, SingleCircleIsThePapersEnclosingCircle) {
  const OrientedRect r{{1, 2}, 1.0, 0.6, 0.3};
  const Circle c = enclosingCircle(r);
  EXPECT_DOUBLE_EQ(c.radius, std::sqrt(0.25 + 0.09));
  EXPECT_DOUBLE_EQ(c.center.x, 1);
  const auto single = coverCircles(r, CircleCoverOptions());
  ASSERT_EQ(single.size(), 1u);
  EXPECT_DOUBLE_EQ(single[0].radius, c.radius);
}

TEST(CircleCover, MultipleCirclesCoverALongRectangleWithLessArea) {
  for (const OrientedRect& r : {OrientedRect{{1, -2}, 3.0, 0.5, deg2rad(25)}, OrientedRect{{0, 0}, 0.4, 2.4, deg2rad(-70)}}) {
    CircleCoverOptions o;
    o.cover = CircleCover::Multiple;
    const auto circles = coverCircles(r, o);
    EXPECT_EQ(circles.size(), 6u);  // round(L / W)
    // Every point of the rectangle (a dense sample, edges and corners included) is covered.
    const Vec2 u{std::cos(r.yaw), std::sin(r.yaw)}, v{-u.y, u.x};
    for (int i = 0; i <= 60; ++i)
      for (int j = 0; j <= 20; ++j) {
        const Vec2 p = r.center + u * (r.length * (i / 60.0 - 0.5)) + v * (r.width * (j / 20.0 - 0.5));
        ASSERT_TRUE(covered(circles, p)) << i << "," << j;
      }
    const double single = area({enclosingCircle(r)});
    EXPECT_LT(area(circles), single / 2);
    std::printf("[mapping] %.1f x %.1f m: single circle %.2f m^2, %zu circles %.2f m^2\n", r.length, r.width, single,
                circles.size(), area(circles));
    o.max_circles = 3;
    EXPECT_EQ(coverCircles(r, o).size(), 3u);
  }
  // A square gets one circle either way.
  CircleCoverOptions o;
  o.cover = CircleCover::Multiple;
  EXPECT_EQ(coverCircles({{0, 0}, 1.0, 1.0, 0}, o).size(), 1u);
}

}  // namespace
}  // namespace lightnav::mapping
