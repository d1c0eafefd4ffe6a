#pragma once
// lightnav's synthetic RGB-D frames (lightnav::render) and MRPT rawlog observations as tracker input.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lightnav/render/rgbd_frame.h"
#include "lightnav/vslam/camera.h"
#include "lightnav/vslam/rgbd_input.h"
#include "lightnav/vslam/trajectory.h"

namespace lightnav::vslam {

// The camera of rendered frames: their pinhole intrinsics, no distortion, depth in millimetres
// (depth_factor 1000), bf = fx * 0.05 m (the D435i's 50 mm stereo baseline) and disparity_sigma
// kRenderedDisparitySigma: a stereo depth camera's disparity is precise to a fraction of a pixel
// (the renderer's depth model, sigma_z = 0.0015 z^2, is 0.035 px of disparity, docs/rendering.md;
// 0.08 px trusts it about half as much, room for real sensors' worse days). docs/tracker.md
// "Depth residual".
inline constexpr double kRenderedDisparitySigma = 0.08;  // (px)
RgbdCamera cameraFor(const render::PinholeIntrinsics& intrinsics);

// Grey (ITU-R BT.601 luma of the RGB image, as OpenCV's RGB2GRAY) and depth of a frame; timestamp
// the frame's. A frame without colour gives a black image (tracked as "no texture").
RgbdInput inputFromFrame(const render::RgbdFrame& frame);

// The optical camera frame (x right, y down, z forward) in the world for an MRPT sensor pose
// (x forward, y left, z up): the tracker's T_wc for ground truth comparisons.
Eigen::Isometry3d opticalPoseInWorld(const render::Pose3& sensorInWorld);
// Its inverse: the MRPT sensor pose (yaw, pitch, roll) of an optical camera pose T_wc.
render::Pose3 sensorPoseOfOptical(const Eigen::Isometry3d& T_wc);

// Streams the RGB-D frames of an MRPT rawlog (CObservation3DRangeScan, through
// render::RawlogReader, so both rawlog formats, gzip or not) as tracker input, with timestamps in
// UNIX time as stored. Ground truth, when the log has it (lightnav recordings): each
// CObservationRobotPose stamped like the frame before it gives the car's pose, composed with that
// frame's sensor pose into the camera's optical frame in the world. The start comment of a
// lightnav recording gives the pose its tracker started from.
// Throws lightnav::Error "FILE: ..." for a missing, damaged or truncated log, an observation without
// a range image, or frames whose camera intrinsics change within the log.
class RawlogFrames {
 public:
  explicit RawlogFrames(const std::string& path);
  ~RawlogFrames();
  RawlogFrames(RawlogFrames&&) noexcept;
  RawlogFrames& operator=(RawlogFrames&&) noexcept;

  // The next frame and its camera (cameraFor its intrinsics); false at the end of the log.
  bool next(RgbdInput& frame, RgbdCamera& camera);
  // The camera's known start pose (T_wc) from the log's start comment (render/recording_start.h),
  // once it has been read (it precedes the first frame of lightnav recordings); nullopt without one.
  std::optional<Eigen::Isometry3d> knownStart() const;
  const std::vector<StampedPose>& groundTruth() const;  // read so far
  std::size_t frames() const;                           // returned so far

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightnav::vslam
