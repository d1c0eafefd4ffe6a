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

Eigen::Matrix3d leftJacobianSO3(const Eigen::Vector3d& phi) {
  const double th2 = phi.squaredNorm();
  const Eigen::Matrix3d W = skew(phi);
  if (th2 < 1e-12) return Eigen::Matrix3d::Identity() + 0.5 * W + W * W / 6.0;
  const double th = std::sqrt(th2);
  return Eigen::Matrix3d::Identity() + ((1 - std::cos(th)) / th2) * W + ((th - std::sin(th)) / (th2 * th)) * W * W;
}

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

Matrix6d adjointSE3(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  Matrix6d A = Matrix6d::Zero();
  A.topLeftCorner<3, 3>() = R;
  A.topRightCorner<3, 3>() = skew(T.translation()) * R;
  A.bottomRightCorner<3, 3>() = R;
  return A;
}

Matrix6d leftJacobianSE3Inverse(const Vector6d& xi) {
  const Eigen::Vector3d phi = xi.tail<3>();
  const Eigen::Matrix3d P = skew(phi), Rh = skew(xi.head<3>());
  const double th2 = phi.squaredNorm();
  // Q's three coefficients; below 1e-2 rad their Taylor series (the closed forms cancel badly).
  double a, b, c;
  if (th2 < 1e-4) {
    a = 1.0 / 6 - th2 / 120;
    b = 1.0 / 24 - th2 / 720;
    c = 1.0 / 120 - th2 / 2520;
  } else {
    const double th = std::sqrt(th2), s = std::sin(th), co = std::cos(th);
    a = (th - s) / (th2 * th);
    b = (th2 + 2 * co - 2) / (2 * th2 * th2);
    c = (2 * th - 3 * s + th * co) / (2 * th2 * th2 * th);
  }
  const Eigen::Matrix3d PR = P * Rh, RP = Rh * P, PRP = PR * P;
  const Eigen::Matrix3d Q = 0.5 * Rh + a * (PR + RP + PRP) + b * (P * PR + RP * P - 3 * PRP) + c * (PRP * P + P * PRP);
  const Eigen::Matrix3d Ji = leftJacobianSO3(phi).inverse();
  Matrix6d J = Matrix6d::Zero();
  J.topLeftCorner<3, 3>() = Ji;
  J.topRightCorner<3, 3>() = -Ji * Q * Ji;
  J.bottomRightCorner<3, 3>() = Ji;
  return J;
}

Eigen::Isometry3d normalized(const Eigen::Isometry3d& T) {
  Eigen::Isometry3d out = T;
  out.linear() = Eigen::Quaterniond(T.linear()).normalized().toRotationMatrix();
  return out;
}

}  // namespace lightnav::vslam
