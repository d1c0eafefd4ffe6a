// The SE(3) pose graph of the loop closer (pose_graph.h): a drifted ring of poses with a loop edge is
// pulled back onto the truth, the fixed pose stays, a consistent graph is left as it is; the analytic
// edge Jacobians against central differences, and the solve against one with those differences.
#include <gtest/gtest.h>

#include <Eigen/Dense>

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

Eigen::Isometry3d randomPose(Random& rng, double rot, double trans) {
  Vector6d xi;
  for (int c = 0; c < 6; ++c) xi[c] = rng.uniform(-1, 1) * (c < 3 ? trans : rot);
  return expSE3(xi);
}

// d r / d xi of the edge by central differences of the residual, xi_i (columns 0-5), xi_j (6-11).
Eigen::Matrix<double, 6, 12> centralDifferences(const PoseGraphEdge& e, const Eigen::Isometry3d& Ti, const Eigen::Isometry3d& Tj,
                                                double h) {
  Eigen::Matrix<double, 6, 12> J;
  for (int k = 0; k < 6; ++k) {
    Vector6d d = Vector6d::Zero();
    d[k] = h;
    J.col(k) = (poseGraphResidual(e, expSE3(d) * Ti, Tj) - poseGraphResidual(e, expSE3(-d) * Ti, Tj)) / (2 * h);
    J.col(6 + k) = (poseGraphResidual(e, Ti, expSE3(d) * Tj) - poseGraphResidual(e, Ti, expSE3(-d) * Tj)) / (2 * h);
  }
  return J;
}

// Random poses and measurements; residual rotations from 0 (a consistent edge) through the small-angle
// series (below 1e-2 rad) to about 2 rad.
TEST(PoseGraph, AnalyticJacobiansMatchCentralDifferences) {
  Random rng(17);
  const double residualScales[] = {0, 1e-7, 1e-4, 3e-3, 0.05, 0.3, 1.0};
  double worst = 0;
  for (int trial = 0; trial < 140; ++trial) {
    const Eigen::Isometry3d Ti = randomPose(rng, 1.5, 3), Tj = randomPose(rng, 1.5, 3);
    const double scale = residualScales[trial % 7];
    PoseGraphEdge e;
    e.i = 0, e.j = 1;
    e.T_ij = randomPose(rng, scale, scale) * Ti * Tj.inverse();
    Matrix6d Ji, Jj;
    const Vector6d r = poseGraphResidual(e, Ti, Tj, &Ji, &Jj);
    ASSERT_LT(r.tail<3>().norm(), 2.7);  // away from pi, where log is not smooth
    const Eigen::Matrix<double, 6, 12> N = centralDifferences(e, Ti, Tj, 1e-6);
    const double err = std::max((Ji - N.leftCols<6>()).cwiseAbs().maxCoeff(), (Jj - N.rightCols<6>()).cwiseAbs().maxCoeff());
    worst = std::max(worst, err);
    EXPECT_LT(err, 2e-7 * std::max(1.0, N.cwiseAbs().maxCoeff())) << "trial " << trial << ", residual scale " << scale;
  }
  std::printf("analytic vs central differences (h = 1e-6): worst entry difference %.2e\n", worst);
}

// A reference solve with the Jacobians by central differences (dense Gauss-Newton, run to convergence).
std::vector<Eigen::Isometry3d> solveWithCentralDifferences(std::vector<Eigen::Isometry3d> poses, const std::vector<PoseGraphEdge>& edges) {
  const int n = int(poses.size()) - 1;  // pose 0 fixed
  for (int it = 0; it < 30; ++it) {
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(6 * n, 6 * n);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(6 * n);
    for (const PoseGraphEdge& e : edges) {
      const Eigen::Isometry3d &Ti = poses[std::size_t(e.i)], &Tj = poses[std::size_t(e.j)];
      const Vector6d r = poseGraphResidual(e, Ti, Tj);
      const Eigen::Matrix<double, 6, 12> J = centralDifferences(e, Ti, Tj, 1e-6);
      const int s[2] = {e.i - 1, e.j - 1};
      for (int a = 0; a < 2; ++a) {
        if (s[a] < 0) continue;
        b.segment<6>(6 * s[a]) -= e.weight * J.middleCols<6>(6 * a).transpose() * r;
        for (int c = 0; c < 2; ++c)
          if (s[c] >= 0) H.block<6, 6>(6 * s[a], 6 * s[c]) += e.weight * J.middleCols<6>(6 * a).transpose() * J.middleCols<6>(6 * c);
      }
    }
    const Eigen::VectorXd dx = H.ldlt().solve(b);
    for (int k = 0; k < n; ++k) poses[std::size_t(k + 1)] = normalized(expSE3(dx.segment<6>(6 * k)) * poses[std::size_t(k + 1)]);
    if (dx.cwiseAbs().maxCoeff() < 1e-13) break;
  }
  return poses;
}

TEST(PoseGraph, SolveMatchesTheSolveWithCentralDifferences) {
  const Ring g = makeRing(40, 0.1, 23);
  std::vector<char> fixed(g.drifted.size(), 0);
  fixed[0] = 1;
  std::vector<Eigen::Isometry3d> poses = g.drifted;
  PoseGraphOptions o;
  o.iterations = 100;
  o.tolerance = 0;  // until no step lowers the cost
  optimizePoseGraph(poses, g.edges, fixed, o);
  const std::vector<Eigen::Isometry3d> ref = solveWithCentralDifferences(g.drifted, g.edges);
  double worstT = 0, worstR = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    worstT = std::max(worstT, (poses[k].translation() - ref[k].translation()).norm());
    worstR = std::max(worstR, logSO3(poses[k].linear() * ref[k].linear().transpose()).norm());
  }
  std::printf("ring of 40: worst difference to the central-difference solve %.2e m, %.2e rad\n", worstT, worstR);
  EXPECT_LT(worstT, 1e-9);
  EXPECT_LT(worstR, 1e-9);
  EXPECT_GT(worstPositionError(g.drifted, g.truth), 0.2);  // the solve had something to do
}

}  // namespace
