#pragma once
// Motion-only bundle adjustment (paper eq. 6): the camera pose T_cw = (R, t) minimising
//   sum_i rho_Huber( || x_i - pi_d(R X_i + t) ||^2_Sigma_i )
// over matches of world points X_i to keypoints x_i, which are stereo (u, v, u_R) where the keypoint
// has a depth and monocular (u, v) where it has none; Sigma_i = sigma_l^2 I with sigma_l = 1.2^level
// (one pixel at level 0), the scale-level covariance of ORB-SLAM. Gauss-Newton on SE(3) (left
// perturbations, se3.h), `rounds` rounds of up to `iterations` steps; after each round every match
// is re-classified as inlier or outlier by its chi^2 (5.991 monocular, 7.815 stereo: the 95%
// quantiles for 2 and 3 degrees of freedom), and only inliers enter the next round. The Huber
// threshold is the square root of the same chi^2 bound.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "lightnav/vslam/camera.h"
#include "lightnav/vslam/se3.h"

namespace lightnav::vslam {

struct PoseObservation {
  Eigen::Vector3d X_w = Eigen::Vector3d::Zero();  // world point (m)
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();   // undistorted keypoint (px)
  double u_right = -1;                            // virtual right coordinate (px); < 0: monocular
  double inv_sigma2 = 1;                          // 1 / sigma_l^2
};

struct PoseOptimizerOptions {
  int rounds = 4;
  int iterations = 10;
  double chi2_mono = 5.991;
  double chi2_stereo = 7.815;
  bool huber = true;
};

struct PoseOptimizationResult {
  Eigen::Isometry3d T_cw = Eigen::Isometry3d::Identity();
  std::vector<char> inlier;     // per observation, after the last round
  int inliers = 0;
  // J^T Sigma^-1 J over the inliers at the solution, in the left-perturbation tangent xi of T_cw
  // (xi = (rho, phi)); its inverse is the covariance of xi (pixel noise sigma_l as above).
  Matrix6d information = Matrix6d::Zero();
  double chi2 = 0;              // sum of the inliers' chi^2 at the solution
};

PoseOptimizationResult optimizePose(const RgbdCamera& camera, const std::vector<PoseObservation>& observations,
                                    const Eigen::Isometry3d& T_cw_initial, const PoseOptimizerOptions& options = {});

// The residual x - pi_d(T X) of one observation (3 rows; the third is 0 for a monocular one) and
// its Jacobian with respect to the left perturbation xi of T (3x6). False if the point is not in
// front of the camera.
bool poseResidual(const RgbdCamera& camera, const PoseObservation& o, const Eigen::Isometry3d& T_cw,
                  Eigen::Vector3d& residual, Eigen::Matrix<double, 3, 6>& jacobian);

}  // namespace lightnav::vslam
