#pragma once
// RobotInterface over the Box2D simulator. Its pose is the simulator's ground truth (what
// `localization = truth` navigates on; with `vslam` a LocalizedRobot replaces it by the tracker's).
// Physics runs at its own rate in between control cycles; an observer sees every physics step (for
// ground-truth metrics and recording), the navigator not. With a camera attached, a frame is
// rendered from the true pose at the start time, before the car first moves, and then at the first
// physics step at or after each camera period.
#include <deque>
#include <functional>
#include <memory>

#include "lightnav/nav/robot_interface.h"
#include "lightnav/sim/simulator.h"

namespace lightnav::render {
class Renderer;
}

namespace lightnav::rig {

class SimulatedCar : public nav::RobotInterface {
 public:
  SimulatedCar(sim::Simulator& sim, double physics_dt);
  ~SimulatedCar() override;

  nav::RobotState state() override;
  void sendVelocityCommand(double v, double omega) override;
  void waitForNextCycle(double period) override;
  bool nextCameraFrame(render::RgbdFrame& out) override;

  // Renders the camera with `renderer` at `rate_hz`: frames numbered from 0, the first at the
  // simulator's time now, before the next physics step moves the car (a tracker started at the
  // car's start pose must see its first frame from there).
  void attachCamera(std::unique_ptr<render::Renderer> renderer, double rate_hz);
  // Called after every physics step with the time it advanced (s) and the frame rendered at that
  // step (nullptr if none); and with dt = 0 for the frame rendered before the first step.
  using StepObserver = std::function<void(const sim::Simulator&, double dt, const render::RgbdFrame*)>;
  void setStepObserver(StepObserver observer) { observer_ = std::move(observer); }
  // Frames are queued for nextCameraFrame only when someone takes them (a tracker); a recording
  // run sees them through the observer. Default: queued.
  void setQueueFrames(bool queue) { queue_frames_ = queue; }
  // Called with every rendered frame before anyone sees it (camera faults); a frame it returns
  // false for is lost: neither queued nor shown to the step observer.
  using FrameFilter = std::function<bool(render::RgbdFrame&)>;
  void setFrameFilter(FrameFilter filter) { filter_ = std::move(filter); }
  std::uint64_t droppedFrames() const { return dropped_; }

 private:
  const render::RgbdFrame* captureIfDue();
  // Captures a frame if one is due and shows it to the observer with `dt`, the step just taken (0:
  // none; then the observer hears only of a frame).
  void captureAndObserve(double dt, bool observeWithoutFrame);

  sim::Simulator& sim_;
  double physics_dt_;
  StepObserver observer_;
  FrameFilter filter_;
  std::unique_ptr<render::Renderer> renderer_;
  double camera_period_ = 0, next_frame_t_ = 0;
  std::uint64_t frames_ = 0, dropped_ = 0;
  bool queue_frames_ = true;
  std::deque<render::RgbdFrame> queue_;    // captured, not taken yet
  std::deque<render::RgbdFrame> spare_;    // taken frames' buffers, reused
};

}  // namespace lightnav::rig
