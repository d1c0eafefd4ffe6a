// The synthetic RGB-D camera: exact depth, geometry, hollow tables, moving obstacles, the sensor
// model, determinism, features for ORB, options. Public headers only.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

#include "lightnav/common/error.h"
#include "lightnav/render/camera_model.h"
#include "lightnav/render/renderer.h"
#include "lightnav/world/scenario_loader.h"
#include "render_test_support.h"

namespace lightnav::render {
namespace {

using test::scenarioFromText;

RgbdFrame renderAt(const world::Scenario& s, const RenderOptions& o, const Pose2& car, double t = 0, std::uint64_t i = 0) {
  Renderer r(s, o);
  return r.render(car, t, i);
}

TEST(CameraModel, IntrinsicsOfTheD435iDefaults) {
  const PinholeIntrinsics k = intrinsicsFor(world::CameraSpec{});
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 480);
  EXPECT_NEAR(k.fx, 320.0 / std::tan(deg2rad(34.5)), 1e-9);
  EXPECT_DOUBLE_EQ(k.fx, k.fy);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
}

TEST(CameraModel, ComposesTheMountOnTheCar) {
  world::CameraSpec cam;
  cam.mount_x = 0.2, cam.mount_y = 0.1, cam.mount_z = 0.3, cam.mount_pitch = deg2rad(10);
  const Pose3 w = composeOnCar({1, 2, kPi / 2}, sensorPoseOnCar(cam));
  EXPECT_NEAR(w.x, 1 - 0.1, 1e-12);  // the car faces +y: its x axis is world +y, its y axis world -x
  EXPECT_NEAR(w.y, 2 + 0.2, 1e-12);
  EXPECT_NEAR(w.z, 0.3, 1e-12);
  EXPECT_NEAR(w.yaw, kPi / 2, 1e-12);
  EXPECT_NEAR(w.pitch, deg2rad(10), 1e-12);
  const OpticalAxes a = opticalAxes(w);  // pitched down by 10 deg, facing +y
  EXPECT_NEAR(a.forward[1], std::cos(deg2rad(10)), 1e-12);
  EXPECT_NEAR(a.forward[2], -std::sin(deg2rad(10)), 1e-12);
  EXPECT_NEAR(a.right[0], 1, 1e-12);
}

// A wall straight ahead, perpendicular to the optical axis, has the same z-depth at every pixel.
TEST(Renderer, DepthOfAWallAtAKnownDistanceIsExactToOneMillimetre) {
  const world::Scenario s = scenarioFromText("");
  const Pose2 car{0.3, 0.7, 0};  // camera at x = 0.42, facing the east wall at x = 5
  const RgbdFrame f = renderAt(s, RenderOptions::exact(), car);
  const double expectedMm = (5.0 - 0.42) * 1000;
  int wallPixels = 0;
  for (int r = 0; r < f.height(); ++r) {
    for (int c = 0; c < f.width(); ++c) {
      // Where the pixel's ray meets the plane x = 5, independently of the renderer.
      const test::Point p = test::backProject(f, c, r, 5.0 - 0.42);
      const bool onWall = std::abs(p[1]) < 4.99 && p[2] > 0.01 && p[2] < 2.49;
      if (!onWall) continue;
      ++wallPixels;
      ASSERT_LE(std::abs(f.depthAt(c, r) - expectedMm), 1.0) << "pixel " << c << "," << r;
    }
  }
  EXPECT_GT(wallPixels, 150000);  // above the floor line, below the ceiling
  EXPECT_EQ(f.depthAt(320, 240), 4580);
}

TEST(Renderer, BackProjectedDepthLiesOnTheTrueGeometry) {
  const world::Scenario s = world::loadScenario(test::paperRoomPath());
  // Level and pitched cameras, seeing tables near and far, with a rolled one for good measure.
  const Pose3 views[] = {{-4.0, -4.0, 0.25, deg2rad(45), 0, 0},
                         {-4.2, -1.5, 0.25, 0, deg2rad(8), 0},
                         {1.5, 1.5, 1.2, deg2rad(-135), deg2rad(25), 0},
                         {0.0, -4.2, 0.4, deg2rad(80), deg2rad(-5), deg2rad(7)}};
  Renderer renderer(s, RenderOptions::exact());
  RgbdFrame f;
  for (const Pose3& v : views) {
    renderer.renderFromPose(v, 0, 0, f);
    double worst = 0;
    int valid = 0, onTables = 0;
    for (int r = 0; r < f.height(); ++r)
      for (int c = 0; c < f.width(); ++c) {
        const std::uint16_t mm = f.depthAt(c, r);
        if (mm == 0) continue;
        ++valid;
        const test::NearestSurface n = test::nearestSurface(s, test::backProject(f, c, r, mm / 1000.0));
        worst = std::max(worst, n.distance);
        onTables += n.onObstacle;
      }
    EXPECT_LT(worst, 0.001) << "view at " << v.x << "," << v.y;
    EXPECT_GT(valid, 200000);
    EXPECT_GT(onTables, 2000) << "the view should see tables";
  }
}

// Every pixel's depth against an independent double-precision caster. Where the two disagree the
// pixel must straddle a silhouette edge: a ray half a pixel away then agrees with the render.
TEST(Renderer, DepthMatchesAnIndependentRayCaster) {
  const world::Scenario s = world::loadScenario(test::paperRoomPath());
  Renderer renderer(s, RenderOptions::exact());
  RgbdFrame f;
  renderer.renderFromPose({-4.2, -2.0, 0.25, deg2rad(30), 0, 0}, 0, 0, f);
  int edgePixels = 0;
  for (int r = 0; r < f.height(); r += 2)
    for (int c = 0; c < f.width(); c += 2) {
      const double z = test::trueDepth(s, f, c, r);
      if (z > 9.99) continue;  // beyond the sensor range: 0 in the frame
      const double mm = f.depthAt(c, r);
      if (std::abs(mm - z * 1000) <= 1.0) continue;
      bool nearEdge = false;
      for (double dc : {-0.5, 0.5})
        for (double dr : {-0.5, 0.5}) nearEdge |= std::abs(mm - test::trueDepth(s, f, c + dc, r + dr) * 1000) <= 1.0;
      ASSERT_TRUE(nearEdge) << "pixel " << c << "," << r << ": " << mm << " mm, expected " << z * 1000;
      ++edgePixels;
    }
  EXPECT_LT(edgePixels, 200);
}

TEST(Renderer, PixelsUnderATableTopSeeTheWallBehind) {
  // One 1 x 1 x 0.75 m table between the camera and the east wall.
  const world::Scenario s = scenarioFromText("[obstacle.table]\nshape = table\ncenter = 0 0\nsize = 1 1 0.75\n");
  const Pose2 car{-2.12, 0, 0};  // camera at x = -2.0, height 0.25
  const RgbdFrame f = renderAt(s, RenderOptions::exact(), car);
  const TableDimensions d = tableDimensionsFor(s.obstacles[0]);
  const double front = 0.5 - d.overhang;  // apron and legs' outer faces at x = -front
  const double apronDepth = -front + 2.0, wallDepth = 5.0 + 2.0;
  // The centre row looks level at 0.25 m, under the apron and between the legs: the wall at 7 m.
  for (int c = 300; c < 340; ++c) EXPECT_EQ(f.depthAt(c, 240), std::uint16_t(std::lround(wallDepth * 1000))) << c;
  // A row that meets the apron's front face halfway up it.
  const double apronMid = 0.75 - d.top_thickness - d.apron_height / 2;
  const int apronRow = int(std::lround(f.intrinsics.cy - (apronMid - 0.25) / apronDepth * f.intrinsics.fy));
  EXPECT_NEAR(f.depthAt(320, apronRow), apronDepth * 1000, 1.0);
  // A column that meets the front-left leg (y in [front - leg, front]) below the apron.
  const double legY = front - d.leg_width / 2;
  const int legColumn = int(std::lround(f.intrinsics.cx - legY / apronDepth * f.intrinsics.fx));
  EXPECT_NEAR(f.depthAt(legColumn, 250), apronDepth * 1000, 1.0);
  // Between the leg and the centre, below the apron: the wall again.
  EXPECT_NEAR(f.depthAt((legColumn + 320) / 2, 250), wallDepth * 1000, 1.0);
}

TEST(Renderer, MovingObstaclesAreRenderedAtTheirPoseAtTimeT) {
  // A 1 m box shuttling along x at 0.5 m/s, from 1 m to 3 m in front of the camera's line.
  const world::Scenario s = scenarioFromText(
      "[obstacle.mover]\nshape = box\nsize = 0.6 0.6 1\npath = 1 0 3 0\nspeed = 0.5\n");
  Renderer renderer(s, RenderOptions::exact());
  const Pose2 car{-1.12, 0, 0};  // camera at x = -1
  for (double t : {0.0, 2.0, 4.0, 6.0}) {
    const double x = s.obstacles[0].centerAt(t).x;
    const RgbdFrame f = renderer.render(car, t, 0);
    EXPECT_NEAR(f.depthAt(320, 240), (x - 0.3 + 1.0) * 1000, 1.0) << "t = " << t;
  }
}

TEST(Renderer, CylindersAndBoxesLieOnTheirSurfaces) {
  const world::Scenario s = scenarioFromText(
      "[obstacle.drum]\nshape = cylinder\ncenter = 1 0.5\nsize = 0.6 0.6 0.9\n"
      "[obstacle.crate]\nshape = box\ncenter = 1 -1\nsize = 0.8 0.5 0.6\nyaw_deg = 30\n");
  const RgbdFrame f = renderAt(s, RenderOptions::exact(), {-1.12, 0, 0});
  int onDrum = 0;
  double worst = 0;
  for (int r = 0; r < f.height(); ++r)
    for (int c = 0; c < f.width(); ++c) {
      const test::Point p = test::backProject(f, c, r, f.depthAt(c, r) / 1000.0);
      const double radial = std::hypot(p[0] - 1, p[1] - 0.5);
      if (std::abs(radial - 0.3) < 0.002 && p[2] < 0.9) {  // on the drum's side
        ++onDrum;
        continue;
      }
      if (radial < 0.3 && std::abs(p[2] - 0.9) < 0.002) continue;  // its top
      worst = std::max(worst, test::nearestSurface(s, p).distance);  // room or the rotated box
    }
  EXPECT_GT(onDrum, 5000);
  EXPECT_LT(worst, 0.001);
}

TEST(Renderer, SameSeedRendersByteIdenticalFramesAndOtherSeedsDiffer) {
  world::Scenario s = world::loadScenario(test::paperRoomPath());
  const Pose2 car{-4.2, -1.5, 0.1};
  const RgbdFrame a = renderAt(s, RenderOptions{}, car, 1.0, 5);
  const RgbdFrame b = renderAt(s, RenderOptions{}, car, 1.0, 5);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.depth_mm, b.depth_mm);
  // Another frame index: other noise, same scene.
  const RgbdFrame c = renderAt(s, RenderOptions{}, car, 1.0, 6);
  EXPECT_NE(a.rgb, c.rgb);
  EXPECT_NE(a.depth_mm, c.depth_mm);
  // Another seed: other decoration and noise.
  s.seed = 2;
  const RgbdFrame d = renderAt(s, RenderOptions{}, car, 1.0, 5);
  EXPECT_NE(a.rgb, d.rgb);
  EXPECT_NE(a.depth_mm, d.depth_mm);
  // Without noise the frame index does not matter.
  EXPECT_EQ(renderAt(s, RenderOptions::exact(), car, 1.0, 5).rgb, renderAt(s, RenderOptions::exact(), car, 1.0, 6).rgb);
}

