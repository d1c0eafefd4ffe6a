#include "lightnav/nav/stop_checked_robot.h"

namespace lightnav::nav {

void StopCheckedRobot::sendVelocityCommand(double v, double omega) {
  const double capped = check_.cappedSpeed(odometry_(), v, omega);
  if (capped < v) {
    ++capped_;
    omega *= capped / v;  // same curvature: the path the command was for, slower
    v = capped;
  }
  car_.sendVelocityCommand(v, omega);
}

}  // namespace lightnav::nav
