#pragma once
// SE(3) pose-graph optimisation (docs/tracker.md "Loop closing"): the loop closer's correction of the
// keyframe poses, RGB-D so the scale is known and the graph is SE(3), not Sim(3) as in monocular
// ORB-SLAM. Poses are T_cw (world to camera, se3.h); an edge (i, j) measures T_ij = T_i T_j^-1, its
// residual is r_ij = log(T_ij^-1 T_i T_j^-1) (xi = (rho, phi): metres and radians) weighted by
// `weight` (information weight I_6), and Levenberg-Marquardt minimises sum weight |r_ij|^2 over the
// poses not held fixed (the gauge), each perturbed on the left (T <- exp(xi) T), the normal equations
// sparse (one 6x6 block per pose and per edge), the Jacobians analytic (poseGraphResidual).
#include <Eigen/Geometry>
#include <vector>

#include "lightnav/vslam/se3.h"

namespace lightnav::vslam {

struct PoseGraphEdge {
  int i = -1, j = -1;                                      // pose indices
  Eigen::Isometry3d T_ij = Eigen::Isometry3d::Identity();  // measured T_i T_j^-1
  double weight = 1;
};

struct PoseGraphOptions {
  int iterations = 20;       // Levenberg-Marquardt steps at most
  double tolerance = 1e-10;  // stop when the cost falls by less than this fraction
};

struct PoseGraphReport {
  int iterations = 0;                    // steps taken (accepted or not)
  double cost_before = 0, cost_after = 0;  // sum weight |r|^2
};

// The residual r_ij = log(T_ij^-1 T_i T_j^-1) of `e` at (T_i, T_j) and, when asked for, its
// Jacobians d r / d xi_i and d r / d xi_j for the left perturbations T_i <- exp(xi_i) T_i,
// T_j <- exp(xi_j) T_j.
Vector6d poseGraphResidual(const PoseGraphEdge& e, const Eigen::Isometry3d& Ti, const Eigen::Isometry3d& Tj,
                           Matrix6d* J_i = nullptr, Matrix6d* J_j = nullptr);

// The cost sum weight |r_ij|^2 of `edges` at `poses`.
double poseGraphCost(const std::vector<Eigen::Isometry3d>& poses, const std::vector<PoseGraphEdge>& edges);

// Optimises `poses` in place; poses with fixed[k] != 0 keep their value (at least one should be fixed,
// else the gauge is free and the damping alone holds it). Edges naming a pose out of range are
// ignored.
PoseGraphReport optimizePoseGraph(std::vector<Eigen::Isometry3d>& poses, const std::vector<PoseGraphEdge>& edges,
                                  const std::vector<char>& fixed, const PoseGraphOptions& options = {});

}  // namespace lightnav::vslam