TEST(Renderer, RendersTheSameFrameOnAnyNumberOfThreads) {
  const world::Scenario s = world::loadScenario(test::paperRoomPath());
  const Pose2 car{-4.2, -2.0, 0.5};
  RenderOptions single;
  single.threads = 1;
  const RgbdFrame one = renderAt(s, single, car, 0.5, 9);
  for (int threads : {0, 2, 3, 7}) {
    RenderOptions o;
    o.threads = threads;
    const RgbdFrame f = renderAt(s, o, car, 0.5, 9);
    EXPECT_EQ(f.rgb, one.rgb) << threads << " threads";
    EXPECT_EQ(f.depth_mm, one.depth_mm) << threads << " threads";
  }
}

TEST(SensorModel, DepthNoiseGrowsWithTheSquareOfDepth) {
  const world::Scenario s = scenarioFromText("");
  RenderOptions o;
  o.edge_invalidation = false;
  for (double x : {1.0, 3.0}) {  // the camera 4 m and 2 m from the east wall
    const RgbdFrame f = renderAt(s, o, {x - 0.12, 0, 0});
    const double z = 5.0 - x;
    double sum = 0, sum2 = 0;
    int n = 0;
    for (int r = 100; r < 260; ++r)  // the wall: above the floor at both distances
      for (int c = 100; c < 540; ++c) {
        const double e = f.depthAt(c, r) / 1000.0 - z;
        sum += e, sum2 += e * e, ++n;
      }
    const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(sigma, o.depth_noise * z * z, 0.05 * o.depth_noise * z * z) << "z = " << z;
    EXPECT_LT(std::abs(mean), 0.0005) << "z = " << z;
  }
}

