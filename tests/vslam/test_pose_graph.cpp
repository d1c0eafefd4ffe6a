// The SE(3) pose graph of the loop closer (pose_graph.h): a drifted ring of poses with a loop edge is
// pulled back onto the truth, the fixed pose stays, a consistent graph is left as it is.
#include <gtest/gtest.h>

#include <cmath>

#include "lightnav/common/random.h"
#include "lightnav/vslam/pose_graph.h"
#include "lightnav/vslam/se3.h"

namespace {

using namespace lightnav;
using namespace lightnav::vslam;

// T_cw of a camera on a circle of radius r at angle a, looking along the tangent.
Eigen::Isometry3d ringPose(double r, double a) {
  Eigen::Isometry3d Twc = Eigen::Isometry3d::Identity();
  Twc.translation() = Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.25);
  Twc.linear() = Eigen::AngleAxisd(a + M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return Twc.inverse();
}

struct Ring {
  std::vector<Eigen::Isometry3d> truth, drifted;
  std::vector<PoseGraphEdge> edges;  // odometry as measured (with drift) plus the loop edge
};

// n poses around a ring; the odometry between neighbours has a small constant yaw bias and noise,
// the drifted poses are its integration; the loop edge (last to first) is the true relative pose.
Ring makeRing(int n, double yawBiasDeg, std::uint64_t seed) {
  Ring g;
  Random rng(seed);
  for (int k = 0; k < n; ++k) g.truth.push_back(ringPose(3.0, 2 * M_PI * k / n));
  g.drifted.push_back(g.truth[0]);
  for (int k = 1; k < n; ++k) {
    const Eigen::Isometry3d trueStep = g.truth[std::size_t(k)] * g.truth[std::size_t(k - 1)].inverse();
    Vector6d noise;
    for (int c = 0; c < 6; ++c) noise[c] = rng.uniform(-1, 1) * (c < 3 ? 0.002 : 0.001);
    noise[5] += yawBiasDeg * M_PI / 180;  // these cameras' z axis is the world's vertical
    const Eigen::Isometry3d measured = expSE3(noise) * trueStep;
    g.edges.push_back({k, k - 1, measured, 1.0});
    g.drifted.push_back(measured * g.drifted.back());
  }
  g.edges.push_back({n - 1, 0, g.truth[std::size_t(n - 1)] * g.truth[0].inverse(), 1000.0});
  return g;
}

double worstPositionError(const std::vector<Eigen::Isometry3d>& a, const std::vector<Eigen::Isometry3d>& b) {
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    worst = std::max(worst, (a[k].inverse().translation() - b[k].inverse().translation()).norm());
  return worst;
}

TEST(PoseGraph, LoopEdgePullsADriftedRingBackOntoTheTruth) {
  Ring g = makeRing(120, 0.05, 7);
  const double before = worstPositionError(g.drifted, g.truth);
  std::vector<char> fixed(g.drifted.size(), 0);
  fixed[0] = 1;
  std::vector<Eigen::Isometry3d> poses = g.drifted;
  const PoseGraphReport rep = optimizePoseGraph(poses, g.edges, fixed);
  const double after = worstPositionError(poses, g.truth);
  std::printf("ring of 120 poses: worst position error %.3f m drifted, %.3f m corrected; cost %.3g -> %.3g in %d steps\n",
              before, after, rep.cost_before, rep.cost_after, rep.iterations);
  EXPECT_GT(before, 0.25);  // the bias makes a real drift (6 degrees of yaw over the ring)
  EXPECT_LT(after, 0.03);   // measured 0.018 m: what the odometry noise leaves
  EXPECT_LT(rep.cost_after, 1e-3 * rep.cost_before);
  EXPECT_TRUE(poses[0].isApprox(g.drifted[0], 1e-12));  // the gauge
  EXPECT_NEAR(poseGraphCost(poses, g.edges), rep.cost_after, 1e-12);
}

TEST(PoseGraph, ConsistentGraphIsLeftAsItIs) {
  Ring g = makeRing(30, 0.0, 3);
  for (std::size_t e = 0; e + 1 < g.edges.size(); ++e)  // exact odometry
    g.edges[e].T_ij = g.truth[std::size_t(g.edges[e].i)] * g.truth[std::size_t(g.edges[e].j)].inverse();
  std::vector<Eigen::Isometry3d> poses = g.truth;
  std::vector<char> fixed(poses.size(), 0);
  fixed[0] = 1;
  const PoseGraphReport rep = optimizePoseGraph(poses, g.edges, fixed);
  EXPECT_LT(rep.cost_before, 1e-20);
  EXPECT_LT(worstPositionError(poses, g.truth), 1e-9);
}

TEST(PoseGraph, EdgesOutOfRangeAreIgnoredAndAllFixedChangesNothing) {
  Ring g = makeRing(10, 0.5, 1);
  g.edges.push_back({3, 99, Eigen::Isometry3d::Identity(), 1.0});
  g.edges.push_back({-1, 2, Eigen::Isometry3d::Identity(), 1.0});
  std::vector<Eigen::Isometry3d> poses = g.drifted;
  const PoseGraphReport rep = optimizePoseGraph(poses, g.edges, std::vector<char>(poses.size(), 1));
  EXPECT_EQ(rep.iterations, 0);
  EXPECT_DOUBLE_EQ(rep.cost_before, rep.cost_after);
  for (std::size_t k = 0; k < poses.size(); ++k) EXPECT_TRUE(poses[k].isApprox(g.drifted[k], 0));
}

}  // namespace
