// The simulated car's camera timing: the first frame shows the start pose, whatever the first
// command (a tracker started at the start pose is told that is where its first view was taken).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "lightnav/rig/simulated_car.h"
#include "lightnav/render/render_options.h"
#include "lightnav/render/renderer.h"
#include "lightnav/sim/simulator.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;

TEST(SimulatedCar, TheFirstFrameIsTakenAtTheStartBeforeTheCarMoves) {
  const world::Scenario s = world::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini");
  sim::Simulator sim(s);
  rig::SimulatedCar car(sim, 0.01);
  car.attachCamera(std::make_unique<render::Renderer>(s, render::RenderOptions::fromConfig(s.config)), 30.0);
  struct Seen {
    double t, dt;
    bool frame;
    double frame_t;
    Pose2 frame_pose;
  };
  std::vector<Seen> seen;
  car.setStepObserver([&](const sim::Simulator& sm, double dt, const render::RgbdFrame* f) {
    seen.push_back({sm.time(), dt, f != nullptr, f ? f->timestamp : -1.0, f ? f->car_pose : Pose2{}});
  });
  car.sendVelocityCommand(0.0, 1.0);  // turning on the spot from the first step on
  car.waitForNextCycle(0.05);
  car.waitForNextCycle(0.05);
  ASSERT_FALSE(seen.empty());
  // The start frame: before any step (dt 0), at time 0, from the start pose exactly.
  EXPECT_TRUE(seen[0].frame);
  EXPECT_EQ(seen[0].dt, 0.0);
  EXPECT_EQ(seen[0].frame_t, 0.0);
  // (Box2D keeps poses in single precision.)
  EXPECT_NEAR(seen[0].frame_pose.x, s.car.start.x, 1e-6);
  EXPECT_NEAR(seen[0].frame_pose.y, s.car.start.y, 1e-6);
  EXPECT_NEAR(seen[0].frame_pose.theta, s.car.start.theta, 1e-6);
  // Then one observation per physics step (their dts add up to the time simulated), a frame at the
  // first step at or after each camera period, rendered where the car is then.
  double elapsed = 0;
  std::vector<double> frameTimes;
  for (std::size_t i = 1; i < seen.size(); ++i) {
    EXPECT_GT(seen[i].dt, 0.0);
    elapsed += seen[i].dt;
    EXPECT_NEAR(seen[i].t, elapsed, 1e-12);
    if (seen[i].frame) {
      frameTimes.push_back(seen[i].frame_t);
      EXPECT_DOUBLE_EQ(seen[i].frame_t, seen[i].t);
      EXPECT_GT(std::abs(seen[i].frame_pose.theta - s.car.start.theta), 0.02) << "the car has turned by then";
    }
  }
  EXPECT_EQ(seen.size(), 11u);  // the start frame and ten steps of 10 ms
  ASSERT_EQ(frameTimes.size(), 3u);  // due at 1/30, 2/30 and 3/30 s
  EXPECT_NEAR(frameTimes[0], 0.04, 1e-9);
  EXPECT_NEAR(frameTimes[1], 0.07, 1e-9);
  EXPECT_NEAR(frameTimes[2], 0.10, 1e-9);
}
