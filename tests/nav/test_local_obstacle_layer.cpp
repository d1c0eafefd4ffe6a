// The local obstacle layer on rendered depth frames at the true camera pose: an unmapped box in view
// is found where it is, mapped tables and walls are not reported, a box that moves on is cleared,
// and a shuttling box gets a velocity of the right direction and size.
#include <gtest/gtest.h>

#include <cmath>

#include "lightnav/nav/local_obstacle_layer.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/render/render_options.h"
#include "lightnav/render/renderer.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;

namespace {

// The paper room's tables, mapped, plus one unmapped box (static, or moving along +y).
world::Scenario roomWithBox(const std::string& box) {
  std::string ini =
      "[room]\nsize = 10 10\n[car]\nstart = -4 -4 45\n[target.t]\npose = 1.5 -1.5\n"
      "[obstacle.table_sw]\nshape = table\ncenter = -3 -3\nsize = 1 1 0.75\n"
      "[obstacle.table_s]\nshape = table\ncenter = 0 -3\nsize = 1 1 0.75\n"
      "[obstacle.table_w]\nshape = table\ncenter = -3 0\nsize = 1 1 0.75\n"
      "[obstacle.box]\nshape = box\nsize = 0.4 0.4 0.5\nmapped = false\n" + box;
  return world::scenarioFromConfig(Config::fromText(ini, "test.ini"));
}

nav::LocalObstacleLayer layerFor(const world::Scenario& s) {
  const planning::PlanningProblem p = planning::problemFromScenario(s, s.targets.front());
  return nav::LocalObstacleLayer({s.room.minX(), s.room.maxX(), s.room.minY(), s.room.maxY()}, p.obstacles, {});
}

// Feeds `frames` frames at 30 Hz from `pose` starting at t0.
void observe(nav::LocalObstacleLayer& layer, render::Renderer& r, const Pose2& pose, double t0, int frames) {
  for (int k = 0; k < frames; ++k) {
    const double t = t0 + k / 30.0;
    const render::RgbdFrame f = r.render(pose, t, std::uint64_t(t * 30 + 0.5));
    layer.addFrame(f, f.sensor_in_world);
  }
}

double nearestDistance(const std::vector<local::LocalObstacle>& obs, const Vec2& p) {
  double best = 1e9;
  for (const local::LocalObstacle& o : obs) best = std::min(best, (o.center - p).norm() - o.radius);
  return best;
}

}  // namespace

TEST(LocalObstacleLayer, FindsTheUnmappedBoxAndNothingMapped) {
  const world::Scenario s = roomWithBox("center = -1.5 -1.5\n");
  render::Renderer r(s, render::RenderOptions::fromConfig(s.config));
  nav::LocalObstacleLayer layer = layerFor(s);
  // From the south-west, looking at the box (the tables sw, s and w are in view too).
  observe(layer, r, {-3.0, -1.5, 0.0}, 0.0, 10);
  const auto& obs = layer.obstacles();
  ASSERT_FALSE(obs.empty());
  // Every disc is on the box (its visible face is within 0.2 m of its centre ...) ...
  for (const local::LocalObstacle& o : obs) {
    EXPECT_LT((o.center - Vec2{-1.5, -1.5}).norm(), 0.35) << o.center.x << " " << o.center.y;
    EXPECT_NEAR(o.velocity.norm(), 0.0, 1e-12);
  }
  // ... and the box's near face (x = -1.7) is covered: the discs reach it.
  EXPECT_LT(nearestDistance(obs, {-1.7, -1.5}), 0.05);
}

TEST(LocalObstacleLayer, ClearsABoxThatMovedOn) {
  // A box that moves fast out of the view: after it left, the cells it occupied are seen free.
  const world::Scenario s = roomWithBox("path = -1.5 -1.5 -1.5 4\nspeed = 1.0\n");
  render::Renderer r(s, render::RenderOptions::fromConfig(s.config));
  nav::LocalObstacleLayer layer = layerFor(s);
  observe(layer, r, {-3.0, -1.5, 0.0}, 0.0, 3);
  EXPECT_LT(nearestDistance(layer.obstacles(), {-1.5, -1.5}), 0.3);
  observe(layer, r, {-3.0, -1.5, 0.0}, 3.0, 15);  // the box is at y = 1.5 and beyond, out of view
  EXPECT_GT(nearestDistance(layer.obstacles(), {-1.5, -1.5}), 0.3);
}

TEST(LocalObstacleLayer, EstimatesTheVelocityOfAMovingBox) {
  const world::Scenario s = roomWithBox("path = -1.2 -2.2 -1.2 -0.8\nspeed = 0.3\n");
  render::Renderer r(s, render::RenderOptions::fromConfig(s.config));
  nav::LocalObstacleLayer layer = layerFor(s);
  // Looking east from x = -3.5 along y = -1.5: the box crosses the view from right to left (+y).
  local::LocalObstacle seen{};
  bool found = false;
  for (int k = 0; k < 40; ++k) {
    observe(layer, r, {-3.5, -1.5, 0.0}, k / 30.0, 1);
    for (const local::LocalObstacle& o : layer.obstacles())
      if (o.velocity.norm() > 0) seen = o, found = true;
  }
  ASSERT_TRUE(found) << "no velocity estimated in 1.3 s";
  EXPECT_GT(seen.velocity.y, 0.15);
  EXPECT_LT(seen.velocity.y, 0.45);
  EXPECT_LT(std::abs(seen.velocity.x), 0.15);
}

// Two thin unmapped walls forming an L (each 1.6 m long): one group of cells that fills a tenth of its
// rectangle. The free corner inside the L must stay free for the band and the re-planner; the
// rectangle's own discs would close it (the deadlocks of the vslam + TEB soak, docs/RELIABILITY.md).
TEST(LocalObstacleLayer, AnLShapedGroupLeavesTheSpaceInsideItFree) {
  const world::Scenario s = world::scenarioFromConfig(Config::fromText(
      "[room]\nsize = 10 10\n[car]\nstart = -4 -4 45\n[target.t]\npose = 3 3\n"
      "[obstacle.arm_x]\nshape = box\ncenter = 0 0\nsize = 1.6 0.1 0.5\nmapped = false\n"
      "[obstacle.arm_y]\nshape = box\ncenter = 0.75 0.8\nsize = 0.1 1.5 0.5\nmapped = false\n",
      "test.ini"));
  render::Renderer r(s, render::RenderOptions::fromConfig(s.config));
  nav::LocalObstacleLayer layer = layerFor(s);
  observe(layer, r, {-1.5, 1.3, -0.45}, 0.0, 10);  // from the open side, both inner faces in view
  const auto& obs = layer.obstacles();
  ASSERT_FALSE(obs.empty());
  // Both arms are seen ...
  EXPECT_LT(nearestDistance(obs, {-0.3, 0.0}), 0.05);
  EXPECT_LT(nearestDistance(obs, {0.75, 1.0}), 0.05);
  // ... and the corner inside the L, 0.5 m from each arm, is free (discs of at most 0.15 m on them).
  EXPECT_GT(nearestDistance(obs, {0.2, 0.55}), 0.25);
  for (const OrientedRect& rect : layer.rectangles()) EXPECT_GT(pointRectDistance({0.2, 0.55}, rect), 0.25);
}
