#pragma once
// The synthetic camera's output as a plain value type: an RGB image and a registered z-depth image
// with their pinhole intrinsics, the capture time and the camera's pose. No MRPT or OpenCV here; the
// conversion to mrpt::obs::CObservation3DRangeScan lives in mrpt_observation.h.
#include <cstdint>
#include <vector>

#include "lightnav/common/geometry.h"

namespace lightnav::render {

// Pinhole intrinsics shared by the colour and the depth image (they are registered: one camera).
// Pixel (c, r) has its centre at image coordinates (c, r); its ray is ((c-cx)/fx, (r-cy)/fy, 1) in the
// optical frame (x right, y down, z forward). No lens distortion.
struct PinholeIntrinsics {
  int width = 0;   // (px)
  int height = 0;  // (px)
  double fx = 0, fy = 0;  // focal lengths (px)
  double cx = 0, cy = 0;  // principal point (px)
};

// A 6D pose in MRPT's convention (CPose3D): position (m) and yaw, pitch, roll (rad), applied as
// Rz(yaw) Ry(pitch) Rx(roll); the body frame is x forward, y left, z up, so a positive pitch looks
// down.
struct Pose3 {
  double x = 0, y = 0, z = 0;
  double yaw = 0, pitch = 0, roll = 0;
};

// One RGB-D frame. Depth is the z-depth along the optical axis (not the ray length), in millimetres,
// 0 where the sensor gives no measurement (out of range, at depth discontinuities).
struct RgbdFrame {
  PinholeIntrinsics intrinsics;
  double timestamp = 0;         // capture time (s); simulated time for rendered frames
  std::uint64_t index = 0;      // frame number (it also seeds the frame's noise)
  Pose2 car_pose;               // ground-truth pose of the car in the world at capture
  Pose3 sensor_on_car;          // the camera on the car (MRPT sensorPose)
  Pose3 sensor_in_world;        // the camera in the world: car_pose composed with sensor_on_car
  std::vector<std::uint8_t> rgb;        // width*height*3 bytes, row-major, R G B
  std::vector<std::uint16_t> depth_mm;  // width*height, row-major, mm, 0 = invalid

  int width() const { return intrinsics.width; }
  int height() const { return intrinsics.height; }
  std::uint16_t depthAt(int c, int r) const { return depth_mm[std::size_t(r) * width() + c]; }
  const std::uint8_t* rgbAt(int c, int r) const { return &rgb[(std::size_t(r) * width() + c) * 3]; }
};

}  // namespace lightnav::render
