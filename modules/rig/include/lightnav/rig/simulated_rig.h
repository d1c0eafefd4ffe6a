#pragma once
// (internal) The simulated car a drive needs: the Box2D world, the car with its camera when one is
// wanted, and with `localize` the camera localisation the navigator drives on. It watches every
// physics step for the ground truth of the metrics (clearance, time to collision, the camera's true
// poses), and applies the scenario's [faults]: camera faults to every rendered frame, the kidnap to
// the simulator. A car with a camera drives through the depth stop check (nav::DepthStopCheck, fed
// every raw frame as it is captured, on the simulator's pose as wheel odometry) unless [stop_check]
// turns it off.
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "lightnav/nav/depth_stop_check.h"
#include "lightnav/nav/localized_robot.h"
#include "lightnav/nav/stop_checked_robot.h"
#include "lightnav/rig/simulated_car.h"
#include "lightnav/nav/visual_localizer.h"
#include "lightnav/sim/simulator.h"
#include "lightnav/vslam/atlas.h"
#include "lightnav/vslam/trajectory.h"
#include "lightnav/world/faults.h"
#include "lightnav/world/scenario.h"

namespace lightnav::rig {

class SimulatedRig {
 public:
  // Throws lightnav::Error for a bad [render], [vslam] or [stop_check] section. With `atlas` (and `localize`) the
  // localisation starts by relocalising in it instead of at the known start pose. With [run] threads
  // >= 2 (or 0 on a machine of two or more cores) the tracker runs on a thread of its own: the caller
  // then reads the localizer only through localized()->estimate() and progress() until
  // localized()->finish(). `believed_start`: where the localisation starts without an atlas (the
  // scenario's start unless a [faults] pose_offset makes the car believe otherwise, believedStart()).
  SimulatedRig(const world::Scenario& s, bool camera, bool localize, const vslam::Atlas* atlas = nullptr,
               const std::optional<Pose2>& believed_start = std::nullopt);

  // What the navigator drives: the car itself, or the car seen through its camera localisation;
  // with a camera, behind the depth stop check.
  nav::RobotInterface& robot();
  sim::Simulator& simulator() { return simulator_; }
  SimulatedCar& car() { return car_; }
  nav::LocalizedRobot* localized() { return localized_.get(); }
  const nav::VisualLocalizer* localizer() const { return localizer_.get(); }
  // The tracker's map, moved out of it (nav::VisualLocalizer::releaseAtlas), after
  // localized()->finish(): the drive tracks no more frames. Throws lightnav::Error without a localizer.
  vslam::Atlas releaseAtlas();
  double minClearance() const { return min_clearance_; }
  // The smallest sim::Simulator::timeToCollision() over the start and every physics step (s).
  double minTimeToCollision() const { return min_time_to_collision_; }
  std::uint64_t droppedFrames() const { return car_.droppedFrames(); }
  bool kidnapped() const { return kidnapped_; }  // the [faults] kidnap has happened
  // Commands the depth stop check slowed down (0 without a camera or with the check off).
  int stopCheckCycles() const { return stop_checked_ ? stop_checked_->cappedCommands() : 0; }

  // Also called after every physics step (e.g. the recorder).
  void setStepHook(SimulatedCar::StepObserver hook) { hook_ = std::move(hook); }

  // The tracker's camera poses of the tracked (ok) frames against the true ones of the same frames
  // (TUM ATE, NaN with fewer than 3).
  double trackerAteRmse() const;
  // The same for other poses of the tracked frames (one per frame, as the localizer's estimates).
  double ateRmseOf(const std::vector<nav::CameraPoseEstimate>& estimates) const;
  // Error of the first pose relocalised in the atlas: position (m) and rotation angle (deg); NaN if
  // none was. `time_s`: when (simulated time).
  void relocalizationError(double& position_m, double& angle_deg, double& time_s) const;

 private:
  sim::Simulator simulator_;
  double physics_dt_;
  SimulatedCar car_;
  world::FaultSpec faults_;
  bool kidnapped_ = false;
  std::unique_ptr<nav::VisualLocalizer> localizer_;
  std::unique_ptr<nav::LocalizedRobot> localized_;
  nav::DepthStopCheck stop_check_;
  std::unique_ptr<nav::StopCheckedRobot> stop_checked_;  // with a camera and the check on
  std::vector<vslam::StampedPose> camera_truth_;
  double min_clearance_;
  double min_time_to_collision_;
  SimulatedCar::StepObserver hook_;
};

}  // namespace lightnav::rig
