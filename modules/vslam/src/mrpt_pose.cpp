#include "lightnav/vslam/mrpt_pose.h"

#include <Eigen/Dense>

#include <cmath>

namespace lightnav::vslam {

mrpt::poses::CPose3D toCPose3D(const Eigen::Isometry3d& T) {
  mrpt::math::CMatrixDouble44 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = T.matrix()(r, c);
  return mrpt::poses::CPose3D(m);
}

Eigen::Isometry3d toIsometry(const mrpt::poses::CPose3D& p) {
  const mrpt::math::CMatrixDouble44 m = p.getHomogeneousMatrixVal<mrpt::math::CMatrixDouble44>();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = m(r, c);
    T.translation()(r) = m(r, 3);
  }
  return T;
}

namespace {
Vector6d params(const mrpt::poses::CPose3D& p) {
  Vector6d v;
  v << p.x(), p.y(), p.z(), p.yaw(), p.pitch(), p.roll();
  return v;
}
double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }
}  // namespace

mrpt::poses::CPose3DPDFGaussian toPosePdf(const Eigen::Isometry3d& T_wc, const Matrix6d& cov) {
  const mrpt::poses::CPose3D mean = toCPose3D(T_wc);
  Eigen::Matrix<double, 6, 6> J;
  const double h = 1e-6;
  for (int k = 0; k < 6; ++k) {
    Vector6d d = Vector6d::Zero();
    d(k) = h;
    const Vector6d a = params(toCPose3D(T_wc * expSE3(d))), b = params(toCPose3D(T_wc * expSE3(-d)));
    Vector6d diff = a - b;
    for (int i = 3; i < 6; ++i) diff(i) = wrap(diff(i));
    J.col(k) = diff / (2 * h);
  }
  const Matrix6d C = J * cov * J.transpose();
  mrpt::math::CMatrixDouble66 mc;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) mc(r, c) = 0.5 * (C(r, c) + C(c, r));
  return mrpt::poses::CPose3DPDFGaussian(mean, mc);
}

}  // namespace lightnav::vslam
