// TUM trajectory text, association, Horn alignment, ATE and RPE.
#include <gtest/gtest.h>

#include <cmath>

#include "lightnav/common/error.h"
#include "lightnav/vslam/se3.h"
#include "lightnav/vslam/trajectory.h"

using namespace lightnav::vslam;

namespace {
std::vector<StampedPose> wavyTrajectory(int n, double dt) {
  std::vector<StampedPose> v;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    Vector6d xi;
    xi << 0.5 * t, 0.2 * std::sin(3 * t), 0.1 * std::cos(2 * t), 0.3 * std::sin(t), 0.2 * t, -0.1 * t;
    v.push_back({100 + t, expSE3(xi)});
  }
  return v;
}
}  // namespace

TEST(Trajectory, TextRoundTrip) {
  const auto a = wavyTrajectory(20, 0.1);
  const auto b = parseTumTrajectory("# comment\n\n" + formatTumTrajectory(a), "x.txt");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].t, b[i].t, 1e-6);
    EXPECT_LT((a[i].T_wc.matrix() - b[i].T_wc.matrix()).norm(), 1e-6);
  }
}

TEST(Trajectory, AlignmentRemovesARigidMotionExactly) {
  const auto gt = wavyTrajectory(50, 0.1);
  Vector6d xi;
  xi << 1, -2, 0.5, 0.3, -0.7, 1.1;
  const Eigen::Isometry3d A = expSE3(xi);
  std::vector<StampedPose> est;
  for (const auto& p : gt) est.push_back({p.t + 0.004, A * p.T_wc});  // 4 ms off: still associated
  const TrajectoryErrors e = evaluateTrajectory(est, gt);
  EXPECT_EQ(e.associated, gt.size());
  EXPECT_LT(e.ate_rmse_m, 1e-9);
  EXPECT_TRUE((e.alignment * A).matrix().isApprox(Eigen::Matrix4d::Identity(), 1e-9));
  EXPECT_LT(e.rpe_m_per_s, 1e-9);
  EXPECT_LT(e.rpe_deg_per_s, 1e-6);
  EXPECT_GT(e.rpe_pairs, 0u);
}

TEST(Trajectory, AteOfAKnownOffsetPattern) {
  // Ground truth on a circle; the estimate alternates +-d along z (perpendicular): ATE = d, up to the
  // little a slight tilt of the alignment can take off an almost symmetric pattern.
  std::vector<StampedPose> gt, est;
  const double d = 0.03;
  for (int i = 0; i < 40; ++i) {
    StampedPose p;
    p.t = i * 0.1;
    p.T_wc.translation() = Eigen::Vector3d(std::cos(i * 0.3), std::sin(i * 0.3), 0);
    gt.push_back(p);
    p.T_wc.translation().z() = (i % 2 ? d : -d);
    est.push_back(p);
  }
  const TrajectoryErrors e = evaluateTrajectory(est, gt);
  EXPECT_LE(e.ate_rmse_m, d + 1e-12);
  EXPECT_GT(e.ate_rmse_m, 0.999 * d);
  EXPECT_NEAR(e.ate_max_m, d, 0.02 * d);
}

TEST(Trajectory, AssociationRespectsMaxDifferenceAndIsOneToOne) {
  std::vector<StampedPose> est(3), gt(2);
  est[0].t = 1.0, est[1].t = 1.005, est[2].t = 2.0;
  gt[0].t = 1.004, gt[1].t = 2.03;
  const auto pairs = associateByTime(est, gt, 0.02);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].first, 1u);  // the closer one takes the ground-truth stamp
  EXPECT_EQ(pairs[0].second, 0u);
  EXPECT_THROW(evaluateTrajectory(est, gt), lightnav::Error);
}

TEST(Trajectory, RpeOfAConstantDrift) {
  // The estimate moves 10% faster along x than the truth: 1 s at 0.5 m/s -> 0.05 m/s of drift.
  std::vector<StampedPose> gt, est;
  for (int i = 0; i <= 60; ++i) {
    StampedPose p;
    p.t = i / 30.0;
    p.T_wc.translation() = Eigen::Vector3d(0.5 * p.t, 0, 0);
    gt.push_back(p);
    p.T_wc.translation() = Eigen::Vector3d(0.55 * p.t, 0, 0);
    est.push_back(p);
  }
  const TrajectoryErrors e = evaluateTrajectory(est, gt);
  EXPECT_NEAR(e.rpe_m_per_s, 0.05, 1e-6);
  EXPECT_NEAR(e.rpe_deg_per_s, 0.0, 1e-6);
}

TEST(Trajectory, PlotIsAPng) {
  const auto gt = wavyTrajectory(30, 0.1);
  const std::string png = trajectoryPlotPng(gt, gt, Eigen::Isometry3d::Identity(), "test");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(trajectoryPlotPng(gt, {}, Eigen::Isometry3d::Identity(), "no truth").substr(1, 3), "PNG");
}
