// Random rooms: every generated room is a valid scenario, written files read back to the same room,
// and a collision-free path for the car's safe disc exists (checked by an independent grid search).
#include <gtest/gtest.h>

#include <queue>

#include "lightnav/common/error.h"
#include "lightnav/world/room_generator.h"
#include "lightnav/world/scenario_loader.h"
#include "lightnav/world/scenario_writer.h"

using namespace lightnav;
using namespace lightnav::world;

namespace {

// Breadth-first search over a grid of centre positions that keep the car's safe disc off every
// footprint and wall: true if the goal's cell is reachable from the start's.
bool pathExists(const Scenario& s, double res) {
  const int n = int(std::ceil(s.room.size_x / res));
  auto free = [&](int x, int y) {
    const Vec2 p{s.room.minX() + (x + 0.5) * res, s.room.minY() + (y + 0.5) * res};
    if (p.x - s.room.minX() < s.car.safe_radius || s.room.maxX() - p.x < s.car.safe_radius ||
        p.y - s.room.minY() < s.car.safe_radius || s.room.maxY() - p.y < s.car.safe_radius)
      return false;
    for (const auto& o : s.obstacles)
      if (o.distanceAt(p, 0) < s.car.safe_radius) return false;
    return true;
  };
  auto cell = [&](const Vec2& p) { return std::pair<int, int>{int((p.x - s.room.minX()) / res), int((p.y - s.room.minY()) / res)}; };
  const auto [sx, sy] = cell(s.car.start.position());
  const auto [gx, gy] = cell(s.targets[0].position);
  std::vector<char> seen(std::size_t(n * n), 0);
  std::queue<std::pair<int, int>> q;
  q.push({sx, sy});
  seen[std::size_t(sy * n + sx)] = 1;
  while (!q.empty()) {
    const auto [x, y] = q.front();
    q.pop();
    if (x == gx && y == gy) return true;
    const int d[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& dd : d) {
      const int nx = x + dd[0], ny = y + dd[1];
      if (nx < 0 || ny < 0 || nx >= n || ny >= n || seen[std::size_t(ny * n + nx)] || !free(nx, ny)) continue;
      seen[std::size_t(ny * n + nx)] = 1;
      q.push({nx, ny});
    }
  }
  return false;
}

// Every two tables' SRP safety circles (half-diagonal + r_s) are at least `gap` apart.
void expectCirclesKeepTheirGap(const Scenario& s, double gap) {
  for (std::size_t a = 0; a < s.obstacles.size(); ++a)
    for (std::size_t b = a + 1; b < s.obstacles.size(); ++b) {
      const auto& A = s.obstacles[a];
      const auto& B = s.obstacles[b];
      const double ra = std::hypot(A.length / 2, A.width / 2) + s.car.safe_radius;
      const double rb = std::hypot(B.length / 2, B.width / 2) + s.car.safe_radius;
      EXPECT_GE((A.center - B.center).norm(), ra + rb + gap - 1e-9) << s.name;
    }
}

}  // namespace

TEST(RoomGenerator, ThousandRoomsAreValidAndRoundTrip) {
  RoomGeneratorOptions o;
  for (int i = 0; i < 1000; ++i) {
    const Scenario s = generateRandomRoom(o, 42, i);
    ASSERT_EQ(s.obstacles.size(), 9u) << i;
    ASSERT_EQ(s.targets.size(), 1u);
    // The file it writes loads (strictly) into the same scenario: writing it again gives the same text.
    const std::string ini = scenarioToIni(s);
    const Scenario back = scenarioFromConfig(Config::fromText(ini, "room.ini"));
    EXPECT_EQ(scenarioToIni(back), ini) << i;
    EXPECT_GE((s.targets[0].position - s.car.start.position()).norm(), o.min_start_goal * s.room.size_x) << i;
  }
}

TEST(RoomGenerator, APathAlwaysExistsAndCirclesKeepTheirGap) {
  RoomGeneratorOptions o;
  for (int i = 0; i < 200; ++i) {
    const Scenario s = generateRandomRoom(o, 7, i);
    EXPECT_TRUE(pathExists(s, 0.05)) << s.name;
    expectCirclesKeepTheirGap(s, o.min_gap);
  }
}

TEST(RoomGenerator, SameSeedSameRoomDifferentSeedDifferentRoom) {
  RoomGeneratorOptions o;
  EXPECT_EQ(scenarioToIni(generateRandomRoom(o, 5, 3)), scenarioToIni(generateRandomRoom(o, 5, 3)));
  EXPECT_NE(scenarioToIni(generateRandomRoom(o, 5, 3)), scenarioToIni(generateRandomRoom(o, 6, 3)));
  EXPECT_NE(scenarioToIni(generateRandomRoom(o, 5, 3)), scenarioToIni(generateRandomRoom(o, 5, 4)));
}

TEST(RoomGenerator, ConstantDensityAndTooDenseIsAnError) {
  RoomGeneratorOptions o;
  o.tables = 36;
  const Scenario s = generateRandomRoom(o, 1, 0);
  EXPECT_EQ(s.obstacles.size(), 36u);
  EXPECT_NEAR(s.room.size_x, 20.0, 1e-9);  // side grows with sqrt(K)
  o.density = 0.5;
  EXPECT_THROW(generateRandomRoom(o, 1, 0), Error);
}

TEST(RoomGenerator, AJammedPlacementStartsOverAndRoomsPlacedAtOnceAreUnchanged) {
  RoomGeneratorOptions o;
  o.tables = 16;
  o.density = 0.13;
  RoomGeneratorOptions once = o;
  once.placements = 1;
  // Room 72 of seed 32000 jams at its first placement (its last tables find no place).
  EXPECT_THROW(generateRandomRoom(once, 32000, 72), Error);
  const Scenario s = generateRandomRoom(o, 32000, 72);
  ASSERT_EQ(s.obstacles.size(), 16u);
  EXPECT_TRUE(pathExists(s, 0.05));
  expectCirclesKeepTheirGap(s, o.min_gap);
  for (int i = 0; i < 72; ++i) EXPECT_EQ(scenarioToIni(generateRandomRoom(once, 32000, i)), scenarioToIni(generateRandomRoom(o, 32000, i))) << i;
}
