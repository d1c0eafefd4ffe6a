#pragma once
// A RobotInterface whose forward speed commands pass the depth stop check first (the car's own last
// line of safety, as a real car's firmware would hold it): it wraps another RobotInterface and caps
// each command with DepthStopCheck::cappedSpeed, keeping the command's curvature (the turn rate
// scales with the speed), so the car slows and halts on the path it was sent along. The navigator
// above it cannot tell it from any other car.
#include <functional>

#include "lightnav/nav/depth_stop_check.h"
#include "lightnav/nav/robot_interface.h"

namespace lightnav::nav {

class StopCheckedRobot : public RobotInterface {
 public:
  // `check` is fed its frames by the caller (it sees the raw camera frames as they are captured);
  // `odometry` gives the car's wheel-odometry pose now, the frame the check's points are kept in.
  StopCheckedRobot(RobotInterface& car, const DepthStopCheck& check, std::function<Pose2()> odometry)
      : car_(car), check_(check), odometry_(std::move(odometry)) {}

  RobotState state() override { return car_.state(); }
  void sendVelocityCommand(double v, double omega) override;
  void stop() override { car_.stop(); }
  void waitForNextCycle(double period) override { car_.waitForNextCycle(period); }
  bool nextCameraFrame(render::RgbdFrame& out) override { return car_.nextCameraFrame(out); }

  int cappedCommands() const { return capped_; }  // commands the check slowed down

 private:
  RobotInterface& car_;
  const DepthStopCheck& check_;
  std::function<Pose2()> odometry_;
  int capped_ = 0;
};

}  // namespace lightnav::nav
