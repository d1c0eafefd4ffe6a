#include "lightnav/render/camera_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lightnav::render {

PinholeIntrinsics intrinsicsFor(const world::CameraSpec& camera) {
  PinholeIntrinsics k;
  k.width = camera.width;
  k.height = camera.height;
  k.fx = k.fy = (camera.width / 2.0) / std::tan(camera.hfov / 2.0);
  k.cx = (camera.width - 1) / 2.0;
  k.cy = (camera.height - 1) / 2.0;
  return k;
}

Pose3 sensorPoseOnCar(const world::CameraSpec& camera) {
  Pose3 p;
  p.x = camera.mount_x;
  p.y = camera.mount_y;
  p.z = camera.mount_z;
  p.pitch = camera.mount_pitch;
  return p;
}

Pose3 composeOnCar(const Pose2& car, const Pose3& s) {
  const double c = std::cos(car.theta), sn = std::sin(car.theta);
  Pose3 w = s;
  w.x = car.x + c * s.x - sn * s.y;
  w.y = car.y + sn * s.x + c * s.y;
  // The car only turns about z: Rz(theta) Rz(yaw) Ry(pitch) Rx(roll) = Rz(theta + yaw) Ry Rx.
  w.yaw = wrapToPi(car.theta + s.yaw);
  return w;
}

OpticalAxes opticalAxes(const Pose3& p) {
  const double cy = std::cos(p.yaw), sy = std::sin(p.yaw);
  const double cp = std::cos(p.pitch), sp = std::sin(p.pitch);
  const double cr = std::cos(p.roll), sr = std::sin(p.roll);
  // Columns of R = Rz(yaw) Ry(pitch) Rx(roll): the body's x (forward), y (left) and z (up) axes.
  const std::array<double, 3> forward = {cy * cp, sy * cp, -sp};
  const std::array<double, 3> left = {cy * sp * sr - sy * cr, sy * sp * sr + cy * cr, cp * sr};
  const std::array<double, 3> up = {cy * sp * cr + sy * sr, sy * sp * cr - cy * sr, cp * cr};
  OpticalAxes a;
  a.forward = forward;
  a.right = {-left[0], -left[1], -left[2]};
  a.down = {-up[0], -up[1], -up[2]};
  return a;
}

std::array<double, 3> backProject(const PinholeIntrinsics& k, const Pose3& pose, double c, double r,
                                  double z) {
  const OpticalAxes a = opticalAxes(pose);
  const double x = (c - k.cx) / k.fx, y = (r - k.cy) / k.fy;
  std::array<double, 3> p{};
  const double o[3] = {pose.x, pose.y, pose.z};
  for (int i = 0; i < 3; ++i) p[i] = o[i] + z * (a.forward[i] + x * a.right[i] + y * a.down[i]);
  return p;
}

std::array<double, 9> bodyRotation(const Pose3& p) {
  const double cy = std::cos(p.yaw), sy = std::sin(p.yaw), cp = std::cos(p.pitch), sp = std::sin(p.pitch);
  const double cr = std::cos(p.roll), sr = std::sin(p.roll);
  return {cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
          sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
          -sp,     cp * sr,                cp * cr};
}

namespace {

// World direction of the ray through pixel (c, r), scaled to unit z-depth.
std::array<double, 3> rayDirection(const std::array<double, 9>& R, const PinholeIntrinsics& k, double c,
                                   double r) {
  const double body[3] = {1.0, -(c - k.cx) / k.fx, -(r - k.cy) / k.fy};
  return {R[0] * body[0] + R[1] * body[1] + R[2] * body[2], R[3] * body[0] + R[4] * body[1] + R[5] * body[2],
          R[6] * body[0] + R[7] * body[1] + R[8] * body[2]};
}

double elevation(const std::array<double, 3>& d) { return std::atan2(d[2], std::hypot(d[0], d[1])); }

}  // namespace

double fullBandDistance(const PinholeIntrinsics& k, const Pose3& sensor, double z_min, double z_max) {
  const std::array<double, 9> R = bodyRotation(sensor);
  const double zc = sensor.z;
  const double right = k.width - 1, bottom = k.height - 1;
  const double top = std::min({elevation(rayDirection(R, k, 0, 0)), elevation(rayDirection(R, k, right, 0)),
                               elevation(rayDirection(R, k, k.cx, 0))});
  const double low = std::max({elevation(rayDirection(R, k, 0, bottom)), elevation(rayDirection(R, k, right, bottom)),
                               elevation(rayDirection(R, k, k.cx, bottom))});
  const double inf = std::numeric_limits<double>::infinity();
  double d = 0;
  if (z_max > zc) d = std::max(d, top > 0 ? (z_max - zc) / std::tan(top) : inf);
  if (z_min < zc) d = std::max(d, low < 0 ? (zc - z_min) / std::tan(-low) : inf);
  return d;
}

}  // namespace lightnav::render
