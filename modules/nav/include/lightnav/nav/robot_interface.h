#pragma once
// The one seam between navigation and "a car" (after MRPT's CRobot2NavInterface): the navigator reads
// the pose estimate and speeds, takes the camera's frames, sends velocity commands and waits for the
// next control cycle. It never knows whether a simulator, a real car or a middleware bridge is
// behind it.
#include "lightnav/common/geometry.h"
#include "lightnav/render/rgbd_frame.h"

namespace lightnav::nav {

struct RobotState {
  double t = 0;             // time of the estimate (s)
  Pose2 pose;               // the car's pose estimate in the map frame
  double v = 0, omega = 0;  // current speeds (m/s, rad/s), as wheel odometry measures them
  bool pose_valid = true;   // false while localisation is lost
};

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;
  virtual RobotState state() = 0;
  // Forward speed v (m/s), turn rate omega (rad/s), held until the next command.
  virtual void sendVelocityCommand(double v, double omega) = 0;
  virtual void stop() { sendVelocityCommand(0.0, 0.0); }
  // Returns when the next control cycle is due, `period` seconds after the last one (a simulator
  // advances its physics; a real car sleeps).
  virtual void waitForNextCycle(double period) = 0;
  // The oldest camera frame not taken yet, moved into `out` (its buffers reused); false when there
  // is none (or the car has no camera). Frames come in capture order.
  virtual bool nextCameraFrame(render::RgbdFrame& out) {
    (void)out;
    return false;
  }
};

}  // namespace lightnav::nav
