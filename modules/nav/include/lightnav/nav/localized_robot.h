#pragma once
// A RobotInterface whose pose comes from the car's camera: it wraps another RobotInterface (the car:
// speeds, commands, camera frames), feeds every new frame to a VisualLocalizer, and reports the
// latest estimate carried forward to the present by the wheel speeds. While the tracker is lost, or
// its latest frame is older than `max_estimate_age` (camera frames lost on the way), the pose is
// marked invalid. The navigator above it cannot tell it from any other car.
//
// A frame's estimate counts from `latency` seconds (simulated) after its capture, as a tracker on a
// real car needs its time: state() at time t reports the estimate of the last frame captured at or
// before t - latency. With `worker` the frames are tracked on a thread of their own as they arrive,
// while the caller drives on (plans, steps the world, renders); state() waits only for the frames
// the time rule asks for. The rule, not the thread's progress, picks the estimate, and the frames
// are tracked one after the other in capture order either way: the same results with and without
// the worker.
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <optional>

#include "lightnav/nav/robot_interface.h"
#include "lightnav/nav/visual_localizer.h"

namespace lightnav::nav {

struct LocalizedRobotOptions {
  double max_estimate_age = 0.1;  // (s) dead reckoning from the last used frame is trusted this long
  double latency = 0;             // (s) from a frame's capture until its estimate is used, >= 0
  bool worker = false;            // track on a thread of its own (same results)
};

// The tracker's counts as of the frame whose estimate is in use (a snapshot taken right after that
// frame was tracked, on whichever thread tracked it).
struct TrackingProgress {
  std::size_t frames = 0;         // frames tracked, lost ones included
  std::size_t lost_frames = 0;
  std::size_t loop_closures = 0;  // the tracker's map corrections by loop closing
};

class LocalizedRobot : public RobotInterface {
 public:
  // `start`: the pose reported until the first frame's estimate is used (the tracker starts there
  // too).
  LocalizedRobot(RobotInterface& car, VisualLocalizer& localizer, const Pose2& start, const LocalizedRobotOptions& options);
  ~LocalizedRobot() override;  // stops the worker after the frame it is tracking
  LocalizedRobot(const LocalizedRobot&) = delete;
  LocalizedRobot& operator=(const LocalizedRobot&) = delete;

  RobotState state() override;
  void sendVelocityCommand(double v, double omega) override { car_.sendVelocityCommand(v, omega); }
  void stop() override { car_.stop(); }
  void waitForNextCycle(double period) override { car_.waitForNextCycle(period); }
  // The frames are the localizer's; none are passed on.
  bool nextCameraFrame(render::RgbdFrame&) override { return false; }
  // Called with every frame when its estimate comes into use, in capture order, on the caller's
  // thread (e.g. to build a map at the estimated pose).
  using TrackedFrameObserver = std::function<void(const render::RgbdFrame&, const CameraPoseEstimate&)>;
  void setTrackedFrameObserver(TrackedFrameObserver observer) { observer_ = std::move(observer); }

  // The estimate state() uses now (none before the first frame's comes into use). While the worker
  // runs, read the localizer through this, not directly: the worker may be ahead of it.
  const std::optional<CameraPoseEstimate>& estimate() const { return current_; }
  const TrackingProgress& progress() const { return progress_; }
  // Tracks every frame taken so far and stops the worker: the localizer is then complete and idle.
  // Call it before reading the localizer's results at the end of a drive.
  void finish();

 private:
  struct Job;
  struct Worker;
  // Brings the frames captured at or before `cutoff` into use: tracks them (or waits for the
  // worker), calls the observer, and makes the last one current.
  void catchUp(double cutoff);

  RobotInterface& car_;
  VisualLocalizer& localizer_;
  Pose2 start_;
  LocalizedRobotOptions options_;
  render::RgbdFrame frame_;  // reused buffers
  std::deque<Job> pending_;  // taken frames not yet in use, in capture order
  std::unique_ptr<Worker> worker_;
  std::optional<CameraPoseEstimate> current_;
  TrackingProgress progress_;
  TrackedFrameObserver observer_;
};

}  // namespace lightnav::nav
