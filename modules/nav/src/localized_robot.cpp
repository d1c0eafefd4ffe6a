#include "lightnav/nav/localized_robot.h"

#include <cmath>

namespace lightnav::nav {

RobotState LocalizedRobot::state() {
  RobotState s = car_.state();
  while (car_.nextCameraFrame(frame_)) {
    const CameraPoseEstimate& e = localizer_.addFrame(frame_);
    if (observer_) observer_(frame_, e);
  }
  if (!localizer_.hasEstimate()) {
    s.pose = start_;
    return s;
  }
  const CameraPoseEstimate& e = localizer_.latest();
  // Dead-reckon from the frame's time to now with the measured speeds (unicycle, midpoint heading).
  const double dt = std::max(0.0, s.t - e.t);
  const double mid = e.car.theta + 0.5 * s.omega * dt;
  s.pose = {e.car.x + s.v * dt * std::cos(mid), e.car.y + s.v * dt * std::sin(mid),
            wrapToPi(e.car.theta + s.omega * dt)};
  s.pose_valid = e.ok && dt <= max_estimate_age_;
  return s;
}

}  // namespace lightnav::nav