TEST(SensorModel, ImageNoiseHasItsSigma) {
  const world::Scenario s = scenarioFromText("");
  RenderOptions noisy = RenderOptions::exact();
  noisy.noise = true;
  noisy.depth_noise = 0;
  const RgbdFrame clean = renderAt(s, RenderOptions::exact(), {0, 0, 0});
  const RgbdFrame f = renderAt(s, noisy, {0, 0, 0});
  double sum2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < f.rgb.size(); ++i) {
    if (clean.rgb[i] < 10 || clean.rgb[i] > 245) continue;  // away from clipping
    const double e = double(f.rgb[i]) - clean.rgb[i];
    sum2 += e * e, ++n;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), noisy.image_noise, 0.05 * noisy.image_noise);
  EXPECT_EQ(f.depth_mm, clean.depth_mm);
}

TEST(SensorModel, PixelsOutsideTheRangeGiveNoDepth) {
  const world::Scenario s = scenarioFromText("");
  RenderOptions o = RenderOptions::exact();
  o.max_depth = 4.0;
  EXPECT_EQ(renderAt(s, o, {0.3, 0, 0}).depthAt(320, 240), 0);  // wall at 4.58 m
  EXPECT_EQ(renderAt(s, o, {1.2, 0, 0}).depthAt(320, 240), 3680);
  o.min_depth = 4.0;
  o.max_depth = 10;
  EXPECT_EQ(renderAt(s, o, {1.2, 0, 0}).depthAt(320, 240), 0);
}

