#include "lightnav/vslam/se3.h"

#include <Eigen/LU>

#include <cmath>

namespace lightnav::vslam {

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

Eigen::Matrix3d expSO3(const Eigen::Vector3d& phi) {
  const double th2 = phi.squaredNorm();
  const Eigen::Matrix3d W = skew(phi);
  if (th2 < 1e-16) return Eigen::Matrix3d::Identity() + W + 0.5 * W * W;
  const double th = std::sqrt(th2);
  return Eigen::Matrix3d::Identity() + (std::sin(th) / th) * W + ((1 - std::cos(th)) / th2) * W * W;
}

Eigen::Vector3d logSO3(const Eigen::Matrix3d& R) {
  // Through the quaternion: stable near 0 and near pi.
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;
  const double th = 2.0 * std::atan2(s, q.w());
  return (th / s) * v;
}

namespace {
// The left Jacobian of SO(3), V in t = V rho.
Eigen::Matrix3d leftJacobianSO3(const Eigen::Vector3d& phi) {
  const double th2 = phi.squaredNorm();
  const Eigen::Matrix3d W = skew(phi);
  if (th2 < 1e-12) return Eigen::Matrix3d::Identity() + 0.5 * W + W * W / 6.0;
  const double th = std::sqrt(th2);
  return Eigen::Matrix3d::Identity() + ((1 - std::cos(th)) / th2) * W + ((th - std::sin(th)) / (th2 * th)) * W * W;
}
}  // namespace

Eigen::Isometry3d expSE3(const Vector6d& xi) {
  const Eigen::Vector3d rho = xi.head<3>(), phi = xi.tail<3>();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = expSO3(phi);
  T.translation() = leftJacobianSO3(phi) * rho;
  return T;
}

Vector6d logSE3(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d phi = logSO3(T.linear());
  Vector6d xi;
  xi.head<3>() = leftJacobianSO3(phi).inverse() * T.translation();
  xi.tail<3>() = phi;
  return xi;
}

Eigen::Isometry3d normalized(const Eigen::Isometry3d& T) {
  Eigen::Isometry3d out = T;
  out.linear() = Eigen::Quaterniond(T.linear()).normalized().toRotationMatrix();
  return out;
}

}  // namespace lightnav::vslam
