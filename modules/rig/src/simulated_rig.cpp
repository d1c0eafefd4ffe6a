#include "lightnav/rig/simulated_rig.h"

#include <limits>

#include "lightnav/common/error.h"
#include "lightnav/common/thread_count.h"
#include "lightnav/render/frame_faults.h"
#include "lightnav/render/renderer.h"
#include "lightnav/vslam/render_frames.h"

namespace lightnav::rig {

SimulatedRig::SimulatedRig(const world::Scenario& s, bool camera, bool localize, const vslam::Atlas* atlas,
                           const std::optional<Pose2>& believed_start)
    : simulator_(s), physics_dt_(1.0 / s.run.physics_rate_hz), car_(simulator_, physics_dt_),
      faults_(s.faults),
      stop_check_(s.car.length, s.car.width, nav::DepthStopOptions::load(s.config)),
      min_clearance_(simulator_.clearance()),
      min_time_to_collision_(simulator_.timeToCollision()) {
  if (camera || localize) {
    auto renderer = std::make_unique<render::Renderer>(s, render::RenderOptions::fromConfig(s.config));
    if (localize) {
      const Pose2 start = believed_start.value_or(s.car.start);
      localizer_ = atlas ? std::make_unique<nav::VisualLocalizer>(s, renderer->intrinsics(), renderer->sensorOnCar(), *atlas)
                         : std::make_unique<nav::VisualLocalizer>(s, renderer->intrinsics(), renderer->sensorOnCar(), start);
      // Three camera periods without a frame (frames lost), beyond the tracking latency: the car
      // stops, so that it has barely moved from the view the tracker saw last when frames come back.
      nav::LocalizedRobotOptions lo;
      lo.latency = s.run.tracking_latency;
      lo.max_estimate_age = 3.0 / s.camera.rate_hz + lo.latency;
      lo.worker = threadsOrCores(s.run.threads) >= 2;
      localized_ = std::make_unique<nav::LocalizedRobot>(car_, *localizer_, start, lo);
    }
    car_.attachCamera(std::move(renderer), s.camera.rate_hz);
    car_.setQueueFrames(localize);
    if (faults_.dropsFrames() || faults_.changesFrames())
      car_.setFrameFilter([this, seed = s.seed](render::RgbdFrame& f) { return render::applyFrameFaults(faults_, seed, f); });
    // The simulator's car pose is the car's wheel odometry here (exact; a real car's drifts slowly,
    // and the check keeps only points within 1.5 m ahead, each until a frame sees its place again).
    if (stop_check_.enabled())
      stop_checked_ = std::make_unique<nav::StopCheckedRobot>(
          localized_ ? static_cast<nav::RobotInterface&>(*localized_) : car_, stop_check_, [this] { return simulator_.carPose(); });
  }
  car_.setStepObserver([this](const sim::Simulator& sm, double dt, const render::RgbdFrame* frame) {
    min_clearance_ = std::min(min_clearance_, sm.clearance());
    // Looking no further ahead than the smallest time so far is enough for the minimum, and cheap.
    min_time_to_collision_ = std::min(min_time_to_collision_,
                                      sm.timeToCollision(std::min(min_time_to_collision_, sim::Simulator::kTimeToCollisionHorizon)));
    if (frame && localizer_) camera_truth_.push_back({frame->timestamp, vslam::opticalPoseInWorld(frame->sensor_in_world)});
    if (frame && stop_checked_) stop_check_.addFrame(*frame, sm.carPose());
    if (hook_) hook_(sm, dt, frame);
    // The tracker is not told: it sees the move only in the next frames.
    if (faults_.kidnap_time && !kidnapped_ && sm.time() + 1e-9 >= *faults_.kidnap_time) {
      simulator_.setCarPose(faults_.kidnap_pose);
      kidnapped_ = true;
    }
  });
}

nav::RobotInterface& SimulatedRig::robot() {
  if (stop_checked_) return *stop_checked_;
  return localized_ ? static_cast<nav::RobotInterface&>(*localized_) : car_;
}

vslam::Atlas SimulatedRig::releaseAtlas() {
  if (!localizer_) throw Error("rig: a drive without camera localisation has no atlas");
  return localizer_->releaseAtlas();
}

double SimulatedRig::trackerAteRmse() const {
  return localizer_ ? ateRmseOf(localizer_->estimates()) : std::numeric_limits<double>::quiet_NaN();
}

double SimulatedRig::ateRmseOf(const std::vector<nav::CameraPoseEstimate>& estimates) const {
  std::vector<vslam::StampedPose> estimate;
  for (const nav::CameraPoseEstimate& e : estimates)
    if (e.ok) estimate.push_back({e.t, vslam::opticalPoseInWorld(e.camera)});
  return estimate.size() >= 3 ? vslam::evaluateTrajectory(estimate, camera_truth_).ate_rmse_m
                              : std::numeric_limits<double>::quiet_NaN();
}

void SimulatedRig::relocalizationError(double& position_m, double& angle_deg, double& time_s) const {
  position_m = angle_deg = time_s = std::numeric_limits<double>::quiet_NaN();
  if (!localizer_ || localizer_->firstRelocalizedFrame() < 0) return;
  const std::size_t i = std::size_t(localizer_->firstRelocalizedFrame());
  if (i >= camera_truth_.size()) return;
  const nav::CameraPoseEstimate& e = localizer_->estimates()[i];
  const Eigen::Isometry3d est = vslam::opticalPoseInWorld(e.camera), truth = camera_truth_[i].T_wc;
  position_m = (est.translation() - truth.translation()).norm();
  angle_deg = rad2deg(Eigen::AngleAxisd(est.linear().transpose() * truth.linear()).angle());
  time_s = e.t;
}

}  // namespace lightnav::rig
