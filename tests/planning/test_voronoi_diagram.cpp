// The Voronoi baseline's map: the rasterised obstacle grid with object labels, the labelled distance
// transform against brute force, and the skeleton: equidistant (within a cell) from two different
// objects, present in every corridor, and one connected roadmap in the paper's room.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lightnav/planning/scenario_problem.h"
#include "lightnav/planning/voronoi/obstacle_grid.h"
#include "lightnav/planning/voronoi/voronoi_diagram.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;
using namespace lightnav::planning;

namespace {

double footprintDistance(const MapObstacle& o, const Vec2& p) {
  return o.round ? std::max(0.0, (p - o.rect.center).norm() - o.rect.length / 2) : pointRectDistance(p, o.rect);
}

// Exact distances from p to every object: the four walls, then each obstacle.
std::vector<double> objectDistances(const PlanningProblem& pr, const Vec2& p) {
  std::vector<double> d = {p.x - pr.room.min_x, pr.room.max_x - p.x, p.y - pr.room.min_y, pr.room.max_y - p.y};
  for (const auto& o : pr.obstacles) d.push_back(footprintDistance(o, p));
  return d;
}

PlanningProblem mixedRoom() {
  PlanningProblem p;
  p.room = {-3, 3, -2, 2};
  p.obstacles.push_back({OrientedRect{{-1.2, 0.3}, 1.0, 0.5, 0.5}, false});
  p.obstacles.push_back({OrientedRect{{1.3, -0.4}, 0.8, 0.8, 0.0}, true});
  p.obstacles.push_back({OrientedRect{{0.6, 1.2}, 0.7, 0.3, -0.3}, false});
  return p;
}

const std::string kPaperRoom = std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini";

}  // namespace

TEST(ObstacleGrid, RingOfWallsWithOneLabelPerSide) {
  PlanningProblem p;
  p.room = {-2, 2, -1.5, 1.5};
  const ObstacleGrid g(p, 0.1);
  EXPECT_EQ(g.width(), 42);
  EXPECT_EQ(g.height(), 32);
  EXPECT_EQ(g.objectCount(), ObstacleGrid::kWallLabels);
  EXPECT_EQ(g.label(g.index(0, 16)), 0);
  EXPECT_EQ(g.label(g.index(41, 16)), 1);
  EXPECT_EQ(g.label(g.index(20, 0)), 2);
  EXPECT_EQ(g.label(g.index(20, 31)), 3);
  // Inside the walls everything is free: a wall face on a grid line occupies no inner cell.
  for (int iy = 1; iy < 31; ++iy)
    for (int ix = 1; ix < 41; ++ix) EXPECT_FALSE(g.occupied(g.index(ix, iy))) << ix << " " << iy;
}

TEST(ObstacleGrid, ARoomNotAMultipleOfTheResolutionIsWalledWhereItsLastCellsOverhang) {
  PlanningProblem p;
  p.room = {-2.015, 2.015, -1.5, 1.5};  // 4.03 m wide: 41 inner columns at 0.1 m, the last overhanging
  const ObstacleGrid g(p, 0.1);
  ASSERT_EQ(g.width(), 43);
  for (int iy = 1; iy + 1 < g.height(); ++iy)
    for (int ix = 0; ix < g.width(); ++ix) {
      const Vec2 c = g.cellCenter(ix, iy);
      const double inside = std::min(c.x - p.room.min_x, p.room.max_x - c.x);
      EXPECT_EQ(g.occupied(g.index(ix, iy)), inside < 0.05 - 1e-9) << ix << " " << iy;  // a face on a grid line: outer side only
    }
  EXPECT_EQ(g.label(g.index(41, 10)), 1);  // the overhanging column belongs to the right wall
}

TEST(ObstacleGrid, OccupiedCellsAreWithinHalfACellOfAFootprintAndCoverIt) {
  const PlanningProblem p = mixedRoom();
  const double res = 0.05;
  const ObstacleGrid g(p, res);
  std::size_t occupied = 0;
  for (int iy = 1; iy + 1 < g.height(); ++iy)
    for (int ix = 1; ix + 1 < g.width(); ++ix) {
      const Vec2 c = g.cellCenter(ix, iy);
      double nearest = INFINITY;
      for (const auto& o : p.obstacles) nearest = std::min(nearest, footprintDistance(o, c));
      const bool wall = std::min({c.x - p.room.min_x, p.room.max_x - c.x, c.y - p.room.min_y, p.room.max_y - c.y}) < res / 2;
      if (wall) continue;
      const bool occ = g.occupied(g.index(ix, iy));
      occupied += occ;
      if (occ) {
        EXPECT_LT(nearest, res / 2 + 1e-12) << c.x << " " << c.y;
      }
      if (nearest == 0.0) {
        EXPECT_TRUE(occ) << c.x << " " << c.y;
      }
    }
  EXPECT_GT(occupied, 300u);
  EXPECT_EQ(g.objectCount(), ObstacleGrid::kWallLabels + 3);
}

TEST(ObstacleGrid, TouchingFootprintsAreOneObject) {
  PlanningProblem p;
  p.obstacles.push_back({OrientedRect{{0, 0}, 1.0, 1.0, 0.0}, false});
  p.obstacles.push_back({OrientedRect{{0.9, 0.4}, 1.0, 0.4, 0.3}, false});  // overlaps the first
  p.obstacles.push_back({OrientedRect{{-3, -3}, 0.5, 0.5, 0.0}, true});
  const ObstacleGrid g(p, 0.05);
  EXPECT_EQ(g.objectCount(), ObstacleGrid::kWallLabels + 2);
  int ix, iy, jx, jy;
  g.cellOf({0, 0}, ix, iy);
  g.cellOf({1.2, 0.5}, jx, jy);
  EXPECT_EQ(g.label(g.index(ix, iy)), g.label(g.index(jx, jy)));
}

