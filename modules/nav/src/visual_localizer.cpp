#include "lightnav/nav/visual_localizer.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "lightnav/render/camera_model.h"
#include "lightnav/render/mrpt_observation.h"
#include "lightnav/vslam/render_frames.h"
#include "lightnav/vslam/tracker.h"
#include "lightnav/vslam/trajectory.h"

namespace lightnav::nav {

struct VisualLocalizer::Impl {
  Impl(const world::Scenario& s, const render::PinholeIntrinsics& k, const render::Pose3& mount, const Pose2& start)
      : sensorOnCar(mount),
        tracker(vslam::cameraFor(k), vslam::TrackerOptions::load(s.config), s.seed,
                vslam::opticalPoseInWorld(render::composeOnCar(start, mount))) {}
  Impl(const world::Scenario& s, const render::PinholeIntrinsics& k, const render::Pose3& mount,
       const vslam::Atlas& atlas)
      : sensorOnCar(mount), tracker(vslam::cameraFor(k), vslam::TrackerOptions::load(s.config), atlas, s.seed) {}
  render::Pose3 sensorOnCar;
  vslam::Tracker tracker;
  vslam::RgbdInput input;
  std::size_t lost = 0;
  std::vector<vslam::StampedPose> tracked;  // T_wc of the ok frames, recording time stamps
  std::vector<int> anchorKeyframe;           // per estimate: its reference keyframe, -1 when lost
  std::vector<Eigen::Isometry3d> anchorPose; // per estimate: T_kc, its pose relative to that keyframe

  // The camera's and the car's pose for a tracked camera pose T_wc.
  void setPoses(const Eigen::Isometry3d& T_wc, CameraPoseEstimate& e) const {
    e.camera = vslam::sensorPoseOfOptical(T_wc);
    // The car turns only about z, so the camera's heading is the car's (plus the mount's yaw) and the
    // mount's planar offset is undone in that heading.
    const double theta = wrapToPi(e.camera.yaw - sensorOnCar.yaw);
    const double c = std::cos(theta), s = std::sin(theta);
    e.car = {e.camera.x - (c * sensorOnCar.x - s * sensorOnCar.y), e.camera.y - (s * sensorOnCar.x + c * sensorOnCar.y),
             theta};
  }
};

VisualLocalizer::VisualLocalizer(const world::Scenario& scenario, const render::PinholeIntrinsics& intrinsics,
                                 const render::Pose3& sensorOnCar, const Pose2& carStart)
    : impl_(std::make_unique<Impl>(scenario, intrinsics, sensorOnCar, carStart)) {}

VisualLocalizer::VisualLocalizer(const world::Scenario& scenario, const render::PinholeIntrinsics& intrinsics,
                                 const render::Pose3& sensorOnCar, const vslam::Atlas& atlas)
    : impl_(std::make_unique<Impl>(scenario, intrinsics, sensorOnCar, atlas)) {}

VisualLocalizer::~VisualLocalizer() = default;

vslam::Atlas VisualLocalizer::atlas() const { return impl_->tracker.atlas(); }
vslam::Atlas VisualLocalizer::releaseAtlas() { return impl_->tracker.releaseAtlas(); }
std::size_t VisualLocalizer::loopDetections() const { return impl_->tracker.stats().loops_detected; }
std::size_t VisualLocalizer::loopClosures() const { return impl_->tracker.stats().loop_closures; }

const CameraPoseEstimate& VisualLocalizer::addFrame(const render::RgbdFrame& frame) {
  Impl& im = *impl_;
  const vslam::FrameResult r = im.tracker.track(vslam::inputFromFrame(frame));
  CameraPoseEstimate e;
  e.t = frame.timestamp;
  map_restarted_ = map_restarted_ || (r.initialized_map && !estimates_.empty());
  e.ok = r.state == vslam::TrackingState::Ok && !map_restarted_;
  im.setPoses(r.T_wc, e);
  im.anchorKeyframe.push_back(e.ok ? r.reference_keyframe : -1);
  im.anchorPose.push_back(r.T_kc);
  // Position covariance: the rho block of the right perturbation, rotated into the world.
  const Eigen::Matrix3d Pw = r.T_wc.linear() * r.covariance.topLeftCorner<3, 3>() * r.T_wc.linear().transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(Pw.topLeftCorner<2, 2>());
  e.sigma_xy = std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()));
  im.lost += e.ok ? 0 : 1;
  if (e.ok) im.tracked.push_back({render::kSimulationEpoch + frame.timestamp, r.T_wc});
  if (r.relocalized && first_relocalized_ < 0) first_relocalized_ = long(estimates_.size());
  relocalizations_ += r.relocalized ? 1 : 0;
  if (r.loop_detected)
    loop_events_.push_back({e.t, r.reference_keyframe, r.loop_keyframe, r.loop_correction_m, r.loop_correction_deg, r.loop_closed});
  const bool wasTracking = !estimates_.empty() && estimates_.back().ok;
  if (!e.ok && wasTracking) {
    ++lost_episodes_;
    lost_since_ = e.t;
  }
  if (e.ok && lost_since_ >= 0) {
    longest_loss_ = std::max(longest_loss_, e.t - lost_since_);
    lost_since_ = -1;
  }
  estimates_.push_back(e);
  return estimates_.back();
}

std::size_t VisualLocalizer::lostFrames() const { return impl_->lost; }

std::vector<CameraPoseEstimate> VisualLocalizer::reanchored(const vslam::Atlas& atlas) const {
  const std::vector<vslam::StampedPose> keyframes = atlas.keyframePoses();
  std::vector<CameraPoseEstimate> out = estimates_;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const int k = impl_->anchorKeyframe[i];
    if (k >= 0 && std::size_t(k) < keyframes.size()) impl_->setPoses(keyframes[std::size_t(k)].T_wc * impl_->anchorPose[i], out[i]);
  }
  return out;
}

double VisualLocalizer::longestLoss() const {
  return lost_since_ < 0 ? longest_loss_ : std::max(longest_loss_, estimates_.back().t - lost_since_);
}

std::string VisualLocalizer::trackedTrajectoryTum() const { return vslam::formatTumTrajectory(impl_->tracked); }

}  // namespace lightnav::nav
