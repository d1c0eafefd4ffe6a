// Motion-only BA (eq. 6) recovers a known pose from noisy synthetic correspondences with 30% outliers.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>

#include "lightnav/common/random.h"
#include "lightnav/vslam/camera.h"
#include "lightnav/vslam/pose_optimizer.h"
#include "lightnav/vslam/se3.h"

using namespace lightnav;
using namespace lightnav::vslam;

namespace {

struct Synthetic {
  std::vector<PoseObservation> obs;
  std::vector<bool> outlier;
};

// n world points seen by a camera at T_cw; levels 0..3 with sigma 1.2^level; a fraction of stereo
// (depth) and monocular observations; `outliers` of them moved 20-80 px away.
Synthetic makeScene(const RgbdCamera& cam, const Eigen::Isometry3d& T_cw, int n, double outlierFraction, Random& rng) {
  Synthetic s;
  const Eigen::Isometry3d T_wc = T_cw.inverse();
  while (int(s.obs.size()) < n) {
    const Eigen::Vector3d Xc(rng.uniform(-2, 2), rng.uniform(-1.5, 1.5), rng.uniform(0.8, 5));
    const Eigen::Vector3d p = projectRgbd(cam, Xc);
    if (p.x() < 0 || p.x() >= 640 || p.y() < 0 || p.y() >= 480) continue;
    const int level = int(s.obs.size()) % 4;
    const double sigma = std::pow(1.2, level);
    PoseObservation o;
    o.X_w = T_wc * Xc;
    o.uv = p.head<2>() + Eigen::Vector2d(rng.normal(0, sigma), rng.normal(0, sigma));
    o.u_right = s.obs.size() % 5 == 4 ? -1 : p.z() + rng.normal(0, sigma);
    o.inv_sigma2 = 1 / (sigma * sigma);
    const bool bad = rng.uniform() < outlierFraction;
    if (bad) {
      const double ang = rng.uniform(0, 2 * 3.14159265358979);
      const double r = rng.uniform(20, 80);
      o.uv += r * Eigen::Vector2d(std::cos(ang), std::sin(ang));
      if (o.u_right >= 0) o.u_right += r * std::cos(ang);
    }
    s.obs.push_back(o);
    s.outlier.push_back(bad);
  }
  return s;
}

double rotationErrorDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return logSO3(a.linear() * b.linear().transpose()).norm() * 180 / 3.14159265358979;
}

}  // namespace

TEST(PoseOptimizer, RecoversAKnownPoseWith30PercentOutliers) {
  const RgbdCamera cam = tumCamera("fr1", false);
  Random rng(42);
  int trials = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Vector6d xi;
    xi << rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1);
    const Eigen::Isometry3d truth = expSE3(xi);
    const Synthetic s = makeScene(cam, truth, 300, 0.3, rng);
    // Start from a perturbed pose (about 3 deg and 5 cm away), as the motion model would give.
    Vector6d d;
    d << rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05),
        rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05);
    const PoseOptimizationResult r = optimizePose(cam, s.obs, expSE3(d) * truth);
    const double terr = (r.T_cw.inverse().translation() - truth.inverse().translation()).norm();
    EXPECT_LT(terr, 0.01) << "trial " << trial;
    EXPECT_LT(rotationErrorDeg(r.T_cw, truth), 0.2) << "trial " << trial;
    // The outliers are classified as such, the inliers mostly kept.
    int inKept = 0, outKept = 0, nIn = 0;
    for (std::size_t i = 0; i < s.obs.size(); ++i) {
      if (s.outlier[i]) outKept += r.inlier[i];
      else inKept += r.inlier[i], ++nIn;
    }
    EXPECT_EQ(outKept, 0) << "trial " << trial;
    EXPECT_GT(inKept, 0.9 * nIn) << "trial " << trial;
    EXPECT_EQ(r.inliers, inKept + outKept);
    // The information matrix is a proper (positive definite) Hessian.
    const Eigen::SelfAdjointEigenSolver<Matrix6d> es(r.information);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0);
    ++trials;
  }
  EXPECT_EQ(trials, 20);
}

TEST(PoseOptimizer, WithoutHuberAndClassificationTheOutliersPullThePoseAway) {
  // The same data optimised by plain least squares in one round (no robust cost, no re-classification)
  // lands farther from the truth: the test above is not passing by accident.
  const RgbdCamera cam = tumCamera("fr1", false);
  Random rng(7);
  const Eigen::Isometry3d truth = expSE3((Vector6d() << 0.2, -0.1, 0.3, 0.1, 0.2, -0.1).finished());
  const Synthetic s = makeScene(cam, truth, 300, 0.3, rng);
  PoseOptimizerOptions plain;
  plain.rounds = 1;
  plain.huber = false;
  plain.chi2_mono = plain.chi2_stereo = 1e12;
  const auto robust = optimizePose(cam, s.obs, truth);
  const auto naive = optimizePose(cam, s.obs, truth, plain);
  const double eRobust = (robust.T_cw.inverse().translation() - truth.inverse().translation()).norm();
  const double eNaive = (naive.T_cw.inverse().translation() - truth.inverse().translation()).norm();
  EXPECT_LT(eRobust, 0.01);
  EXPECT_GT(eNaive, 3 * eRobust);
}

TEST(PoseOptimizer, CovarianceShrinksWithMorePoints) {
  const RgbdCamera cam = tumCamera("fr1", false);
  Random rng(8);
  const Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  const auto few = optimizePose(cam, makeScene(cam, truth, 50, 0, rng).obs, truth);
  const auto many = optimizePose(cam, makeScene(cam, truth, 500, 0, rng).obs, truth);
  const double vFew = few.information.inverse().trace(), vMany = many.information.inverse().trace();
  EXPECT_LT(vMany, vFew / 5);
}

TEST(PoseOptimizer, TooFewObservationsKeepTheInitialPose) {
  const RgbdCamera cam = tumCamera("fr1", false);
  std::vector<PoseObservation> obs(2);
  const Eigen::Isometry3d T0 = expSE3((Vector6d() << 1, 2, 3, 0.1, 0.2, 0.3).finished());
  const auto r = optimizePose(cam, obs, T0);
  EXPECT_EQ(r.inliers, 0);
  EXPECT_TRUE(r.T_cw.isApprox(T0));
}
