// The camera-localised car: a frame's estimate comes into use `latency` after its capture (never
// sooner, never later than the first cycle after that), observers see the frames in capture order
// as their estimates come into use, finish() tracks every frame taken, and tracking on the worker
// thread gives bit for bit what tracking on the control thread gives.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <vector>

#include "lightnav/nav/localized_robot.h"
#include "lightnav/render/render_options.h"
#include "lightnav/render/renderer.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;

namespace {

world::Scenario paperRoom() { return world::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini"); }

// A car driving straight ahead at 0.3 m/s from the paper room's start, its camera at 30 Hz: each
// cycle's frames queue up for nextCameraFrame, as on the simulated car.
class StraightDrivingCar : public nav::RobotInterface {
 public:
  explicit StraightDrivingCar(const world::Scenario& s) : s_(s), renderer_(s, render::RenderOptions::fromConfig(s.config)) {
    capture();
  }
  nav::RobotState state() override { return {t_, poseAt(t_), kSpeed, 0.0, true}; }
  void sendVelocityCommand(double, double) override {}
  void waitForNextCycle(double period) override {
    t_ += period;
    while (next_frame_ / kRate <= t_ + 1e-9) capture();
  }
  bool nextCameraFrame(render::RgbdFrame& out) override {
    if (queue_.empty()) return false;
    out = std::move(queue_.front());
    queue_.pop_front();
    return true;
  }
  const render::Renderer& renderer() const { return renderer_; }

 private:
  static constexpr double kSpeed = 0.3, kRate = 30;
  Pose2 poseAt(double t) const {
    const Pose2& a = s_.car.start;
    return {a.x + kSpeed * t * std::cos(a.theta), a.y + kSpeed * t * std::sin(a.theta), a.theta};
  }
  void capture() {
    const double t = next_frame_ / kRate;
    queue_.push_back(renderer_.render(poseAt(t), t, std::uint64_t(next_frame_)));
    ++next_frame_;
  }
  const world::Scenario& s_;
  render::Renderer renderer_;
  double t_ = 0;
  int next_frame_ = 0;
  std::deque<render::RgbdFrame> queue_;
};

struct DriveLog {
  std::vector<nav::RobotState> states;
  std::vector<double> observed;  // the observer's frame times, in call order
  std::vector<nav::CameraPoseEstimate> estimates;  // the localizer's, after finish()
  std::size_t frames_taken_before_finish = 0;
};

// Two seconds at 20 Hz with the given latency, on the worker or the control thread.
DriveLog drive(double latency, bool worker) {
  const world::Scenario s = paperRoom();
  StraightDrivingCar car(s);
  nav::VisualLocalizer localizer(s, car.renderer().intrinsics(), car.renderer().sensorOnCar(), s.car.start);
  nav::LocalizedRobot robot(car, localizer, s.car.start, {0.2, latency, worker});
  DriveLog log;
  robot.setTrackedFrameObserver([&log](const render::RgbdFrame& f, const nav::CameraPoseEstimate& e) {
    EXPECT_DOUBLE_EQ(f.timestamp, e.t);
    log.observed.push_back(f.timestamp);
  });
  for (int c = 0; c <= 40; ++c) {
    log.states.push_back(robot.state());
    const double now = log.states.back().t;
    if (robot.estimate()) {
      // The estimate in use is of a frame at least `latency` old...
      EXPECT_LE(robot.estimate()->t, now - latency + 1e-6) << "cycle " << c;
      // ...and the newest such frame: the next 30 Hz frame is younger than that.
      EXPECT_GT(robot.estimate()->t + 1 / 30.0, now - latency + 1e-6) << "cycle " << c;
    }
    robot.waitForNextCycle(0.05);
  }
  log.frames_taken_before_finish = log.observed.size();
  robot.finish();
  log.estimates = localizer.estimates();
  return log;
}

}  // namespace

TEST(LocalizedRobot, AFramesEstimateComesIntoUseLatencyAfterItsCaptureAndObserversSeeCaptureOrder) {
  const DriveLog log = drive(0.05, false);
  ASSERT_FALSE(log.observed.empty());
  for (std::size_t i = 1; i < log.observed.size(); ++i) EXPECT_LT(log.observed[i - 1], log.observed[i]);
  // The first cycle has no estimate yet (its frame at t = 0 is not 0.05 s old): the start pose.
  EXPECT_DOUBLE_EQ(log.states[0].pose.x, paperRoom().car.start.x);
  // finish() tracked the frames of the last 0.05 s too: every frame the car gave (t = 0 .. 2.0 s).
  EXPECT_EQ(log.estimates.size(), 61u);
  EXPECT_LT(log.frames_taken_before_finish, log.estimates.size());
  // The poses follow the straight drive (the tracker on rendered frames: within 3 cm).
  const Pose2 start = paperRoom().car.start;
  for (std::size_t c = 2; c < log.states.size(); ++c) {
    const double d = 0.3 * log.states[c].t;
    EXPECT_NEAR(log.states[c].pose.x, start.x + d * std::cos(start.theta), 0.03) << "cycle " << c;
    EXPECT_NEAR(log.states[c].pose.y, start.y + d * std::sin(start.theta), 0.03) << "cycle " << c;
    EXPECT_TRUE(log.states[c].pose_valid) << "cycle " << c;
  }
}

TEST(LocalizedRobot, WithoutLatencyTheEstimateInUseIsOfTheLatestFrame) {
  const DriveLog log = drive(0.0, false);
  // Each cycle's state uses the frame captured at or just before its time: the frame count at
  // cycle c is every 30 Hz frame up to t = 0.05 c.
  EXPECT_EQ(log.frames_taken_before_finish, log.estimates.size());
}

TEST(LocalizedRobot, TheWorkerThreadGivesTheSameStatesAndEstimatesBitForBit) {
  const DriveLog a = drive(0.05, false), b = drive(0.05, true);
  ASSERT_EQ(a.states.size(), b.states.size());
  for (std::size_t c = 0; c < a.states.size(); ++c) {
    EXPECT_EQ(a.states[c].pose.x, b.states[c].pose.x) << "cycle " << c;
    EXPECT_EQ(a.states[c].pose.y, b.states[c].pose.y) << "cycle " << c;
    EXPECT_EQ(a.states[c].pose.theta, b.states[c].pose.theta) << "cycle " << c;
    EXPECT_EQ(a.states[c].pose_valid, b.states[c].pose_valid) << "cycle " << c;
  }
  EXPECT_EQ(a.observed, b.observed);
  ASSERT_EQ(a.estimates.size(), b.estimates.size());
  for (std::size_t i = 0; i < a.estimates.size(); ++i) {
    EXPECT_EQ(a.estimates[i].ok, b.estimates[i].ok) << "frame " << i;
    EXPECT_EQ(a.estimates[i].camera.x, b.estimates[i].camera.x) << "frame " << i;
    EXPECT_EQ(a.estimates[i].camera.yaw, b.estimates[i].camera.yaw) << "frame " << i;
    EXPECT_EQ(a.estimates[i].sigma_xy, b.estimates[i].sigma_xy) << "frame " << i;
  }
}
