#include "lightnav/vslam/pose_optimizer.h"

#include <Eigen/Cholesky>

#include <cmath>

namespace lightnav::vslam {
namespace {

// poseResidual's residual without its Jacobian: a trial step's cost and the inlier test need none.
bool residualAt(const RgbdCamera& cam, const PoseObservation& o, const Eigen::Isometry3d& T, Eigen::Vector3d& r) {
  const Eigen::Vector3d Xc = T * o.X_w;
  if (!(Xc.z() > 1e-6)) return false;
  const Eigen::Vector3d p = projectRgbd(cam, Xc);
  r = {o.uv.x() - p.x(), o.uv.y() - p.y(), o.u_right >= 0 ? depthResidual(cam, o.uv.x(), o.u_right, p) : 0.0};
  return true;
}

}  // namespace

bool poseResidual(const RgbdCamera& cam, const PoseObservation& o, const Eigen::Isometry3d& T, Eigen::Vector3d& r,
                  Eigen::Matrix<double, 3, 6>& J) {
  if (!residualAt(cam, o, T, r)) return false;
  const Eigen::Vector3d Xc = T * o.X_w;
  Eigen::Matrix<double, 3, 6> dX;
  dX.leftCols<3>().setIdentity();
  dX.rightCols<3>() = -skew(Xc);
  // r = x - pi(X_c): d r / d xi = -Jp dX.
  J = -depthResidualJacobian(cam, Xc) * dX;
  if (o.u_right < 0) J.row(2).setZero();
  return true;
}

PoseOptimizationResult optimizePose(const RgbdCamera& cam, const std::vector<PoseObservation>& obs,
                                    const Eigen::Isometry3d& T0, const PoseOptimizerOptions& opt) {
  PoseOptimizationResult res;
  res.T_cw = T0;
  res.inlier.assign(obs.size(), 1);
  if (obs.size() < 3) {
    res.inlier.assign(obs.size(), 0);
    return res;
  }
  Eigen::Isometry3d T = T0;
  Eigen::Vector3d r;
  Eigen::Matrix<double, 3, 6> J;
  const auto bound = [&](const PoseObservation& o) { return o.u_right >= 0 ? opt.chi2_stereo : opt.chi2_mono; };

  // Robust cost of the current inliers at T.
  const auto cost = [&](const Eigen::Isometry3d& P) {
    double c = 0;
    for (std::size_t i = 0; i < obs.size(); ++i) {
      if (!res.inlier[i]) continue;
      if (!residualAt(cam, obs[i], P, r)) {
        c += 2 * bound(obs[i]) * 10;
        continue;
      }
      const double chi2 = r.squaredNorm() * obs[i].inv_sigma2, d2 = bound(obs[i]);
      c += (!opt.huber || chi2 <= d2) ? chi2 : 2 * std::sqrt(chi2 * d2) - d2;
    }
    return c;
  };

  for (int round = 0; round < opt.rounds; ++round) {
    double lambda = 1e-4;
    double current = cost(T);
    for (int it = 0; it < opt.iterations; ++it) {
      Matrix6d H = Matrix6d::Zero();
      Vector6d g = Vector6d::Zero();
      int used = 0;
      for (std::size_t i = 0; i < obs.size(); ++i) {
        if (!res.inlier[i] || !poseResidual(cam, obs[i], T, r, J)) continue;
        const double chi2 = r.squaredNorm() * obs[i].inv_sigma2, d2 = bound(obs[i]);
        double w = obs[i].inv_sigma2;
        if (opt.huber && chi2 > d2) w *= std::sqrt(d2 / chi2);
        H.noalias() += w * J.transpose() * J;
        g.noalias() += w * J.transpose() * r;
        ++used;
      }
      if (used < 3) break;
      // Levenberg-Marquardt: minimise |r + J d|^2 -> (H + lambda diag H) d = -g.
      bool improved = false;
      for (int tries = 0; tries < 6 && !improved; ++tries) {
        Matrix6d A = H;
        A.diagonal() += lambda * H.diagonal().cwiseMax(1e-9);
        const Vector6d d = A.ldlt().solve(-g);
        if (!d.allFinite()) break;
        const Eigen::Isometry3d Tn = normalized(expSE3(d) * T);
        const double c = cost(Tn);
        if (c <= current) {
          improved = true;
          T = Tn;
          lambda = std::max(1e-7, lambda * 0.3);
          const bool small = d.head<3>().norm() < 1e-6 && d.tail<3>().norm() < 1e-7;
          current = c;
          if (small) it = opt.iterations;
        } else {
          lambda *= 10;
        }
      }
      if (!improved) break;
    }
    // Re-classify every observation (outliers may come back).
    res.inliers = 0;
    for (std::size_t i = 0; i < obs.size(); ++i) {
      bool in = residualAt(cam, obs[i], T, r);
      if (in) in = r.squaredNorm() * obs[i].inv_sigma2 <= bound(obs[i]);
      res.inlier[i] = in;
      res.inliers += in;
    }
    if (res.inliers < 3) break;
  }
  res.T_cw = T;
  res.chi2 = 0;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    if (!res.inlier[i] || !poseResidual(cam, obs[i], T, r, J)) continue;
    res.information.noalias() += obs[i].inv_sigma2 * J.transpose() * J;
    res.chi2 += r.squaredNorm() * obs[i].inv_sigma2;
  }
  return res;
}

}  // namespace lightnav::vslam
