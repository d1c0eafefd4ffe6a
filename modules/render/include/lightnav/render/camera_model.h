#pragma once
// The pinhole camera of a scenario and where it sits: intrinsics from [camera] (width, height,
// horizontal field of view, square pixels, centred principal point) and the camera pose from the
// car pose and the mount (x y z pitch on the car).
#include <array>

#include "lightnav/render/rgbd_frame.h"
#include "lightnav/world/scenario.h"

namespace lightnav::render {

// fx = fy = (width/2) / tan(hfov/2); cx = (width-1)/2, cy = (height-1)/2.
PinholeIntrinsics intrinsicsFor(const world::CameraSpec& camera);

// The camera's pose on the car (MRPT sensorPose): (mount_x, mount_y, mount_z, yaw 0, mount_pitch, roll 0).
Pose3 sensorPoseOnCar(const world::CameraSpec& camera);

// The pose of a sensor on the car composed with the car's planar pose: the sensor in the world.
Pose3 composeOnCar(const Pose2& car, const Pose3& sensorOnCar);

// The camera's optical axes in the world for a sensor pose (unit vectors, world frame):
// right (image +x), down (image +y), forward (optical axis, +z).
struct OpticalAxes {
  std::array<double, 3> right, down, forward;
};
OpticalAxes opticalAxes(const Pose3& sensorInWorld);

// R = Rz(yaw) Ry(pitch) Rx(roll), row-major: the body frame (x forward, y left, z up) to the world;
// its columns are the body's forward, left and up axes.
std::array<double, 9> bodyRotation(const Pose3& pose);

// The world point seen at pixel (c, r) with z-depth z (m): position + z*(forward + x*right + y*down)
// with x = (c-cx)/fx, y = (r-cy)/fy.
std::array<double, 3> backProject(const PinholeIntrinsics& k, const Pose3& sensorInWorld, double c,
                                  double r, double z);

// The horizontal distance from which on a camera at `sensor` (its z the height above the floor) sees
// the whole height band [z_min, z_max] (infinite if it never does): the top image row (its lowest
// point, at a corner) must rise to z_max and the bottom row (its highest point) fall to z_min.
double fullBandDistance(const PinholeIntrinsics& k, const Pose3& sensor, double z_min, double z_max);

}  // namespace lightnav::render
