// pi_d (paper eq. 7 in ORB-SLAM's RGB-D form) and its Jacobians against finite differences; SE(3)
// and the lens model; the epipolar distance of eq. 4 on a known fundamental matrix; the RANSAC F
// independent of OpenCV's global RNG.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <Eigen/Dense>

#include <cmath>

#include "lightnav/common/random.h"
#include "lightnav/vslam/camera.h"
#include "lightnav/vslam/epipolar.h"
#include "lightnav/vslam/pose_optimizer.h"
#include "lightnav/vslam/se3.h"

using namespace lightnav;
using namespace lightnav::vslam;

namespace {
RgbdCamera camera() {
  RgbdCamera c = tumCamera("fr1", false);
  c.bf = 40;
  return c;
}
Vector6d randomTwist(Random& rng, double rot, double trans) {
  Vector6d xi;
  for (int k = 0; k < 3; ++k) xi(k) = rng.uniform(-trans, trans);
  for (int k = 3; k < 6; ++k) xi(k) = rng.uniform(-rot, rot);
  return xi;
}
}  // namespace

TEST(Projection, PiDValues) {
  const RgbdCamera c = camera();
  const Eigen::Vector3d X(0.4, -0.2, 2.0);
  const Eigen::Vector3d p = projectRgbd(c, X);
  EXPECT_NEAR(p.x(), 517.3 * 0.2 + 318.6, 1e-12);
  EXPECT_NEAR(p.y(), 516.5 * -0.1 + 255.3, 1e-12);
  EXPECT_NEAR(p.z(), p.x() - 40.0 / 2.0, 1e-12);
  const Eigen::Vector3d back = backProject(c, p.x(), p.y(), 2.0);
  EXPECT_LT((back - X).norm(), 1e-12);
}

TEST(Projection, PiDJacobianMatchesFiniteDifferences) {
  const RgbdCamera c = camera();
  Random rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d X(rng.uniform(-2, 2), rng.uniform(-1.5, 1.5), rng.uniform(0.3, 6));
    const Eigen::Matrix3d J = projectRgbdJacobian(c, X);
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d(k) = h;
      const Eigen::Vector3d fd = (projectRgbd(c, X + d) - projectRgbd(c, X - d)) / (2 * h);
      EXPECT_LT((fd - J.col(k)).norm(), 1e-5 * (1 + J.col(k).norm())) << "column " << k << " at " << X.transpose();
    }
  }
}

TEST(Projection, PoseResidualJacobianMatchesFiniteDifferences) {
  RgbdCamera c = camera();
  Random rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    c.disparity_sigma = trial < 100 ? 0.0 : 0.08;  // u_R (ORB-SLAM's) and the disparity residual
    const Eigen::Isometry3d T = expSE3(randomTwist(rng, 0.5, 0.5));
    PoseObservation o;
    o.X_w = T.inverse() * Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(1, 4));
    o.uv = {rng.uniform(0, 640), rng.uniform(0, 480)};
    o.u_right = trial % 2 ? -1 : o.uv.x() - 15;
    Eigen::Vector3d r;
    Eigen::Matrix<double, 3, 6> J;
    ASSERT_TRUE(poseResidual(c, o, T, r, J));
    const double h = 1e-6;
    for (int k = 0; k < 6; ++k) {
      Vector6d d = Vector6d::Zero();
      d(k) = h;
      Eigen::Vector3d rp, rm;
      Eigen::Matrix<double, 3, 6> unused;
      ASSERT_TRUE(poseResidual(c, o, expSE3(d) * T, rp, unused));
      ASSERT_TRUE(poseResidual(c, o, expSE3(-d) * T, rm, unused));
      const Eigen::Vector3d fd = (rp - rm) / (2 * h);
      EXPECT_LT((fd - J.col(k)).norm(), 1e-4 * (1 + J.col(k).norm())) << "column " << k;
    }
    if (o.u_right < 0) {
      EXPECT_EQ(J.row(2).norm(), 0.0);
    }
  }
  // Behind the camera: no residual.
  PoseObservation o;
  o.X_w = Eigen::Vector3d(0, 0, -1);
  Eigen::Vector3d r;
  Eigen::Matrix<double, 3, 6> J;
  EXPECT_FALSE(poseResidual(c, o, Eigen::Isometry3d::Identity(), r, J));
}

