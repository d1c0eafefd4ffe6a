#pragma once
// `lightnav run --record`: while the car drives, takes the camera's RGB-D frames (SimulatedCar renders
// them at [camera] rate_hz from the true pose) and writes run.rawlog (MRPT: every frame as a
// CObservation3DRangeScan, a CObservationOdometry stream integrated from the commanded velocities
// with noise, and the ground truth as CObservationRobotPose), plus groundtruth.txt, the camera's true
// pose per frame in TUM format (timestamp tx ty tz qx qy qz qw, optical frame: x right, y down,
// z forward).
// Files appear only when finish() completes (temporary names until then).
#include <memory>
#include <string>

#include "lightnav/render/rgbd_frame.h"
#include "lightnav/sim/simulator.h"
#include "lightnav/world/scenario.h"

namespace lightnav::rig {

struct RecordingOptions {
  double odometry_speed_noise = 0.02;  // relative sigma of the integrated forward speed
  double odometry_turn_noise = 0.01;   // sigma added to the turn rate (rad/s)
};

// One TUM trajectory line: time (s), the camera's position and its optical frame's orientation.
std::string tumPoseLine(double t, const render::Pose3& sensorInWorld);

class RunRecorder {
 public:
  // Throws lightnav::Error for an unwritable directory.
  RunRecorder(const world::Scenario& scenario, const std::string& dir, const RecordingOptions& options = {});
  ~RunRecorder();
  // After every physics step of `dt` seconds (0: the frame taken at the start, before the first
  // step): integrates odometry and records `frame` (the camera's frame captured at this step, or
  // nullptr) with the odometry and the ground truth at its time.
  void onPhysicsStep(const sim::Simulator& sim, double dt, const render::RgbdFrame* frame);
  // Closes run.rawlog and writes groundtruth.txt.
  void finish();
  std::size_t frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightnav::rig