TEST(SensorModel, DepthDiscontinuitiesAreInvalidated) {
  const world::Scenario s = scenarioFromText("[obstacle.table]\nshape = table\ncenter = 0 0\nsize = 1 1 0.75\n");
  RenderOptions edges = RenderOptions::exact();
  edges.edge_invalidation = true;
  const RgbdFrame exact = renderAt(s, RenderOptions::exact(), {-2.12, 0, 0});
  const RgbdFrame f = renderAt(s, edges, {-2.12, 0, 0});
  const double jump = edges.edge_jump;
  int jumps = 0, lostAtJumps = 0, smooth = 0;
  for (int r = 1; r + 1 < f.height(); ++r)
    for (int c = 1; c + 1 < f.width(); ++c) {
      const double z = exact.depthAt(c, r);
      // A clear jump to the right neighbour (beyond the relative threshold of either side, with
      // a margin for millimetre rounding) loses both pixels.
      const double right = exact.depthAt(c + 1, r);
      if (std::abs(z - right) > 1.01 * jump * std::max(z, right) + 2) {
        ++jumps;
        lostAtJumps += f.depthAt(c, r) == 0 && f.depthAt(c + 1, r) == 0;
      }
      // A pixel clearly smooth towards all four neighbours keeps its exact depth.
      bool clearlySmooth = true;
      for (const auto& [dc, dr] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
        const double n = exact.depthAt(c + dc, r + dr);
        clearlySmooth &= std::abs(z - n) < 0.99 * jump * std::min(z, n) - 2;
      }
      if (clearlySmooth) {
        ++smooth;
        EXPECT_EQ(f.depthAt(c, r), exact.depthAt(c, r)) << c << "," << r;
      }
    }
  EXPECT_GT(jumps, 300);
  EXPECT_EQ(lostAtJumps, jumps);
  EXPECT_GT(smooth, 250000);
}