TEST(VoronoiDiagram, DistancesAndNearestObjectsMatchBruteForce) {
  PlanningProblem p = mixedRoom();
  p.room = {-3, 3, -2, 2};
  const double res = 0.1;
  const ObstacleGrid g(p, res);
  const VoronoiDiagram d(g);
  std::vector<std::pair<int, int>> occupied;
  for (int iy = 0; iy < g.height(); ++iy)
    for (int ix = 0; ix < g.width(); ++ix)
      if (g.occupied(g.index(ix, iy))) occupied.emplace_back(ix, iy);
  for (int iy = 0; iy < g.height(); ++iy)
    for (int ix = 0; ix < g.width(); ++ix) {
      const std::size_t i = g.index(ix, iy);
      double best = INFINITY;
      for (const auto& [ox, oy] : occupied) best = std::min(best, std::hypot(double(ix - ox), double(iy - oy)));
      ASSERT_NEAR(d.distance(i), best * res, 1e-9) << ix << " " << iy;
      // The recorded nearest cell is occupied and at that distance (ties may pick any of them).
      const std::size_t s = d.nearestSite(i);
      ASSERT_TRUE(g.occupied(s));
      const int sx = int(s % std::size_t(g.width())), sy = int(s / std::size_t(g.width()));
      ASSERT_NEAR(std::hypot(double(ix - sx), double(iy - sy)), best, 1e-9);
      ASSERT_EQ(d.nearestLabel(i), g.label(s));
    }
}

TEST(VoronoiDiagram, SkeletonCellsAreEquidistantFromTwoDifferentObjectsWithinACell) {
  const world::Scenario paper = world::loadScenario(kPaperRoom);
  const PlanningProblem rooms[] = {mixedRoom(), problemFromScenario(paper, paper.targets.front())};
  for (const PlanningProblem& p : rooms)
    for (const double res : {0.02, 0.05, 0.1}) {
      const ObstacleGrid g(p, res);
      const VoronoiDiagram d(g);
      std::size_t cells = 0;
      double worst = 0;
      for (int iy = 0; iy < g.height(); ++iy)
        for (int ix = 0; ix < g.width(); ++ix) {
          if (!d.skeleton(g.index(ix, iy))) continue;
          std::vector<double> dist = objectDistances(p, g.cellCenter(ix, iy));
          std::sort(dist.begin(), dist.end());
          worst = std::max(worst, dist[1] - dist[0]);  // nearest vs second-nearest distinct object
          ++cells;
        }
      EXPECT_GT(cells, std::size_t(10 / res));
      EXPECT_LE(worst, res + 1e-9) << "res " << res << ", " << p.obstacles.size() << " obstacles";
    }
}

TEST(VoronoiDiagram, SkeletonCrossesEveryCorridorOnItsMidline) {
  // Two boxes 2 m apart: every row across the corridor has a skeleton cell within a cell of x = 0.
  PlanningProblem p;
  p.obstacles.push_back({OrientedRect{{-1.5, 0}, 1.0, 2.0, 0.0}, false});
  p.obstacles.push_back({OrientedRect{{1.5, 0}, 1.0, 2.0, 0.0}, false});
  const double res = 0.05;
  const ObstacleGrid g(p, res);
  const VoronoiDiagram d(g);
  for (double y = -0.9; y <= 0.9; y += res) {
    bool found = false;
    int cx, cy;
    g.cellOf({0, y}, cx, cy);
    for (int dx = -1; dx <= 1; ++dx) found |= d.skeleton(g.index(cx + dx, cy));
    EXPECT_TRUE(found) << "y = " << y;
  }
  // ... and no skeleton in the middle of the corridor's sides (the cells next to the boxes).
  int bx, by;
  g.cellOf({-0.9, 0}, bx, by);
  EXPECT_FALSE(d.skeleton(g.index(bx, by)));
}

TEST(VoronoiDiagram, PaperRoomRoadmapIsOneConnectedNetwork) {
  const world::Scenario s = world::loadScenario(kPaperRoom);
  const PlanningProblem p = problemFromScenario(s, s.targets.front());
  const ObstacleGrid g(p, 0.05);
  const VoronoiDiagram d(g);
  const std::size_t n = std::size_t(g.width()) * std::size_t(g.height());
  std::vector<char> seen(n, 0);
  int components = 0;
  std::size_t drivable = 0;
  for (std::size_t s0 = 0; s0 < n; ++s0) {
    if (seen[s0] || !d.skeleton(s0) || d.clearance(s0) < p.vehicle.safe_radius) continue;
    ++components;
    std::vector<std::size_t> stack{s0};
    seen[s0] = 1;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      ++drivable;
      const int cx = int(i % std::size_t(g.width())), cy = int(i / std::size_t(g.width()));
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!g.inside(cx + dx, cy + dy)) continue;
          const std::size_t j = g.index(cx + dx, cy + dy);
          if (seen[j] || !d.skeleton(j) || d.clearance(j) < p.vehicle.safe_radius) continue;
          seen[j] = 1;
          stack.push_back(j);
        }
    }
  }
  EXPECT_EQ(components, 1);
  EXPECT_GT(drivable, 1500u);  // 4 x 4 corridors of ~10 m plus the rings around the outer tables
  // The tables' midlines are on it: the crossing between the four central tables at (1.5, 1.5).
  int ix, iy;
  g.cellOf({1.5, 1.5}, ix, iy);
  bool near_crossing = false;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) near_crossing |= d.skeleton(g.index(ix + dx, iy + dy));
  EXPECT_TRUE(near_crossing);
}
