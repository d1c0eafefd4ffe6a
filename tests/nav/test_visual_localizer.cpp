// The camera localisation on rendered frames of the paper room: the car's pose follows the truth,
// and reanchored() re-derives each tracked frame's pose from its keyframe anchor in the map
// (what the mapping drive builds its grid from).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lightnav/nav/visual_localizer.h"
#include "lightnav/render/camera_model.h"
#include "lightnav/render/render_options.h"
#include "lightnav/render/renderer.h"
#include "lightnav/vslam/atlas.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;

namespace {

world::Scenario paperRoom() { return world::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini"); }

}  // namespace

TEST(VisualLocalizer, ReanchoredPosesFollowTheKeyframesAndKeepLostFrames) {
  const world::Scenario s = paperRoom();
  render::Renderer renderer(s, render::RenderOptions::fromConfig(s.config));
  nav::VisualLocalizer localizer(s, renderer.intrinsics(), renderer.sensorOnCar(), s.car.start);
  // 3 s straight ahead from the start at 0.3 m/s, 15 Hz, one blank (lost) frame in the middle.
  const int frames = 45;
  std::vector<Pose2> truth;
  for (int k = 0; k < frames; ++k) {
    const double d = 0.3 * k / 15.0;
    const Pose2 p{s.car.start.x + d * std::cos(s.car.start.theta), s.car.start.y + d * std::sin(s.car.start.theta),
                  s.car.start.theta};
    render::RgbdFrame f = renderer.render(p, k / 15.0, std::uint64_t(k));
    if (k == 30) std::fill(f.depth_mm.begin(), f.depth_mm.end(), 0);
    localizer.addFrame(f);
    truth.push_back(p);
  }
  const std::vector<nav::CameraPoseEstimate>& online = localizer.estimates();
  ASSERT_EQ(online.size(), std::size_t(frames));
  EXPECT_FALSE(online[30].ok);
  const std::vector<nav::CameraPoseEstimate> anchored = localizer.reanchored(localizer.atlas());
  ASSERT_EQ(anchored.size(), online.size());
  double worst = 0;
  for (int k = 0; k < frames; ++k) {
    const nav::CameraPoseEstimate &a = anchored[std::size_t(k)], &o = online[std::size_t(k)];
    EXPECT_EQ(a.ok, o.ok);
    EXPECT_DOUBLE_EQ(a.t, o.t);
    const double moved = std::hypot(a.car.x - o.car.x, a.car.y - o.car.y);
    if (!o.ok) {
      EXPECT_EQ(moved, 0.0) << "a lost frame has no anchor: frame " << k;
      continue;
    }
    // Local BA has refined the keyframes since these frames were tracked: a little, never far.
    worst = std::max(worst, moved);
    EXPECT_LT(std::hypot(a.car.x - truth[std::size_t(k)].x, a.car.y - truth[std::size_t(k)].y), 0.03) << "frame " << k;
    // The car pose is the camera pose through the mount, as online.
    const render::Pose3 camera = render::composeOnCar(a.car, renderer.sensorOnCar());
    EXPECT_NEAR(camera.x, a.camera.x, 1e-9);
    EXPECT_NEAR(camera.y, a.camera.y, 1e-9);
  }
  EXPECT_LT(worst, 0.02);
  // The first frame is anchored to the map's first keyframe, which local BA holds fixed.
  EXPECT_NEAR(anchored[0].car.x, online[0].car.x, 1e-9);
  EXPECT_NEAR(anchored[0].car.y, online[0].car.y, 1e-9);
}