// With disparity_sigma the depth row compares the disparity only: a keypoint found a little off (its
// u and u_R shifted together, the depth unchanged) moves the image rows, never the depth row, which
// weighs a depth error by 1 / disparity_sigma. Without it the depth row is u_R - p_R as before.
TEST(Projection, DisparityResidualIsDecoupledFromTheKeypointPosition) {
  RgbdCamera c = camera();
  const Eigen::Vector3d X(0.4, -0.2, 2.0);
  const Eigen::Vector3d p = projectRgbd(c, X);
  const double uRight = p.x() - c.bf / 2.01;  // observed depth 2.01 m
  EXPECT_NEAR(depthResidual(c, p.x(), uRight, p), uRight - p.z(), 1e-12);
  EXPECT_NEAR(depthResidual(c, p.x() + 0.5, uRight + 0.5, p), uRight + 0.5 - p.z(), 1e-12);
  c.disparity_sigma = 0.08;
  const double r = depthResidual(c, p.x(), uRight, p);
  EXPECT_NEAR(r, (c.bf / 2.01 - c.bf / 2.0) / 0.08, 1e-9);
  EXPECT_NEAR(depthResidual(c, p.x() + 0.5, uRight + 0.5, p), r, 1e-9);
  // Its Jacobian row is d(bf / Z) / dX_c over sigma; the image rows are projectRgbdJacobian's.
  const Eigen::Matrix3d J = depthResidualJacobian(c, X), Jp = projectRgbdJacobian(c, X);
  EXPECT_LT((J.topRows<2>() - Jp.topRows<2>()).norm(), 1e-12);
  EXPECT_LT((J.row(2) - Eigen::RowVector3d(0, 0, -c.bf / (2.0 * 2.0) / 0.08)).norm(), 1e-9);
}

TEST(Se3, ExpLogRoundTrip) {
  Random rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector6d xi = randomTwist(rng, 1.8, 2.0);  // rotation angle < pi: log is unique
    const Eigen::Isometry3d T = expSE3(xi);
    EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
    EXPECT_LT((logSE3(T) - xi).norm(), 1e-9) << xi.transpose();
  }
  // Tiny and near-pi rotations.
  Vector6d xi = Vector6d::Zero();
  xi(3) = 1e-12;
  EXPECT_LT((logSE3(expSE3(xi)) - xi).norm(), 1e-15);
  xi << 0.1, 0.2, 0.3, 0, 3.14159, 0;
  EXPECT_LT((expSE3(logSE3(expSE3(xi))).matrix() - expSE3(xi).matrix()).norm(), 1e-9);
}

TEST(Lens, UndistortInvertsDistort) {
  const RgbdCamera c = tumCamera("fr1");
  for (double x = 0; x <= 640; x += 40)
    for (double y = 0; y <= 480; y += 40) {
      const Eigen::Vector2d p(x, y);
      EXPECT_LT((c.distort(c.undistort(p)) - p).norm(), 1e-6) << x << " " << y;
    }
  // Near the principal point the lens changes little; at the corner of fr1 it moves pixels by several px.
  EXPECT_LT((c.undistort({318.6, 255.3}) - Eigen::Vector2d(318.6, 255.3)).norm(), 1e-9);
  EXPECT_GT((c.undistort({0, 0}) - Eigen::Vector2d(0, 0)).norm(), 2.0);
}

// F = K^-T [t]x R K^-1 of a known motion.
Eigen::Matrix3d fundamentalOf(const RgbdCamera& c, const Eigen::Isometry3d& T21) {
  Eigen::Matrix3d K;
  K << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1;
  const Eigen::Matrix3d E = skew(T21.translation()) * T21.linear();
  return K.inverse().transpose() * E * K.inverse();
}

