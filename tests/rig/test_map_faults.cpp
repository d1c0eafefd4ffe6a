// The wrong beliefs of [faults]: a map with one obstacle moved and others left out, and a start pose
// off by a fixed distance, each drawn from the seed (same seed, same wrong map and start).
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "lightnav/common/error.h"
#include "lightnav/planning/srp.h"
#include "lightnav/rig/map_faults.h"

using namespace lightnav;

namespace {

std::vector<planning::MapObstacle> gridOfBoxes() {
  std::vector<planning::MapObstacle> map;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) map.push_back({OrientedRect{{-3.0 + 3 * i, -3.0 + 3 * j}, 0.6, 0.4, 0.1 * (i + j)}, false});
  return map;
}

bool sameRect(const OrientedRect& a, const OrientedRect& b) {
  return a.center.x == b.center.x && a.center.y == b.center.y && a.length == b.length && a.width == b.width && a.yaw == b.yaw;
}

}  // namespace

TEST(MapFaults, WithoutFaultsTheMapAndStartAreTheTrueOnes) {
  std::vector<planning::MapObstacle> map = gridOfBoxes();
  EXPECT_FALSE(rig::applyMapFaults(world::FaultSpec{}, 7, map).any());
  ASSERT_EQ(map.size(), 9u);
  for (std::size_t i = 0; i < map.size(); ++i) EXPECT_TRUE(sameRect(map[i].rect, gridOfBoxes()[i].rect));
  planning::PlanningProblem p;
  p.start = {1.5, 1.5, 0.3};
  const Pose2 s = rig::believedStart(world::FaultSpec{}, 7, p);
  EXPECT_EQ(s.x, 1.5);
  EXPECT_EQ(s.y, 1.5);
  EXPECT_EQ(s.theta, 0.3);
}

TEST(MapFaults, OneObstacleMovesByTheShiftAndTheDroppedOnesAreGone) {
  world::FaultSpec f;
  f.map_shift = 0.5;
  f.map_drop = 2;
  for (std::uint64_t seed : {1u, 2u, 3u, 99u}) {
    const std::vector<planning::MapObstacle> truth = gridOfBoxes();
    std::vector<planning::MapObstacle> map = truth;
    const rig::AppliedMapFaults applied = rig::applyMapFaults(f, seed, map);
    ASSERT_EQ(map.size(), truth.size() - 2) << "seed " << seed;
    // The record says what changed: the moved obstacle's true and believed centres, and the true
    // centres of the two left out (none of them in the car's map).
    ASSERT_TRUE(applied.shifted);
    EXPECT_NEAR((applied.shifted_to - applied.shifted_from).norm(), 0.5, 1e-12);
    const auto inMap = [&](const Vec2& c) {
      return std::any_of(map.begin(), map.end(), [&](const planning::MapObstacle& m) { return (m.rect.center - c).norm() < 1e-12; });
    };
    EXPECT_FALSE(inMap(applied.shifted_from));
    EXPECT_TRUE(inMap(applied.shifted_to));
    ASSERT_EQ(applied.dropped.size(), 2u);
    for (const Vec2& c : applied.dropped) EXPECT_FALSE(inMap(c)) << "seed " << seed;
    int unchanged = 0, moved = 0;
    for (const planning::MapObstacle& m : map) {
      bool found = false;
      for (const planning::MapObstacle& t : truth) {
        if (sameRect(m.rect, t.rect)) {
          found = true;
          ++unchanged;
        } else if (m.rect.length == t.rect.length && m.rect.yaw == t.rect.yaw &&
                   std::abs((m.rect.center - t.rect.center).norm() - 0.5) < 1e-12) {
          found = true;
          ++moved;
        }
      }
      EXPECT_TRUE(found) << "seed " << seed;
    }
    EXPECT_EQ(moved, 1) << "seed " << seed;
    EXPECT_EQ(unchanged, int(truth.size()) - 3) << "seed " << seed;
    std::vector<planning::MapObstacle> again = truth;  // the same seed draws the same wrong map
    rig::applyMapFaults(f, seed, again);
    for (std::size_t i = 0; i < map.size(); ++i) EXPECT_TRUE(sameRect(map[i].rect, again[i].rect));
  }
  world::FaultSpec many;
  many.map_drop = 20;  // more than the map holds: all go
  std::vector<planning::MapObstacle> map = gridOfBoxes();
  rig::applyMapFaults(many, 5, map);
  EXPECT_TRUE(map.empty());
}

TEST(MapFaults, TheBelievedStartIsTheOffsetAwayAndFreeInTheMap) {
  world::FaultSpec f;
  f.pose_offset = 0.5;
  planning::PlanningProblem p;
  p.room = {-5, 5, -5, 5};
  p.obstacles = gridOfBoxes();
  p.start = {-3.0, -2.2, 1.0};  // 0.8 m above a box: some directions lead into its SRP circle
  const std::vector<Circle> srp = planning::srpCircles(p.obstacles, p.vehicle.safe_radius);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Pose2 s = rig::believedStart(f, seed, p);
    EXPECT_NEAR((s.position() - p.start.position()).norm(), 0.5, 1e-12);
    EXPECT_EQ(s.theta, p.start.theta);
    for (const Circle& c : srp) EXPECT_GE((s.position() - c.center).norm(), c.radius) << "seed " << seed;
    EXPECT_GE(s.y, p.room.min_y + p.vehicle.safe_radius);
  }
  p.room = {-3.3, -2.7, -2.5, -1.9};  // a room too small for any point 0.5 m from the start
  EXPECT_THROW(rig::believedStart(f, 1, p), Error);
}
