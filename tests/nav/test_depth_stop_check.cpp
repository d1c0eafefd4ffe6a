// The depth stop check: the free distance along the car's arc from what a depth frame shows, the
// speed cap that stops the car short of it, and the memory that keeps what comes too close to see.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lightnav/common/config.h"
#include "lightnav/common/error.h"
#include "lightnav/nav/depth_stop_check.h"
#include "lightnav/nav/stop_checked_robot.h"

namespace lightnav::nav {
namespace {

constexpr double kLength = 0.30, kWidth = 0.20;  // the scenarios' car
constexpr double kInf = std::numeric_limits<double>::infinity();

// A 640x480 frame from the default mount (0.12 m ahead of the car's centre, 0.25 m up, level) whose
// every pixel looking at a column |lateral| <= half_width shows depth `wallAt` (a wall ahead, m from
// the camera), the others nothing.
render::RgbdFrame frameWithWall(double wallAt, double half_width = 10.0, double t = 0) {
  render::RgbdFrame f;
  f.intrinsics = {640, 480, 466.0, 466.0, 319.5, 239.5};
  f.timestamp = t;
  f.sensor_on_car = {0.12, 0.0, 0.25, 0.0, 0.0, 0.0};
  f.depth_mm.assign(640 * 480, 0);
  for (int r = 0; r < 480; ++r)
    for (int c = 0; c < 640; ++c) {
      const double lateral = wallAt * (c - 319.5) / 466.0;
      if (wallAt > 0 && std::abs(lateral) <= half_width) f.depth_mm[std::size_t(r) * 640 + c] = std::uint16_t(wallAt * 1000);
    }
  return f;
}

TEST(DepthStopCheck, AWallAheadIsMetWhereTheCarsFrontReachesIt) {
  DepthStopCheck check(kLength, kWidth, DepthStopOptions{});
  check.addFrame(frameWithWall(1.0), {0, 0, 0});
  // The wall is 1.12 m ahead of the car's centre, 0.97 m ahead of its front.
  EXPECT_NEAR(check.freeDistance({0, 0, 0}, 0.5, 0.0), 0.97, 0.005);
  EXPECT_EQ(check.freeDistance({0, 0, 0}, 0.0, 0.5), kInf);  // turning in place: nothing ahead counts
  // On a gentle left arc (radius 2.5 m) the wall is met within a few centimetres of that.
  EXPECT_NEAR(check.freeDistance({0, 0, 0}, 0.5, 0.2), 0.97, 0.05);
}

TEST(DepthStopCheck, TheCapStopsTheCarShortOfTheWallAndNeverSpeedsItUp) {
  DepthStopOptions o;  // 1 m/s^2 after 0.1 s, 0.05 m short
  DepthStopCheck check(kLength, kWidth, o);
  check.addFrame(frameWithWall(0.5), {0, 0, 0});  // 0.47 m ahead of the front: 0.5 m/s stops in time
  EXPECT_DOUBLE_EQ(check.cappedSpeed({0, 0, 0}, 0.5, 0.0), 0.5);
  check.addFrame(frameWithWall(0.2), {0, 0, 0});  // 0.17 m
  const double v = check.cappedSpeed({0, 0, 0}, 0.5, 0.0);
  EXPECT_LT(v, 0.45);
  // From v, the latency's travel and the braking distance fit in the 0.12 m left.
  EXPECT_NEAR(v * o.latency + v * v / (2 * o.deceleration), 0.17 - o.standoff, 0.005);
  EXPECT_DOUBLE_EQ(check.cappedSpeed({0, 0, 0}, 0.1, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(check.cappedSpeed({0, 0, 0}, -0.1, 0.0), -0.1);
  // Closer than the standoff: no forward speed at all.
  check.addFrame(frameWithWall(0.05), {0, 0, 0});
  EXPECT_DOUBLE_EQ(check.cappedSpeed({0, 0, 0}, 0.5, 0.0), 0.0);
}

TEST(DepthStopCheck, WhatIsBesideThePathDoesNotCapAndCanBeTurnedOff) {
  DepthStopCheck check(kLength, kWidth, DepthStopOptions{});
  // Only columns 0.3-0.5 m left of the camera's axis show something: a post beside the path.
  render::RgbdFrame f = frameWithWall(0.8);
  for (int r = 0; r < 480; ++r)
    for (int c = 0; c < 640; ++c) {
      const double left = -0.8 * (c - 319.5) / 466.0;
      if (left < 0.3 || left > 0.5) f.depth_mm[std::size_t(r) * 640 + c] = 0;
    }
  check.addFrame(f, {0, 0, 0});
  EXPECT_EQ(check.freeDistance({0, 0, 0}, 0.5, 0.0), kInf);
  EXPECT_LT(check.freeDistance({0, 0, 0}, 0.5, 0.5 / 1.5), kInf);  // a left turn of radius 1.5 m drives into it
  DepthStopOptions off;
  off.enabled = false;
  DepthStopCheck disabled(kLength, kWidth, off);
  disabled.addFrame(frameWithWall(0.3), {0, 0, 0});
  EXPECT_DOUBLE_EQ(disabled.cappedSpeed({0, 0, 0}, 0.5, 0.0), 0.5);
}

TEST(DepthStopCheck, WhatComesTooCloseToSeeIsStillThereButWhatTheViewShowsGoneIsGone) {
  DepthStopCheck check(kLength, kWidth, DepthStopOptions{});
  check.addFrame(frameWithWall(0.6, 0.3, 0.0), {0, 0, 0});  // a box face 0.6 m ahead of the camera
  // The car drives 0.3 m on (odometry) and its camera, 0.3 m from the box now, sees nothing: too
  // near for its view to span the height band; the box is kept where it was.
  check.addFrame(frameWithWall(0.0, 0.3, 0.4), {0.3, 0, 0});
  EXPECT_NEAR(check.freeDistance({0.3, 0, 0}, 0.5, 0.0), 0.6 + 0.12 - 0.3 - 0.15, 0.005);
  // Turned half round and back, a frame that sees the place in full view and finds it empty clears it.
  DepthStopCheck second(kLength, kWidth, DepthStopOptions{});
  second.addFrame(frameWithWall(1.0, 0.3, 0.0), {0, 0, 0});
  second.addFrame(frameWithWall(0.0, 0.3, 0.1), {0, 0, 0});
  EXPECT_EQ(second.freeDistance({0, 0, 0}, 0.5, 0.0), kInf);
}

TEST(DepthStopCheck, ATurnInPlaceKeepsOnePointPerCellAndTheSameFreeDistances) {
  // A full turn in place, a frame per degree, inside a rough round wall about 1.12 m from the car's
  // centre (each pixel's depth a few millimetres off, as a real surface's): every frame sees a part
  // of it, and what the turn left behind stays (30 s memory).
  DepthStopOptions fine;
  fine.point_cell = 0.0001;
  DepthStopCheck cells(kLength, kWidth, DepthStopOptions{}), dense(kLength, kWidth, fine);
  for (int k = 0; k < 360; ++k) {
    render::RgbdFrame f = frameWithWall(1.0, 10.0, k / 15.0);
    for (std::size_t i = 0; i < f.depth_mm.size(); ++i) f.depth_mm[i] = std::uint16_t(f.depth_mm[i] + (i * 7 + std::size_t(k) * 3) % 9 - 4);
    const Pose2 odometry{0, 0, k * kPi / 180};
    cells.addFrame(f, odometry);
    dense.addFrame(f, odometry);
  }
  // The wall's band of about 7 m x 1 cm is some 400 cells of 2 cm; every pixel's own point is many
  // times that.
  std::printf("kept points: %zu in 2 cm cells, %zu in 0.1 mm cells\n", cells.keptPoints(), dense.keptPoints());
  EXPECT_LT(cells.keptPoints(), 1000u);
  EXPECT_GT(dense.keptPoints(), 10 * cells.keptPoints());
  // Whichever way the car drives off, the wall is met as far away as with every point kept, to
  // within a cell's diagonal.
  for (int k = 0; k < 12; ++k)
    for (const double omega : {0.0, 0.2, -0.3}) {
      const Pose2 at{0, 0, k * kPi / 6};
      EXPECT_NEAR(cells.freeDistance(at, 0.5, omega), dense.freeDistance(at, 0.5, omega), 0.02 * std::sqrt(2.0)) << k << " " << omega;
    }
}

// A car that records what it was sent.
struct RecordingCar : RobotInterface {
  double v = -1, omega = -1;
  RobotState state() override { return {}; }
  void sendVelocityCommand(double cv, double comega) override { v = cv, omega = comega; }
  void waitForNextCycle(double) override {}
};

TEST(StopCheckedRobot, ACappedCommandKeepsItsCurvatureAndIsCounted) {
  DepthStopCheck check(kLength, kWidth, DepthStopOptions{});
  check.addFrame(frameWithWall(0.2), {0, 0, 0});
  RecordingCar car;
  StopCheckedRobot robot(car, check, [] { return Pose2{0, 0, 0}; });
  robot.sendVelocityCommand(0.5, 0.1);
  EXPECT_LT(car.v, 0.5);
  EXPECT_NEAR(car.omega / car.v, 0.1 / 0.5, 1e-12);
  EXPECT_EQ(robot.cappedCommands(), 1);
  robot.sendVelocityCommand(0.0, 0.7);  // turning in place passes as it is
  EXPECT_DOUBLE_EQ(car.v, 0.0);
  EXPECT_DOUBLE_EQ(car.omega, 0.7);
  EXPECT_EQ(robot.cappedCommands(), 1);
}

TEST(DepthStopOptions, AreReadAndValidated) {
  Config c = Config::fromText("[stop_check]\nenabled = false\nmargin = 0.1\nmemory = 5\n", "test.ini");
  const DepthStopOptions o = DepthStopOptions::load(c);
  EXPECT_FALSE(o.enabled);
  EXPECT_DOUBLE_EQ(o.margin, 0.1);
  EXPECT_DOUBLE_EQ(o.memory, 5.0);
  EXPECT_DOUBLE_EQ(o.point_cell, 0.02);
  EXPECT_THROW(DepthStopOptions::load(Config::fromText("[stop_check]\npoint_cell = 0\n", "test.ini")), Error);
  EXPECT_THROW(DepthStopOptions::load(Config::fromText("[stop_check]\nz_min = 0.6\n", "test.ini")), Error);
  EXPECT_THROW(DepthStopOptions::load(Config::fromText("[stop_check]\nbrake = 2\n", "test.ini")), Error);
}

}  // namespace
}  // namespace lightnav::nav
