// MapEvaluation::coverage: the share of the free floor the car can reach (inside the walls, outside
// the static obstacles, connected to the start) that a grid observed.
#include <gtest/gtest.h>

#include "lightnav/mapping/map_evaluation.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;

namespace {

world::Scenario room(const std::string& obstacles) {
  const std::string ini = "[room]\nsize = 4 4\n[car]\nstart = -1.5 -1.5 0\n[target.t]\npose = 1.5 1.5\n" + obstacles;
  return world::scenarioFromConfig(Config::fromText(ini, "room.ini"));
}

mapping::MapEvaluation evaluate(const mapping::OccupancyGrid& g, const world::Scenario& s) {
  return mapping::evaluateMap(g, {}, s, 0.1);
}

mapping::OccupancyGrid grid(float p) { return mapping::OccupancyGrid::covering({-2.2, 2.2, -2.2, 2.2}, 0.05, p); }

}  // namespace

TEST(MapCoverage, AGridObservedEverywhereCoversTheFloorAndAnUnseenOneNothing) {
  const world::Scenario s = room("");
  EXPECT_DOUBLE_EQ(evaluate(grid(0.1f), s).coverage, 1.0);  // free everywhere
  EXPECT_DOUBLE_EQ(evaluate(grid(0.5f), s).coverage, 0.0);  // never observed
  EXPECT_GT(evaluate(grid(0.1f), s).free_cells, 5000u);     // (4 - 0.2)^2 m^2 at 0.05 m cells: 5776
}

TEST(MapCoverage, HalfTheRoomSeenIsHalfCovered) {
  const world::Scenario s = room("");
  mapping::OccupancyGrid g = grid(0.5f);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
      if (g.cellCenter(cx, cy).x < 0) g.occupancy[g.index(cx, cy)] = 0.1f;
  EXPECT_NEAR(evaluate(g, s).coverage, 0.5, 0.02);
}

TEST(MapCoverage, ObstaclesAndAPocketTheCarCannotReachAreNotFloor) {
  // A wall of boxes across the room at x = 0.5 cuts off the east part: only the west is reachable.
  const world::Scenario open = room("");
  const world::Scenario cut = room("[obstacle.w]\nshape = box\ncenter = 0.5 0\nsize = 0.4 4 0.5\n");
  mapping::OccupancyGrid g = grid(0.5f);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
      if (g.cellCenter(cx, cy).x < 0.3) g.occupancy[g.index(cx, cy)] = 0.1f;  // the west part seen
  const auto e = evaluate(g, cut);
  EXPECT_DOUBLE_EQ(e.coverage, 1.0);                            // all the reachable floor is seen
  EXPECT_LT(e.free_cells, evaluate(g, open).free_cells * 0.7);  // the box and the pocket beyond are not floor
  EXPECT_LT(evaluate(g, open).coverage, 0.7);
}