TEST(Epipolar, DistanceOfEq4OnAKnownF) {
  const RgbdCamera c = camera();
  Vector6d xi;
  xi << 0.1, 0.02, 0.03, 0.02, -0.05, 0.01;
  const Eigen::Isometry3d T21 = expSE3(xi);
  const Eigen::Matrix3d F = fundamentalOf(c, T21) * 7.3;  // any scale of F gives the same D
  Random rng(2);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d X1(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(1, 5));
    const Eigen::Vector2d p1 = projectPinhole(c, X1), p2 = projectPinhole(c, T21 * X1);
    EXPECT_LT(epipolarDistance(F, p1, p2), 1e-8);
    // Moving p2 by d along the line's normal gives D = d; along the line, D stays 0.
    const Eigen::Vector3d L = F * Eigen::Vector3d(p1.x(), p1.y(), 1);
    const Eigen::Vector2d n = Eigen::Vector2d(L.x(), L.y()).normalized();
    const double d = rng.uniform(0.1, 10);
    EXPECT_NEAR(epipolarDistance(F, p1, p2 + d * n), d, 1e-7);
    EXPECT_NEAR(epipolarDistance(F, p1, p2 - d * n), d, 1e-7);
    EXPECT_LT(epipolarDistance(F, p1, p2 + d * Eigen::Vector2d(-n.y(), n.x())), 1e-7);
  }
  EXPECT_TRUE(std::isinf(epipolarDistance(Eigen::Matrix3d::Zero(), {1, 2}, {3, 4})));
}

namespace {
// 200 flow pairs of a known motion, 0.3 px noise, every fourth an outlier (bad).
void noisyPairs(std::vector<Eigen::Vector2d>& a, std::vector<Eigen::Vector2d>& b, std::vector<bool>& bad) {
  const RgbdCamera c = camera();
  Vector6d xi;
  xi << 0.08, -0.03, 0.02, 0.03, 0.04, -0.02;
  const Eigen::Isometry3d T21 = expSE3(xi);
  Random rng(9);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d X1(rng.uniform(-1.5, 1.5), rng.uniform(-1, 1), rng.uniform(1, 4));
    a.push_back(projectPinhole(c, X1) + Eigen::Vector2d(rng.normal(0, 0.3), rng.normal(0, 0.3)));
    b.push_back(projectPinhole(c, T21 * X1) + Eigen::Vector2d(rng.normal(0, 0.3), rng.normal(0, 0.3)));
    bad.push_back(i % 4 == 0);
    if (bad.back()) b.back() += Eigen::Vector2d(rng.uniform(15, 40), rng.uniform(-40, -15));
  }
}
}  // namespace

TEST(Epipolar, RansacFundamentalSeparatesOutliers) {
  std::vector<Eigen::Vector2d> a, b;
  std::vector<bool> bad;
  noisyPairs(a, b, bad);
  FlowOptions o;
  const EpipolarGeometry g = fundamentalFromPairs(a, b, o);
  ASSERT_TRUE(g.valid);
  int goodKept = 0, badKept = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool kept = epipolarDistance(g.F, a[i], b[i]) <= 2.0;
    (bad[i] ? badKept : goodKept) += kept;
  }
  EXPECT_GE(goodKept, 140);  // of 150 (0.3 px noise on both points; F itself is estimated)
  EXPECT_LE(badKept, 2);     // of 50 (an outlier may fall on its epipolar line by chance)
  EXPECT_FALSE(fundamentalFromPairs({a.begin(), a.begin() + 5}, {b.begin(), b.begin() + 5}, o).valid);
}

// The tracker relies on this (tracker.h "Deterministic"): OpenCV's FM_RANSAC samples from a cv::RNG it
// seeds itself on every call, so the result does not depend on cv::theRNG(), which it leaves alone.
// With 25% outliers, samples drawn from cv::theRNG() would give another F for another state.
TEST(Epipolar, RansacFundamentalNeitherReadsNorAdvancesTheGlobalRng) {
  std::vector<Eigen::Vector2d> a, b;
  std::vector<bool> bad;
  noisyPairs(a, b, bad);
  FlowOptions o;
  std::vector<EpipolarGeometry> results;
  std::vector<std::vector<char>> masks;
  for (const std::uint64_t state : {0x1ull, 0xFFFFFFFFull, 0x9E3779B97F4A7C15ull, 0x0123456789ABCDEFull}) {
    cv::theRNG().state = state;
    std::vector<char> mask;
    results.push_back(fundamentalFromPairs(a, b, o, &mask));
    masks.push_back(mask);
    EXPECT_EQ(cv::theRNG().state, state) << "cv::findFundamentalMat drew from cv::theRNG()";
  }
  ASSERT_TRUE(results[0].valid);
  for (std::size_t k = 1; k < results.size(); ++k) {
    EXPECT_TRUE(results[k].F == results[0].F) << "state " << k;
    EXPECT_EQ(results[k].inliers, results[0].inliers);
    EXPECT_EQ(masks[k], masks[0]);
  }
}
