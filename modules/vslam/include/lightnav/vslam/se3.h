#pragma once
// SE(3) helpers for the optimisers (Eigen only). A pose T_cw maps world points into the camera:
// X_c = R X_w + t. Tangent vectors are ordered xi = (rho, phi): translation part first, rotation
// part second, and poses are perturbed on the left: T <- exp(xi) T. Then, for X_c = T X_w,
//   d X_c / d xi = [ I_3  -[X_c]_x ].
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lightnav::vslam {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// [w]_x, the cross-product matrix.
Eigen::Matrix3d skew(const Eigen::Vector3d& w);
// SO(3) exponential (Rodrigues) and logarithm.
Eigen::Matrix3d expSO3(const Eigen::Vector3d& phi);
Eigen::Vector3d logSO3(const Eigen::Matrix3d& R);
// The left Jacobian of SO(3): exp(phi + d) = exp(J(phi) d) exp(phi) to first order; t = J(phi) rho
// in expSE3.
Eigen::Matrix3d leftJacobianSO3(const Eigen::Vector3d& phi);
// SE(3) exponential and logarithm with xi = (rho, phi).
Eigen::Isometry3d expSE3(const Vector6d& xi);
Vector6d logSE3(const Eigen::Isometry3d& T);
// The adjoint of T: T exp(xi) T^-1 = exp(Ad(T) xi), Ad(T) = [R  [t]_x R; 0  R].
Matrix6d adjointSE3(const Eigen::Isometry3d& T);
// The inverse of SE(3)'s left Jacobian at xi = log(T): log(exp(d) T) = xi + J_l(xi)^-1 d to first
// order (closed form, Barfoot, "State Estimation for Robotics", sec. 7.1.5).
Matrix6d leftJacobianSE3Inverse(const Vector6d& xi);
// Re-orthonormalises the rotation part (after many compositions).
Eigen::Isometry3d normalized(const Eigen::Isometry3d& T);

}  // namespace lightnav::vslam
