#pragma once
// The tracker's poses as MRPT types (MRPT poses at module boundaries). Kept apart from
// tracker.h because the MRPT pose headers are heavy; include this where the MRPT types are needed.
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>

#include "lightnav/vslam/se3.h"
#include "lightnav/vslam/tracker.h"

namespace lightnav::vslam {

mrpt::poses::CPose3D toCPose3D(const Eigen::Isometry3d& T);
Eigen::Isometry3d toIsometry(const mrpt::poses::CPose3D& p);

// T_wc with a covariance of its right perturbation zeta = (rho, phi) (tracker.h), as a
// CPose3DPDFGaussian: mean T_wc, covariance of MRPT's (x, y, z, yaw, pitch, roll) by first-order
// propagation through the Jacobian d(x, y, z, yaw, pitch, roll)/d zeta (central differences).
mrpt::poses::CPose3DPDFGaussian toPosePdf(const Eigen::Isometry3d& T_wc, const Matrix6d& covariance);
inline mrpt::poses::CPose3DPDFGaussian toPosePdf(const FrameResult& r) { return toPosePdf(r.T_wc, r.covariance); }

}  // namespace lightnav::vslam
