#include "lightnav/vslam/camera.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>

#include "lightnav/common/config.h"
#include "lightnav/common/error.h"

namespace lightnav::vslam {

Eigen::Vector2d RgbdCamera::distort(const Eigen::Vector2d& px) const {
  if (!hasDistortion()) return px;
  const double x = (px.x() - cx) / fx, y = (px.y() - cy) / fy;
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
  const double yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
  return {fx * xd + cx, fy * yd + cy};
}

Eigen::Vector2d RgbdCamera::undistort(const Eigen::Vector2d& px) const {
  if (!hasDistortion()) return px;
  // Fixed-point iteration as OpenCV's undistortPoints (converges for the moderate TUM distortion),
  // followed by Gauss-Newton steps on distort(x) = px for sub-millipixel accuracy.
  const double xd = (px.x() - cx) / fx, yd = (px.y() - cy) / fy;
  // The iteration stops once a step moves the point by under 1e-7 px (1e-10 in normalised
  // coordinates): the Gauss-Newton steps below polish what is left, and ORB's 1500 candidates per
  // frame go through here.
  double x = xd, y = yd;
  for (int it = 0; it < 20; ++it) {
    const double r2 = x * x + y * y;
    const double icdist = 1.0 / (1 + r2 * (k1 + r2 * (k2 + r2 * k3)));
    const double dx = 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
    const double dy = p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
    const double nx = (xd - dx) * icdist, ny = (yd - dy) * icdist;
    const double step2 = (nx - x) * (nx - x) + (ny - y) * (ny - y);
    x = nx, y = ny;
    if (step2 < 1e-20) break;
  }
  Eigen::Vector2d u(fx * x + cx, fy * y + cy);
  for (int it = 0; it < 3; ++it) {
    const Eigen::Vector2d r = distort(u) - px;
    if (r.squaredNorm() < 1e-12) break;
    const double h = 1e-4;
    Eigen::Matrix2d J;
    J.col(0) = (distort(u + Eigen::Vector2d(h, 0)) - distort(u - Eigen::Vector2d(h, 0))) / (2 * h);
    J.col(1) = (distort(u + Eigen::Vector2d(0, h)) - distort(u - Eigen::Vector2d(0, h))) / (2 * h);
    u -= J.inverse() * r;
  }
  return u;
}

Eigen::Vector2d RgbdCamera::rollingShutterCorrect(const Eigen::Vector2d& px, double row, const Eigen::Vector3d& omega) const {
  if (readout <= 0 || height <= 0) return px;
  const double tau = (row / height - 0.5) * readout;
  const Eigen::Vector3d phi = omega * tau;
  const double th = phi.norm();
  if (th < 1e-12) return px;
  const Eigen::Vector3d ray((px.x() - cx) / fx, (px.y() - cy) / fy, 1.0);
  const Eigen::Vector3d r = Eigen::AngleAxisd(th, phi / th) * ray;
  if (!(r.z() > 1e-9)) return px;
  return {fx * r.x() / r.z() + cx, fy * r.y() / r.z() + cy};
}

RgbdCamera tumCamera(const std::string& name, bool undistort) {
  RgbdCamera c;
  c.name = name;
  c.readout = kKinectReadout;
  if (name == "fr1") {
    c.fx = 517.3, c.fy = 516.5, c.cx = 318.6, c.cy = 255.3;
    c.k1 = 0.2624, c.k2 = -0.9531, c.p1 = -0.0054, c.p2 = 0.0026, c.k3 = 1.1633;
  } else if (name == "fr2") {
    c.fx = 520.9, c.fy = 521.0, c.cx = 325.1, c.cy = 249.7;
    c.k1 = 0.2312, c.k2 = -0.7849, c.p1 = -0.0033, c.p2 = -0.0001, c.k3 = 0.9172;
  } else if (name == "fr3") {
    c.fx = 535.4, c.fy = 539.2, c.cx = 320.1, c.cy = 247.6;
  } else {
    throw Error("camera '" + name + "': unknown TUM camera (expected fr1, fr2, fr3 or a camera INI file)");
  }
  if (!undistort) c.k1 = c.k2 = c.p1 = c.p2 = c.k3 = 0;
  return c;
}

RgbdCamera loadCameraFile(const std::string& path) {
  const Config cfg = Config::fromFile(path);
  cfg.rejectUnknownSections({"intrinsics"}, {});
  ConfigSection s = cfg.section("intrinsics");
  RgbdCamera c;
  c.name = path;
  const auto pos = NumberRule::positiveValue();
  c.width = int(s.integer("width", c.width, 16, 16384));
  c.height = int(s.integer("height", c.height, 16, 16384));
  c.fx = s.requiredNumber("fx", pos);
  c.fy = s.requiredNumber("fy", pos);
  c.cx = s.requiredNumber("cx");
  c.cy = s.requiredNumber("cy");
  c.k1 = s.number("k1", 0);
  c.k2 = s.number("k2", 0);
  c.p1 = s.number("p1", 0);
  c.p2 = s.number("p2", 0);
  c.k3 = s.number("k3", 0);
  c.depth_factor = s.number("depth_factor", c.depth_factor, pos);
  c.bf = s.number("bf", c.bf, pos);
  c.readout = s.number("readout", c.readout, NumberRule::between(0, 0.1));
  c.disparity_sigma = s.number("disparity_sigma", c.disparity_sigma, NumberRule::between(0, 100));
  s.rejectUnreadKeys();
  return c;
}

RgbdCamera cameraFromArgument(const std::string& nameOrPath) {
  if (nameOrPath == "fr1" || nameOrPath == "fr2" || nameOrPath == "fr3") return tumCamera(nameOrPath);
  if (nameOrPath.size() > 4 && nameOrPath.compare(nameOrPath.size() - 4, 4, ".ini") == 0) return loadCameraFile(nameOrPath);
  throw Error("--camera " + nameOrPath + ": unknown camera (expected fr1, fr2, fr3 or FILE.ini)");
}

Eigen::Vector3d projectRgbd(const RgbdCamera& cam, const Eigen::Vector3d& X) {
  const double iz = 1.0 / X.z();
  const double u = cam.fx * X.x() * iz + cam.cx;
  return {u, cam.fy * X.y() * iz + cam.cy, u - cam.bf * iz};
}

Eigen::Matrix3d depthResidualJacobian(const RgbdCamera& cam, const Eigen::Vector3d& X) {
  Eigen::Matrix3d J = projectRgbdJacobian(cam, X);
  if (cam.disparity_sigma > 0) J.row(2) = (J.row(0) - J.row(2)) / cam.disparity_sigma;
  return J;
}

Eigen::Matrix3d projectRgbdJacobian(const RgbdCamera& cam, const Eigen::Vector3d& X) {
  const double iz = 1.0 / X.z(), iz2 = iz * iz;
  Eigen::Matrix3d J;
  J << cam.fx * iz, 0, -cam.fx * X.x() * iz2,
       0, cam.fy * iz, -cam.fy * X.y() * iz2,
       cam.fx * iz, 0, -cam.fx * X.x() * iz2 + cam.bf * iz2;
  return J;
}

Eigen::Vector2d projectPinhole(const RgbdCamera& cam, const Eigen::Vector3d& X) {
  const double iz = 1.0 / X.z();
  return {cam.fx * X.x() * iz + cam.cx, cam.fy * X.y() * iz + cam.cy};
}

Eigen::Vector3d backProject(const RgbdCamera& cam, double u, double v, double z) {
  return {(u - cam.cx) / cam.fx * z, (v - cam.cy) / cam.fy * z, z};
}

}  // namespace lightnav::vslam
