#include "lightnav/vslam/render_frames.h"

#include <algorithm>
#include <cmath>

namespace lightnav::vslam {

RgbdCamera cameraFor(const render::PinholeIntrinsics& k) {
  RgbdCamera c;
  c.name = "rendered";
  c.width = k.width;
  c.height = k.height;
  c.fx = k.fx, c.fy = k.fy, c.cx = k.cx, c.cy = k.cy;
  c.depth_factor = 1000;
  c.bf = k.fx * 0.05;
  c.disparity_sigma = kRenderedDisparitySigma;
  return c;
}

RgbdInput inputFromFrame(const render::RgbdFrame& f) {
  RgbdInput in;
  in.timestamp = f.timestamp;
  in.width = f.width();
  in.height = f.height();
  const std::size_t n = std::size_t(in.width) * std::size_t(in.height);
  in.gray.assign(n, 0);
  if (f.rgb.size() == 3 * n)
    for (std::size_t i = 0; i < n; ++i) {
      const int v = (4899 * f.rgb[3 * i] + 9617 * f.rgb[3 * i + 1] + 1868 * f.rgb[3 * i + 2] + 8192) >> 14;
      in.gray[i] = std::uint8_t(std::min(v, 255));
    }
  if (f.depth_mm.size() == n) in.depth = f.depth_mm;
  return in;
}

Eigen::Isometry3d opticalPoseInWorld(const render::Pose3& p) {
  const Eigen::Matrix3d Rbody = (Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(p.pitch, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(p.roll, Eigen::Vector3d::UnitX())).toRotationMatrix();
  Eigen::Matrix3d bodyFromOptical;  // columns: optical x, y, z in body axes
  bodyFromOptical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Rbody * bodyFromOptical;
  T.translation() = Eigen::Vector3d(p.x, p.y, p.z);
  return T;
}

render::Pose3 sensorPoseOfOptical(const Eigen::Isometry3d& T_wc) {
  const Eigen::Matrix3d& R = T_wc.linear();
  Eigen::Matrix3d body;  // columns: body forward (optical z), left (-x), up (-y) in the world
  body << R.col(2), -R.col(0), -R.col(1);
  render::Pose3 p;
  p.x = T_wc.translation().x(), p.y = T_wc.translation().y(), p.z = T_wc.translation().z();
  p.yaw = std::atan2(body(1, 0), body(0, 0));
  p.pitch = std::asin(std::clamp(-body(2, 0), -1.0, 1.0));
  p.roll = std::atan2(body(2, 1), body(2, 2));
  return p;
}

}  // namespace lightnav::vslam