// cv::ORB asked for 1000 features finds at least 500 in every view of the paper room, including a
// wall seen from 0.6 m and a view across the tables.
TEST(Renderer, OrbFindsAtLeast500FeaturesInEightViewsOfThePaperRoom) {
  const world::Scenario s = world::loadScenario(test::paperRoomPath());
  Renderer renderer(s, RenderOptions{});
  const Pose2 views[] = {{-4, -4, deg2rad(45)},   {-4.2, -1.5, 0},          {4.2, -1.5, kPi},
                         {0, -4.2, kPi / 2},      {1.5, 1.5, deg2rad(-135)}, {-1.5, 1.5, kPi / 2},
                         {4.2, 4.2, -kPi / 2},    {2.0, -4.3, -kPi / 2}};
  cv::Ptr<cv::ORB> orb = cv::ORB::create(1000);
  std::uint64_t index = 0;
  for (const Pose2& v : views) {
    const RgbdFrame f = renderer.render(v, 0, index++);
    const cv::Mat rgb(f.height(), f.width(), CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data()));
    cv::Mat grey;
    cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
    std::vector<cv::KeyPoint> keypoints;
    orb->detect(grey, keypoints);
    EXPECT_GE(keypoints.size(), 500u) << "view " << v.x << "," << v.y << "," << rad2deg(v.theta);
  }
}

TEST(Renderer, RejectsACameraOutsideTheRoom) {
  Renderer renderer(scenarioFromText(""), RenderOptions{});
  RgbdFrame f;
  EXPECT_THROW(renderer.renderFromPose({6, 0, 0.25, 0, 0, 0}, 0, 0, f), std::invalid_argument);
  EXPECT_THROW(renderer.renderFromPose({0, 0, 3, 0, 0, 0}, 0, 0, f), std::invalid_argument);
}

TEST(RenderOptions, LoadsAndValidatesTheRenderSection) {
  const Config cfg = Config::fromText(
      "[render]\nnoise = false\nmin_depth = 0.3\nmax_depth = 8\ndepth_noise = 0.002\n"
      "edge_invalidation = false\nedge_jump = 0.1\nimage_noise = 3\nthreads = 2\n",
      "r.ini");
  const RenderOptions o = RenderOptions::fromConfig(cfg);
  EXPECT_FALSE(o.noise);
  EXPECT_DOUBLE_EQ(o.min_depth, 0.3);
  EXPECT_DOUBLE_EQ(o.max_depth, 8);
  EXPECT_DOUBLE_EQ(o.depth_noise, 0.002);
  EXPECT_FALSE(o.edge_invalidation);
  EXPECT_DOUBLE_EQ(o.edge_jump, 0.1);
  EXPECT_DOUBLE_EQ(o.image_noise, 3);
  EXPECT_EQ(o.threads, 2);
  const RenderOptions defaults = RenderOptions::fromConfig(Config::fromText("[scenario]\nname = x\n", "d.ini"));
  EXPECT_TRUE(defaults.noise);
  EXPECT_DOUBLE_EQ(defaults.max_depth, 10);
  EXPECT_EQ(defaults.threads, 0);  // one per hardware thread

  auto message = [](const std::string& text) {
    try {
      RenderOptions::fromConfig(Config::fromText(text, "bad.ini"));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("[render]\nmax_depht = 5\n").rfind("bad.ini: [render] max_depht: unknown key (did you mean 'max_depth'?)", 0), 0u)
      << message("[render]\nmax_depht = 5\n");
  EXPECT_NE(message("[render]\nmin_depth = 5\nmax_depth = 4\n").find("[render] max_depth"), std::string::npos);
  EXPECT_NE(message("[render]\nmax_depth = 70\n").find("expected <= 65.535"), std::string::npos);
  EXPECT_NE(message("[render]\nnoise = maybe\n").find("expected true or false"), std::string::npos);
}

}  // namespace
}  // namespace lightnav::render
