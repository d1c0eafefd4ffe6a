#pragma once
// A RobotInterface whose pose comes from the car's camera: it wraps another RobotInterface (the car:
// speeds, commands, camera frames), feeds every new frame to a VisualLocalizer, and reports the
// latest estimate carried forward to the present by the wheel speeds (a frame is up to one camera
// period old). While the tracker is lost, or its latest frame is older than `max_estimate_age`
// (camera frames lost on the way), the pose is marked invalid. The navigator above it cannot tell it
// from any other car.
#include <functional>

#include "lightnav/nav/robot_interface.h"
#include "lightnav/nav/visual_localizer.h"

namespace lightnav::nav {

class LocalizedRobot : public RobotInterface {
 public:
  // `start`: the pose reported until the first frame is tracked (the tracker starts there too).
  // `max_estimate_age` (s): dead reckoning from the last frame is trusted this long.
  LocalizedRobot(RobotInterface& car, VisualLocalizer& localizer, const Pose2& start, double max_estimate_age)
      : car_(car), localizer_(localizer), start_(start), max_estimate_age_(max_estimate_age) {}

  RobotState state() override;
  void sendVelocityCommand(double v, double omega) override { car_.sendVelocityCommand(v, omega); }
  void stop() override { car_.stop(); }
  void waitForNextCycle(double period) override { car_.waitForNextCycle(period); }
  // The frames are the localizer's; none are passed on.
  bool nextCameraFrame(render::RgbdFrame&) override { return false; }
  // Called with every frame right after it was tracked (e.g. to build a map at the estimated pose).
  using TrackedFrameObserver = std::function<void(const render::RgbdFrame&, const CameraPoseEstimate&)>;
  void setTrackedFrameObserver(TrackedFrameObserver observer) { observer_ = std::move(observer); }

 private:
  RobotInterface& car_;
  VisualLocalizer& localizer_;
  Pose2 start_;
  double max_estimate_age_;
  render::RgbdFrame frame_;  // reused buffers
  TrackedFrameObserver observer_;
};

}  // namespace lightnav::nav
