#pragma once
// lightnav's synthetic RGB-D frames (lightnav::render) and MRPT rawlog observations as tracker input.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lightnav/render/rgbd_frame.h"
#include "lightnav/vslam/camera.h"
#include "lightnav/vslam/rgbd_input.h"

namespace lightnav::vslam {

// The camera of rendered frames: their pinhole intrinsics, no distortion, depth in millimetres
// (depth_factor 1000), bf = fx * 0.05 m (the D435i's 50 mm stereo baseline).
RgbdCamera cameraFor(const render::PinholeIntrinsics& intrinsics);

// Grey (ITU-R BT.601 luma of the RGB image, as OpenCV's RGB2GRAY) and depth of a frame; timestamp
// the frame's. A frame without colour gives a black image (tracked as "no texture").
RgbdInput inputFromFrame(const render::RgbdFrame& frame);

// The optical camera frame (x right, y down, z forward) in the world for an MRPT sensor pose
// (x forward, y left, z up): the tracker's T_wc for ground truth comparisons.
Eigen::Isometry3d opticalPoseInWorld(const render::Pose3& sensorInWorld);

}  // namespace lightnav::vslam
